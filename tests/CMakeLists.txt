find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# Every module keeps its tests beside it, in a tests/ folder: kernel/tests,
# lua/tests, lua/sweep/tests, locomotion/tests, interop/tests, app/tests,
# plugins/<kind>/<name>/tests, fuzz/tests. This folder holds only what they
# share (test_util.h). One test executable per *_test.cpp, each linking the
# kernel; plugins are found through SCINCUS_PLUGIN_PATH, exactly as a user's.
set(TEST_SOURCES "")
foreach(pattern kernel/tests lua/tests lua/sweep/tests locomotion/tests interop/tests app/tests plugins/*/*/tests
    fuzz/tests)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${pattern}/*_test.cpp)
  list(APPEND TEST_SOURCES ${sources})
endforeach()
list(SORT TEST_SOURCES)
# Executables whose tests take long (they start daemons, pour beds or run
# real scenes): labelled `slow`; every other test is labelled `fast`, the
# selection the sanitizer build runs in CI (`ctest -L fast`).
set(SLOW_TEST_EXECUTABLES slurm_sweep_test out_of_tree_plugin_test floor_run_test dem_engine_test
    dem_interrupt_test
    dem_scene_test dem_checkpoint_test impact_scene_test substep_convergence_test swim_test
    rft_scenes_test lua_scripts_test render_test declared_outputs_test dem_sleep_test dem_repose_test
    lammps_bed_test)
foreach(src ${TEST_SOURCES})
  get_filename_component(test_name ${src} NAME_WE)
  get_filename_component(test_dir ${src} DIRECTORY)
  file(GLOB test_helpers ${test_dir}/*_helpers.cpp)
  add_executable(${test_name} ${src} ${test_helpers})
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${test_dir} ${CMAKE_SOURCE_DIR}/plugins
    ${CMAKE_SOURCE_DIR})
  target_link_libraries(${test_name} PRIVATE scincus scincus_locomotion scincus_lua scincus_rft_core scincus_interop
    GTest::gtest_main OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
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
# plugin returning NaN): kernel/tests/plugins/<name>/ with their own CMakeLists.
file(GLOB TEST_PLUGIN_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/kernel/tests/plugins/*)
foreach(dir ${TEST_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(plugin_name ${dir} NAME)
    add_subdirectory(${dir} ${CMAKE_CURRENT_BINARY_DIR}/test_plugins_build/${plugin_name})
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

# The camera's unit tests reach into its renderer (the overlay's running figures).
if(TARGET overlay_history_test)
  target_link_libraries(overlay_history_test PRIVATE scincus_render_core)
endif()
