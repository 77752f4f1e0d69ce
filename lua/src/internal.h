#pragma once
// Shared between the lua_*.cpp files of the `scincus script` environment.
// Not part of the SDK.
#include <lua.hpp>

#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scincus/lua/script.h"
#include "scincus/registry.h"
#include "scincus/summary.h"

namespace scincus {
namespace lua {

using Clock = std::chrono::steady_clock;

enum class Access { Read, Write };

/// Everything a script's Lua state shares; reached through lua_getextraspace.
struct Context {
  lua_State* L = nullptr;
  ScriptOptions options;
  Registry registry;  // the default registry plus the script's Lua plugins
  std::vector<PluginInfo> lua_plugins;  // registered by scincus.gait / scincus.sensor
  std::string script_path;  // as given
  std::string script_dir;   // canonical
  std::string executable;   // for sweeps
  bool sandbox = false;
  std::string out_dir;              // canonical sandbox output directory
  std::vector<std::string> read_roots;  // canonical; sandbox only

  // Wall-clock limit.
  bool has_deadline = false;
  Clock::time_point deadline;
  double wall_limit_s = 0.0;
  bool wall_exceeded = false;

  // Memory accounting (sandbox).
  std::size_t mem_used = 0;
  std::size_t mem_limit = 0;

  // The exit code the top level uses when the script dies of an error we raised.
  std::string raised_message;
  int raised_code = 2;

  // A Lua plugin callback failed during an in-process run.
  std::string plugin_error;

  int temp_counter = 0;
};

Context& context(lua_State* L);

// Paths. In a sandbox these raise a Lua error for a path outside what the
// access allows; they return the path to use (canonical in a sandbox).
std::string checked_path(lua_State* L, const std::string& path, Access access);
bool path_is_under(const std::string& path, const std::string& root);
/// Whether a sandbox lets a script read or write a canonical path.
bool sandbox_allows(const Context& ctx, const std::string& canonical_path, Access access);
std::string canonical_for_check(const std::string& path);
void make_dirs(lua_State* L, const std::string& dir);  // mkdir -p, sandbox-checked
/// A fresh temporary directory (under the output directory in a sandbox).
std::string make_temp_dir(lua_State* L, const std::string& prefix);
void remove_tree(const std::string& dir);

// Raising errors that carry an exit code for the top level.
[[noreturn]] void raise(lua_State* L, int exit_code, const std::string& message);
[[noreturn]] void raise_wall_limit(lua_State* L);
void check_wall(lua_State* L);  // raises when the limit is past

// Values.
std::string format_number(double v);  // shortest text that reads back exactly
std::string lua_to_yaml(lua_State* L, int index);
void push_yaml_text(lua_State* L, const std::string& yaml_text);  // YAML/JSON -> Lua value
/// null_as_nan: JSON null (a non-finite number in summary.json) reads as NaN.
void push_yaml_file(lua_State* L, const std::string& path, bool null_as_nan = false);
void push_summary(lua_State* L, const Summary& summary);
/// Strict JSON (json.cpp): duplicate keys and anything that is not JSON are
/// errors naming `what` (a path); null_as_nan as for push_yaml_file.
void push_json_text(lua_State* L, const std::string& text, const std::string& what, bool null_as_nan = false);
void push_json_file(lua_State* L, const std::string& path, bool null_as_nan = false);
/// The Lua value at `index` as JSON text (sorted keys, shortest numbers).
std::string lua_to_json(lua_State* L, int index);
/// Reads a CSV into a table of columns; pushes the table and the header list.
void push_csv_file(lua_State* L, const std::string& path);
/// Pushes {sensor = {column = {...}}} for DIR/series/*.csv.
void push_series_dir(lua_State* L, const std::string& dir);
std::vector<double> check_number_list(lua_State* L, int index, const char* what);

// Module parts.
void open_scene_api(lua_State* L, int module_index);
void open_io_api(lua_State* L, int module_index);
void open_plugin_api(lua_State* L, int module_index);
/// True when the resolved scene uses a plugin defined in Lua.
bool uses_lua_plugin(const Context& ctx, const std::vector<std::pair<std::string, std::string>>& kinds_names);

/// Kills sweep children (wall limit, watchdog).
/// What a helper program did: exit code (-1: it did not start, spawn_error
/// then holds errno), stdout and stderr apart (so `sbatch --parsable` gives the
/// job id alone whatever it warns about).
struct ProgramResult {
  int exit_code = -1;
  int spawn_error = 0;
  std::string out, err;
};
/// Runs argv (argv[0] looked up on PATH unless it holds a '/') without a
/// shell, stdin from /dev/null; registered as a child while it runs.
ProgramResult run_program(const std::vector<std::string>& argv);

void register_child(int pid);
void unregister_child(int pid);
void kill_children();

}  // namespace lua
}  // namespace scincus
