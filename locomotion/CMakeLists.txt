# Locomotion: what plugins measure and prescribe about a swimming body (cycle
# windows, wave shape, wavelength, eta, torque fundamentals, wall clearance,
# the travelling wave's shape and calibration). One shared library for the
# robot, gait, contact and sensor plugins that need it.
file(GLOB LOCOMOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(scincus_locomotion SHARED ${LOCOMOTION_SOURCES})
target_include_directories(scincus_locomotion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(scincus_locomotion PUBLIC scincus)
set_target_properties(scincus_locomotion PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME locomotion)
install(TARGETS scincus_locomotion EXPORT ScincusTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/scincus DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
