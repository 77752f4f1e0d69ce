# A stateful sensor without save/load, writing one fixed summary key: refused
# under checkpoints, and two instances collide on the key.
add_library(scincus_test_counting_sensor MODULE counting_sensor.cpp)
set_target_properties(scincus_test_counting_sensor PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/counting_sensor)
target_link_libraries(scincus_test_counting_sensor PRIVATE scincus)
