# Compact binary snapshots for `scincus render` (no renderer dependency).
scincus_add_plugin(snapshots SOURCES snapshots.cpp LIBRARIES scincus_locomotion)
target_include_directories(scincus_snapshots PRIVATE ${CMAKE_SOURCE_DIR}/plugins ${CMAKE_SOURCE_DIR}/plugins/contact/dem/include)
