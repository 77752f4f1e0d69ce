#pragma once
// `scincus script FILE.lua [ARGS]...`: the Lua experiment environment.
// The API a script sees is documented in scripts/README.md.
#include <cstddef>
#include <string>
#include <vector>

namespace scincus {

struct ScriptOptions {
  std::string script_path;
  std::vector<std::string> args;         // after the script path
  std::vector<std::string> plugin_path;  // --plugin-path folders
  bool sandbox = false;
  std::string sandbox_out_dir = "runs";  // the only place a sandboxed script may write
  double wall_limit_s = 0.0;             // 0: none (sandbox default: 3600)
  bool quiet = false;
  // Folders a sandboxed script may read besides its output directory, its own
  // folder and the project's scenes/ folder.
  std::vector<std::string> sandbox_read_dirs;
  // Memory a sandboxed script's Lua state may allocate (0: 4 GiB under the
  // sandbox, no limit otherwise).
  std::size_t memory_limit_bytes = 0;
  // The `scincus` executable that runs the child processes of a sweep
  // (empty: /proc/self/exe; a test that calls run_lua_script in-process sets it).
  std::string executable;
};

/// Runs the script; returns the process exit code (0 ok, 2 script error or
/// bad input, 3 a simulation failed and the script did not catch it, 1 an
/// internal error).
int run_lua_script(const ScriptOptions& options);

}  // namespace scincus
