# Benchmarks that print their figures (not part of the test suite).
add_executable(dem_throughput dem_throughput.cpp)
target_include_directories(dem_throughput PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins ${CMAKE_SOURCE_DIR}/kernel/include)
target_link_libraries(dem_throughput PRIVATE scincus scincus_dem_engine Eigen3::Eigen)
set_target_properties(dem_throughput PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
