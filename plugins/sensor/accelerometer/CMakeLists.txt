scincus_add_plugin(accelerometer SOURCES accelerometer.cpp LIBRARIES scincus_locomotion)
target_include_directories(scincus_accelerometer PRIVATE ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
