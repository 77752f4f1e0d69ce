# The `scincus` program: the kernel's run, check and plugins commands, and
# the Lua module's `script`.
add_executable(scincus_app main.cpp)
set_target_properties(scincus_app PROPERTIES OUTPUT_NAME scincus
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(scincus_app PRIVATE scincus scincus_lua)
# The installed program finds the kernel library wherever the prefix is moved.
set_target_properties(scincus_app PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS scincus_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
