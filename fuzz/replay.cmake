# The fuzz targets built without libFuzzer (any compiler, the normal build):
# each target's source with fuzz/replay_main.cpp, linked to libscincus, as
# build/fuzz/<target>_replay. They keep the targets compiling in CI (the
# libFuzzer build needs clang and is run by hand: fuzz/CMakeLists.txt) and
# replay a corpus or a crash input: `build/fuzz/fuzz_scene_replay fuzz/corpus/scene`.
set(SCINCUS_FUZZ_PRIVATE_KERNEL_SOURCES ${CMAKE_SOURCE_DIR}/kernel/src/checkpoint.cpp
  ${CMAKE_SOURCE_DIR}/kernel/src/expression.cpp)
set(SCINCUS_FUZZ_REPLAY_TARGETS fuzz_scene fuzz_expression fuzz_lua_sandbox fuzz_checkpoint fuzz_bed_cache
    fuzz_dem_state)
foreach(name ${SCINCUS_FUZZ_REPLAY_TARGETS})
  # The kernel's private parts the harness drives directly (libscincus exports
  # only the SDK) are compiled in.
  add_executable(${name}_replay ${CMAKE_SOURCE_DIR}/fuzz/${name}.cpp ${CMAKE_SOURCE_DIR}/fuzz/replay_main.cpp
    ${SCINCUS_FUZZ_PRIVATE_KERNEL_SOURCES})
  target_include_directories(${name}_replay PRIVATE ${CMAKE_SOURCE_DIR}/fuzz ${CMAKE_SOURCE_DIR}/plugins
    ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include ${CMAKE_SOURCE_DIR}/kernel/src)
  target_link_libraries(${name}_replay PRIVATE scincus scincus_lua OpenMP::OpenMP_CXX)
  target_compile_definitions(${name}_replay PRIVATE SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SCINCUS_PLUGIN_OUTPUT_DIR="${SCINCUS_PLUGIN_OUTPUT_DIR}")
  set_target_properties(${name}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
list(TRANSFORM SCINCUS_FUZZ_REPLAY_TARGETS APPEND _replay)
add_custom_target(fuzz_replay DEPENDS ${SCINCUS_FUZZ_REPLAY_TARGETS})
