# A third-party plugin built out of tree against an installed Scincus:
#   cmake -S examples/hello_sensor -B build-hello -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-hello
#   scincus plugins --plugin-path build-hello
cmake_minimum_required(VERSION 3.20)
project(hello_sensor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Scincus REQUIRED)
scincus_add_plugin(hello_sensor SOURCES hello_sensor.cpp LIBRARIES locomotion)
