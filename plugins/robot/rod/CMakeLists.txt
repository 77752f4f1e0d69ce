scincus_add_plugin(rod SOURCES rod.cpp LIBRARIES scincus_locomotion)
