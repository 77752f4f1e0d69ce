scincus_add_plugin(markers SOURCES markers.cpp LIBRARIES scincus_locomotion)
