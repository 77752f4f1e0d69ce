# contact/lammps_bed: the dem plugin's bed stepped by LAMMPS (Debian's
# liblammps-dev, with Open MPI). Without them the plugin is not built and the
# configure step says so; everything else builds and runs as before.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LAMMPS QUIET IMPORTED_TARGET GLOBAL liblammps)
endif()
find_package(MPI QUIET COMPONENTS CXX)
if(NOT LAMMPS_FOUND OR NOT MPI_CXX_FOUND)
  message(STATUS "contact/lammps_bed: not built (needs liblammps-dev and libopenmpi-dev: "
                 "apt-get install liblammps-dev libopenmpi-dev openmpi-bin; found LAMMPS: ${LAMMPS_FOUND}, "
                 "MPI: ${MPI_CXX_FOUND})")
  return()
endif()
message(STATUS "contact/lammps_bed: LAMMPS ${LAMMPS_VERSION}, MPI ${MPI_CXX_VERSION}")
scincus_add_plugin(lammps_bed SOURCES lammps_bed.cpp lammps_engine.cpp
  LIBRARIES scincus_dem_contact PkgConfig::LAMMPS MPI::MPI_CXX ${CMAKE_DL_LIBS})
target_include_directories(scincus_lammps_bed PRIVATE ${CMAKE_SOURCE_DIR}/plugins/dem_law)
