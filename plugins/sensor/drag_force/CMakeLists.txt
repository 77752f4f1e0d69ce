scincus_add_plugin(drag_force SOURCES drag_force.cpp)
target_include_directories(scincus_drag_force PRIVATE ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
