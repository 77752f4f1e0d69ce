scincus_add_plugin(collision SOURCES collision.cpp)
target_include_directories(scincus_collision PRIVATE ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
