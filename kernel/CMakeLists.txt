# The kernel: world, run loop, registry and plugin loading, parameters,
# scenes and expressions, outputs (series, summary, checkpoint), errors.
find_package(nlohmann_json 3 REQUIRED)  # Debian: nlohmann-json3-dev
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scincus SHARED ${KERNEL_SOURCES})
target_include_directories(scincus PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(scincus PUBLIC Eigen3::Eigen
  PRIVATE PkgConfig::BULLET yaml-cpp OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(scincus PRIVATE
  SCINCUS_BUILD_PLUGIN_DIR="${SCINCUS_PLUGIN_OUTPUT_DIR}"
  SCINCUS_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${SCINCUS_PLUGIN_INSTALL_DIR}"
  SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Only the SDK (SCINCUS_API, scincus/export.h) is exported.
set_target_properties(scincus PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS scincus EXPORT ScincusTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/scincus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
