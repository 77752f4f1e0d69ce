# A plugin library that claims another SDK version: the loader must refuse it.
add_library(scincus_test_wrong_sdk MODULE wrong_sdk.cpp)
set_target_properties(scincus_test_wrong_sdk PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/wrong_sdk)
target_link_libraries(scincus_test_wrong_sdk PRIVATE scincus)
