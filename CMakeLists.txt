cmake_minimum_required(VERSION 3.20)
project(Scincus VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Warnings are errors of taste here: the tree builds clean with these.
add_compile_options(-Wall -Wextra)

option(SCINCUS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SCINCUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SCINCUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# Double precision Bullet: never mix the define with the single-precision libraries.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)

# Where built plugin libraries go; the kernel finds them there (and, once
# installed, in lib/scincus/plugins).
set(SCINCUS_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
set(SCINCUS_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/scincus/plugins)
include(cmake/ScincusPlugin.cmake)

add_subdirectory(kernel)
add_subdirectory(locomotion)
add_subdirectory(interop)
add_subdirectory(lua)
add_subdirectory(app)

# Every plugin folder with a CMakeLists.txt is built: built-in plugins take the
# same path as a third-party one.
file(GLOB SCINCUS_PLUGIN_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/plugins/*/*)
list(SORT SCINCUS_PLUGIN_DIRS)
# Plugins to leave out of this build ("kind/name;..."), for a build without
# an optional dependency.
set(SCINCUS_EXCLUDE_PLUGINS "" CACHE STRING "plugins (kind/name) not to build")
foreach(dir ${SCINCUS_PLUGIN_DIRS})
  file(RELATIVE_PATH plugin_id ${CMAKE_SOURCE_DIR}/plugins ${dir})
  if(EXISTS ${dir}/CMakeLists.txt AND NOT plugin_id IN_LIST SCINCUS_EXCLUDE_PLUGINS)
    add_subdirectory(${dir})
  endif()
endforeach()

if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(SCINCUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# libFuzzer targets (clang): cmake -DCMAKE_CXX_COMPILER=clang++ -DSCINCUS_FUZZ=ON
option(SCINCUS_FUZZ "Build the libFuzzer targets under fuzz/ (needs clang)" OFF)
if(SCINCUS_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
elseif(SCINCUS_BUILD_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/fuzz/replay.cmake)
  include(fuzz/replay.cmake)  # the same targets, compiled (not fuzzed) in every test build
endif()

# The SDK package for out-of-tree plugins: find_package(Scincus).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ScincusConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ScincusConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Scincus)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ScincusConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ScincusConfig.cmake ${CMAKE_BINARY_DIR}/ScincusConfigVersion.cmake
  cmake/ScincusPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Scincus)
install(EXPORT ScincusTargets NAMESPACE Scincus::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Scincus)
# The same package from the build tree: find_package(Scincus) with
# CMAKE_PREFIX_PATH (or Scincus_DIR) pointing at this build folder.
export(EXPORT ScincusTargets NAMESPACE Scincus:: FILE ${CMAKE_BINARY_DIR}/ScincusTargets.cmake)
configure_file(cmake/ScincusPlugin.cmake ${CMAKE_BINARY_DIR}/ScincusPlugin.cmake COPYONLY)
