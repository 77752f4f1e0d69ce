# The DEM engine (header-only, a template over the pair law) as an INTERFACE
# target for the law plugins, and the `dem` contact plugin.
option(SCINCUS_DEM_NATIVE "Compile the DEM kernels for this machine's CPU (-march=native)" ON)
add_library(scincus_dem_engine INTERFACE)
target_include_directories(scincus_dem_engine INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(scincus_dem_engine INTERFACE OpenMP::OpenMP_CXX)
# g++ vectorises sqrt only without errno; -O3 for the block kernel.
target_compile_options(scincus_dem_engine INTERFACE -O3 -fno-math-errno
  $<$<BOOL:${SCINCUS_DEM_NATIVE}>:-march=native>)
# With -march=native on AMD EPYC g++ 12 gathers the pair block's particle
# data with vgatherdpd, which here is slower than the scalar loads it
# replaces: without it the peers' bed steps 4-7% faster on one core and 2-10%
# on two (311k beads: 5%), the same state bit for bit (plugins/contact/dem/
# README.md, "Performance design"). The flag is g++'s own, so only this
# build uses it: plugins built against an installed Scincus do not get it.
# Measured on AMD only; -DSCINCUS_DEM_SCALAR_GATHERS=OFF gives the gathers back.
include(CheckCXXCompilerFlag)
set(SCINCUS_DEM_NO_GATHER_FLAG "-mtune-ctrl=^use_gather,^use_gather_2parts,^use_gather_4parts")
check_cxx_compiler_flag("${SCINCUS_DEM_NO_GATHER_FLAG}" SCINCUS_HAS_DEM_NO_GATHER_FLAG)
option(SCINCUS_DEM_SCALAR_GATHERS "Gather the DEM pair blocks with scalar loads (no vgather; g++ only)" ON)
if(SCINCUS_DEM_NATIVE AND SCINCUS_DEM_SCALAR_GATHERS AND SCINCUS_HAS_DEM_NO_GATHER_FLAG)
  target_compile_options(scincus_dem_engine INTERFACE "$<BUILD_INTERFACE:${SCINCUS_DEM_NO_GATHER_FLAG}>")
endif()
install(DIRECTORY include/scincus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The scene side (dem.cpp) as a library of its own: the dem plugin and the
# plugins built on it (contact/lammps_bed) each link it.
add_library(scincus_dem_contact STATIC dem.cpp)
set_target_properties(scincus_dem_contact PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(scincus_dem_contact PUBLIC scincus scincus_dem_engine scincus_locomotion scincus_interop)
scincus_add_plugin(dem SOURCES dem_plugin.cpp LIBRARIES scincus_dem_contact)
