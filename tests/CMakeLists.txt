find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per *_test.cpp under tests/<area>/, each linking the
# kernel. Plugins are found through SCINCUS_PLUGIN_PATH, exactly as a user's.
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# Executables whose tests take long (they start daemons, pour beds or run
# real scenes): labelled `slow`; every other test is labelled `fast`, the
# selection the sanitizer build runs in CI (`ctest -L fast`).
set(SLOW_TEST_EXECUTABLES slurm_sweep_test out_of_tree_plugin_test floor_run_test dem_engine_test
    dem_scene_test dem_checkpoint_test impact_scene_test substep_convergence_test swim_test
    rft_scenes_test lua_scripts_test render_test)
foreach(src ${TEST_SOURCES})
  get_filename_component(test_name ${src} NAME_WE)
  get_filename_component(test_dir ${src} DIRECTORY)
  file(GLOB test_helpers ${test_dir}/*_helpers.cpp)
  add_executable(${test_name} ${src} ${test_helpers})
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins)
  target_link_libraries(${test_name} PRIVATE scincus GTest::gtest_main OpenMP::OpenMP_CXX)
  target_compile_definitions(${test_name} PRIVATE
    SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SCINCUS_BINARY_DIR="${CMAKE_BINARY_DIR}"
    SCINCUS_EXE="$<TARGET_FILE:scincus_app>")
  add_dependencies(${test_name} scincus_app)
  set(test_properties ENVIRONMENT "SCINCUS_PLUGIN_PATH=${SCINCUS_PLUGIN_OUTPUT_DIR}")
  if(test_name IN_LIST SLOW_TEST_EXECUTABLES)
    list(APPEND test_properties LABELS slow)
  else()
    list(APPEND test_properties LABELS fast)
    list(APPEND FAST_TEST_EXECUTABLES ${test_name})
  endif()
  gtest_discover_tests(${test_name}
    PROPERTIES ${test_properties}
    DISCOVERY_TIMEOUT 60)
endforeach()

# Test-only plugin libraries (a library built for another SDK version, a
# plugin returning NaN): tests/plugins/<name>/ with their own CMakeLists.
file(GLOB TEST_PLUGIN_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
foreach(dir ${TEST_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    get_filename_component(plugin_name ${dir} NAME)
    if(TARGET scincus_test_${plugin_name})
      list(APPEND TEST_PLUGIN_TARGETS scincus_test_${plugin_name})
    endif()
  endif()
endforeach()

# `fast_tests`: what `ctest -L fast` needs and nothing else (the sanitizer
# stage of test.sh builds this, not the benchmarks).
get_property(plugin_targets GLOBAL PROPERTY SCINCUS_PLUGIN_TARGETS)
add_custom_target(fast_tests)
add_dependencies(fast_tests scincus_app ${plugin_targets} ${TEST_PLUGIN_TARGETS} ${FAST_TEST_EXECUTABLES})
