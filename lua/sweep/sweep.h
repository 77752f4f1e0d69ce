#pragma once
// scincus.sweep's backends: what the local sweep (local.cpp: the sweep's
// options, its checked sets, child processes) hands to the Slurm backend
// (slurm.cpp). Not part of the SDK.
#include <string>
#include <vector>

#include "internal.h"
#include "scincus/scene.h"

namespace scincus {
namespace lua {

/// A checked sweep: every set resolved against the scene, nothing run yet.
struct SweepPlan {
  std::string scene_path;                     // as loaded
  std::vector<std::string> scene_assignments;  // the scene's own s:set()s, KEY=VALUE
  std::vector<std::vector<std::string>> sets;  // each set's KEY=VALUE, sorted by key
  std::vector<ResolvedScene> resolved;         // each set's scene, resolved
  int sets_index = 0;     // Lua stack index of the list of sets (rows' params)
  int options_index = 0;  // Lua stack index of the options table (may be none)
  std::string out;        // the `out` option as given
  int threads = 0;        // the `threads` option (0: not given)
  bool jobs_given = false;
  int jobs = 0;
  bool check = true;
  bool series = true;
  bool quiet = false;
};

/// The options only the Slurm backend takes; a local sweep given one is refused.
extern const std::vector<std::string> kSlurmOnlyOptions;

/// The Slurm backend: submits the runs not finished yet as a job array and,
/// with `wait` (the default), waits for it and pushes the result table (the
/// same rows as a local sweep); with `wait = false` pushes the job's table.
/// Raises as the local sweep does when `check` is set and a run failed.
void sweep_on_slurm(lua_State* L, const SweepPlan& plan);

// Shared helpers of the sweep backends (defined in src/scene.cpp).
bool opt_bool(lua_State* L, int t, const char* name, bool def);
long long opt_int(lua_State* L, int t, const char* name, long long def);
/// Option `ntasks` of table t (default 1): MPI processes per run, 1 to 65536, or raises (slurm.cpp).
int opt_ntasks(lua_State* L, int t);
std::string opt_string(lua_State* L, int t, const char* name, const std::string& def);
std::string read_text_file(const std::string& path);
/// The last lines of a run's stderr, for the error of a failed run.
std::string tail_of(const std::string& path, size_t max_chars = 2000);
/// Pushes DIR/summary.json as a table (empty when absent).
void push_summary_file(lua_State* L, const std::string& dir);
/// "KEY=VALUE, KEY=VALUE": how an error names a set.
std::string describe_set(const std::vector<std::string>& assignments);
/// DIR/run_NNN, the run directory of set `index` (1-based).
std::string sweep_run_dir(const std::string& root, int index);

}  // namespace lua
}  // namespace scincus
