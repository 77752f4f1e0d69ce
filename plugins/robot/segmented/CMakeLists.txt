scincus_add_plugin(segmented SOURCES segmented.cpp register.cpp LIBRARIES scincus_locomotion)
