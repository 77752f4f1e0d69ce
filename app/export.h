#pragma once
// `scincus export RUN_DIR --to vtk|lammps-dump [--out DIR]` (export.cpp).
#include <string>
#include <vector>

namespace scincus::app {

/// `args` are the words after `export`. Returns the exit code: 0 done,
/// 2 bad input (arguments, no snapshots, a damaged snapshot file), 1 an
/// internal error; messages go to stderr.
int command_export(const std::vector<std::string>& args);

}  // namespace scincus::app
