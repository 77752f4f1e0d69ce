# Benchmarks that print their figures (not part of the test suite).
add_executable(dem_throughput dem_throughput.cpp)
target_include_directories(dem_throughput PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins ${CMAKE_SOURCE_DIR}/kernel/include)
target_link_libraries(dem_throughput PRIVATE scincus scincus_dem_engine Eigen3::Eigen)
set_target_properties(dem_throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# A window of the full-size swim through the kernel, as `scincus run` does it (plugins from the build).
find_package(nlohmann_json 3 REQUIRED)  # Debian: nlohmann-json3-dev
add_executable(full_swim full_swim.cpp)
target_link_libraries(full_swim PRIVATE scincus nlohmann_json::nlohmann_json)
set_target_properties(full_swim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The same bed on the dem engine and on the lammps_bed plugin's LAMMPS
# engine (strong scaling; built with the plugin, when LAMMPS is installed).
if(TARGET scincus_lammps_bed)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_executable(bed_engines bed_engines.cpp ${CMAKE_SOURCE_DIR}/plugins/contact/lammps_bed/lammps_engine.cpp)
  target_include_directories(bed_engines PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins
    ${CMAKE_SOURCE_DIR}/plugins/dem_law ${CMAKE_SOURCE_DIR}/kernel/include)
  target_link_libraries(bed_engines PRIVATE scincus scincus_dem_engine PkgConfig::LAMMPS MPI::MPI_CXX ${CMAKE_DL_LIBS})
  set_target_properties(bed_engines PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
