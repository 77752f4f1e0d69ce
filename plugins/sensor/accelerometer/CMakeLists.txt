scincus_add_plugin(accelerometer SOURCES accelerometer.cpp)
target_include_directories(scincus_accelerometer PRIVATE ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
