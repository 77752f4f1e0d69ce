# A contact plugin that returns a NaN force after a set time: the run must stop
# with exit 3 naming it.
add_library(scincus_test_nan_force MODULE nan_force.cpp)
set_target_properties(scincus_test_nan_force PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/nan_force)
target_link_libraries(scincus_test_nan_force PRIVATE scincus)
