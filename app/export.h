#pragma once
// `scincus export RUN_DIR --to vtk|lammps-dump [--out DIR]` (export.cpp).
#include <string>

namespace scincus::app {

/// What `scincus export` converts (the command line is parsed in main.cpp).
struct ExportRequest {
  std::string run_dir;
  bool to_vtk = true;    // false: a LAMMPS text dump
  std::string out_dir;   // empty: RUN_DIR/vtk or RUN_DIR/dump
};

/// Returns the exit code: 0 done, 2 bad input (no such run, no snapshots, a
/// damaged snapshot file), 1 an internal error; messages go to stderr.
int command_export(const ExportRequest& request);

}  // namespace scincus::app
