scincus_add_plugin(drag_force SOURCES drag_force.cpp LIBRARIES scincus_locomotion)
target_include_directories(scincus_drag_force PRIVATE ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
