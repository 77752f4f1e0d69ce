# A plugin library of this SDK version built with another std::string ABI:
# the loader must refuse it, naming the ABI.
add_library(scincus_test_wrong_abi MODULE wrong_abi.cpp)
set_target_properties(scincus_test_wrong_abi PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/wrong_abi)
target_compile_definitions(scincus_test_wrong_abi PRIVATE _GLIBCXX_USE_CXX11_ABI=0)
target_include_directories(scincus_test_wrong_abi PRIVATE $<TARGET_PROPERTY:scincus,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(scincus_test_wrong_abi PRIVATE Eigen3::Eigen)
