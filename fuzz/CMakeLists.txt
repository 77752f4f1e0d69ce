# libFuzzer targets (clang only). Configure a separate build:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
#         -DSCINCUS_FUZZ=ON -DSCINCUS_BUILD_TESTS=OFF
#   cmake --build build-fuzz --target fuzz -j2
# The kernel sources are compiled a second time, as a static library with
# coverage instrumentation and ASan+UBSan, so the fuzzer sees into them. The
# targets export their symbols (-rdynamic): the plugin libraries they load
# bind to this instrumented kernel rather than to libscincus.so.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SCINCUS_FUZZ needs clang++ (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

set(SCINCUS_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)

file(GLOB FUZZ_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernel/src/*.cpp
  ${CMAKE_SOURCE_DIR}/locomotion/src/*.cpp ${CMAKE_SOURCE_DIR}/lua/src/*.cpp ${CMAKE_SOURCE_DIR}/lua/sweep/*.cpp)
add_library(scincus_fuzz_kernel STATIC ${FUZZ_KERNEL_SOURCES})
target_include_directories(scincus_fuzz_kernel PUBLIC
  ${CMAKE_SOURCE_DIR}/kernel/include ${CMAKE_SOURCE_DIR}/kernel/src ${CMAKE_SOURCE_DIR}/locomotion/include
  ${CMAKE_SOURCE_DIR}/lua/include ${CMAKE_SOURCE_DIR}/lua/src ${CMAKE_SOURCE_DIR}/lua/sweep)
target_link_libraries(scincus_fuzz_kernel PUBLIC Eigen3::Eigen PkgConfig::BULLET yaml-cpp PkgConfig::LUA
  OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
target_compile_definitions(scincus_fuzz_kernel PRIVATE
  SCINCUS_BUILD_PLUGIN_DIR="${SCINCUS_PLUGIN_OUTPUT_DIR}"
  SCINCUS_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${SCINCUS_PLUGIN_INSTALL_DIR}"
  SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(scincus_fuzz_kernel PRIVATE ${SCINCUS_FUZZ_FLAGS})

# The plugin libraries the scene and Lua targets load (built uninstrumented, as shipped).
set(SCINCUS_FUZZ_PLUGIN_TARGETS "")
foreach(dir ${SCINCUS_PLUGIN_DIRS})
  if(EXISTS ${dir}/CMakeLists.txt)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "MODULE_LIBRARY")
        list(APPEND SCINCUS_FUZZ_PLUGIN_TARGETS ${t})
      endif()
    endforeach()
  endif()
endforeach()

set(SCINCUS_FUZZ_TARGETS fuzz_scene fuzz_expression fuzz_lua_sandbox fuzz_checkpoint fuzz_bed_cache
    fuzz_dem_state)
foreach(name ${SCINCUS_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins
    ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
  target_link_libraries(${name} PRIVATE scincus_fuzz_kernel)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    SCINCUS_PLUGIN_OUTPUT_DIR="${SCINCUS_PLUGIN_OUTPUT_DIR}")
  set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()

# `cmake --build build-fuzz --target fuzz`: the targets and the plugins they load.
add_custom_target(fuzz DEPENDS ${SCINCUS_FUZZ_TARGETS} ${SCINCUS_FUZZ_PLUGIN_TARGETS})
