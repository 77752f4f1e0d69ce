scincus_add_plugin(hertz_coulomb SOURCES register.cpp LIBRARIES scincus_dem_engine)
install(FILES hertz_coulomb.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scincus/dem/laws)
