# The `scincus` program (command line by CLI11): the kernel's run, check and plugins commands, the
# Lua module's `script`, and `export` (snapshots to VTK / LAMMPS dumps, which
# reads the snapshots sensor's header-only format).
find_package(CLI11 REQUIRED)           # Debian: libcli11-dev
find_package(nlohmann_json 3 REQUIRED)  # Debian: nlohmann-json3-dev
add_executable(scincus_app main.cpp export.cpp plugins_reference.cpp)
target_include_directories(scincus_app PRIVATE ${CMAKE_SOURCE_DIR}/plugins)
set_target_properties(scincus_app PROPERTIES OUTPUT_NAME scincus
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(scincus_app PRIVATE scincus scincus_lua scincus_interop CLI11::CLI11
  nlohmann_json::nlohmann_json)
# The installed program finds the kernel library wherever the prefix is moved.
set_target_properties(scincus_app PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS scincus_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
