scincus_add_plugin(linear_spring SOURCES register.cpp LIBRARIES scincus_dem_engine)
install(FILES linear_spring.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scincus/dem/laws)
