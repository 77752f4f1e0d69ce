# scincus_add_plugin(NAME SOURCES ... [LIBRARIES ...])
# Builds a plugin library `scincus_<NAME>` as a MODULE against the SDK. Used by
# the built-in plugins and, through find_package(Scincus), by third parties.
# A plugin built without a build type would be unoptimised: a DEM law or a
# sensor sampled every step then costs several times what it should.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Scincus plugins default to Release)" FORCE)
endif()

function(scincus_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target scincus_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  set_property(GLOBAL APPEND PROPERTY SCINCUS_PLUGIN_TARGETS ${target})
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(TARGET scincus)
    target_link_libraries(${target} PRIVATE scincus ${ARG_LIBRARIES})
  else()
    # Out of tree, `LIBRARIES locomotion` names Scincus::locomotion.
    list(TRANSFORM ARG_LIBRARIES REPLACE "^(scincus_)?locomotion$" "Scincus::locomotion")
    target_link_libraries(${target} PRIVATE Scincus::scincus ${ARG_LIBRARIES})
  endif()
  if(DEFINED SCINCUS_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SCINCUS_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED SCINCUS_PLUGIN_INSTALL_DIR)
    # Installed in lib/scincus/plugins: the SDK's libraries are two folders up.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${SCINCUS_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
