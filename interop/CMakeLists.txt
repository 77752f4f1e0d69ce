# Interop: files that other programs open (ParaView, VisIt, OVITO): VTK XML
# PolyData (.vtp) with their .pvd collections, body surfaces as triangles,
# LAMMPS text dumps. Plain C++17, no kernel dependency: the dem plugin and
# `scincus export` write through it. Static (position-independent: it is
# linked into plugin modules).
file(GLOB INTEROP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scincus_interop STATIC ${INTEROP_SOURCES})
target_include_directories(scincus_interop PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(scincus_interop PROPERTIES POSITION_INDEPENDENT_CODE ON)
