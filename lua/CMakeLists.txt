# The Lua module: `scincus script`, the scincus Lua API, gaits and sensors
# written in Lua, the sandbox, plotting, and sweeps with their backends
# (sweep/: local jobs and Slurm). A static library linked by the app.
file(GLOB LUA_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
add_library(scincus_lua STATIC ${LUA_MODULE_SOURCES})
target_include_directories(scincus_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/sweep)
find_package(nlohmann_json 3 REQUIRED)  # Debian: nlohmann-json3-dev
target_link_libraries(scincus_lua PUBLIC scincus PRIVATE scincus_locomotion yaml-cpp PkgConfig::LUA
  nlohmann_json::nlohmann_json)
target_compile_definitions(scincus_lua PRIVATE SCINCUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
