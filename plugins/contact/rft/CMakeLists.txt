# Resistive force theory: the laws, media and quasi-static swimmer as a
# static library (scincus_rft_core, also used by the rft_prediction sensor),
# the `rft` contact plugin, and the standalone quasi-static solver
# `scincus-rft-solve` (run as `scincus rft-solve`).
add_library(scincus_rft_core STATIC rft_law.cpp cap_law.cpp quasi_static.cpp medium.cpp medium_param.cpp)
target_include_directories(scincus_rft_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scincus_rft_core PUBLIC scincus scincus_locomotion PRIVATE yaml-cpp)
target_compile_definitions(scincus_rft_core PRIVATE SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(scincus_rft_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

scincus_add_plugin(rft SOURCES rft_plugin.cpp LIBRARIES scincus_rft_core)

add_executable(scincus-rft-solve rft_solve_main.cpp)
target_link_libraries(scincus-rft-solve PRIVATE scincus_rft_core OpenMP::OpenMP_CXX)
set_target_properties(scincus-rft-solve PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS scincus-rft-solve RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
