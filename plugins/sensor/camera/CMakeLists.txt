# The camera sensor, `scincus render` and the render benchmark. Offscreen
# OpenGL through OSMesa (never libGL or GLU next to it), Dear ImGui 1.86's
# packaged OpenGL2 backend on a compatibility context, libpng, ffmpeg at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

# The renderer, shared by the plugin, the program and the benchmark.
add_library(scincus_render_core STATIC render.cpp camera_params.cpp)
target_include_directories(scincus_render_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/plugins ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
target_link_libraries(scincus_render_core PUBLIC scincus scincus_locomotion PkgConfig::IMGUI PkgConfig::OSMESA PNG::PNG)
set_target_properties(scincus_render_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

scincus_add_plugin(camera SOURCES camera_sensor.cpp LIBRARIES scincus_render_core)
# Keep the static ImGui's symbols inside the plugin.
target_link_options(scincus_camera PRIVATE -Wl,--exclude-libs,ALL)

# `scincus render RUN_DIR` runs this (git-style helper next to `scincus`).
add_executable(scincus-render scincus_render.cpp)
target_link_libraries(scincus-render PRIVATE scincus_render_core)
set_target_properties(scincus-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS scincus-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(bench_render_frame bench_render.cpp)
target_link_libraries(bench_render_frame PRIVATE scincus_render_core)
set_target_properties(bench_render_frame PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
