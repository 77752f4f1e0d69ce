// scincus.load, the scene object (set, get, run) and scincus.sweep.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <thread>

#include "lua_internal.h"
#include "lua_sweep.h"
#include "scincus/error.h"
#include "scincus/scene.h"

extern char** environ;

namespace fs = std::filesystem;

namespace scincus {
namespace lua {
namespace {

constexpr const char* kSceneMeta = "scincus.Scene";

// A scene as the script sees it: the file plus the assignments made to it.
// Every changed scene is built afresh from the file and the assignments, never
// by copying a Scene (which would share YAML nodes with its source).
struct SceneBox {
  std::unique_ptr<Scene> scene;
  std::string path;                  // as loaded (children of a sweep load it again)
  std::vector<std::string> assignments;  // KEY=VALUE, in the order set
};

std::unique_ptr<Scene> build_scene(const SceneBox& box, const std::vector<std::string>& extra) {
  auto s = std::make_unique<Scene>(Scene::load_file(box.path));
  for (const auto& a : box.assignments) s->set_assignment(a);
  for (const auto& a : extra) s->set_assignment(a);
  return s;
}

SceneBox& check_scene(lua_State* L, int index) {
  return *static_cast<SceneBox*>(luaL_checkudata(L, index, kSceneMeta));
}

SceneBox& push_scene(lua_State* L, SceneBox&& from) {
  void* mem = lua_newuserdatauv(L, sizeof(SceneBox), 0);
  SceneBox* box = new (mem) SceneBox(std::move(from));
  luaL_setmetatable(L, kSceneMeta);
  return *box;
}

// Runs f; an exception from the kernel becomes a Lua error carrying its exit code.
template <class F>
auto guarded(lua_State* L, const std::string& prefix, F&& f) -> decltype(f()) {
  std::string msg;
  int code = 2;
  try {
    return f();
  } catch (const InputError& e) {
    msg = e.what();
    code = 2;
  } catch (const SimulationError& e) {
    msg = e.what();
    code = 3;
  } catch (const std::exception& e) {
    msg = e.what();
    code = 1;
  }
  raise(L, code, prefix + msg);
}

std::vector<std::pair<std::string, std::string>> plugin_kinds_names(const ResolvedScene& rs) {
  std::vector<std::pair<std::string, std::string>> out;
  if (rs.robot) out.emplace_back(kind::kRobot, rs.robot->type_name);
  if (rs.gait) out.emplace_back(kind::kGait, rs.gait->type_name);
  for (const auto& c : rs.contacts) out.emplace_back(kind::kContact, c->type_name);
  for (const auto& s : rs.sensors) out.emplace_back(kind::kSensor, s->type_name);
  return out;
}

// ---------------------------------------------------------------- scene

int l_load(lua_State* L) {
  Context& ctx = context(L);
  std::string given = luaL_checkstring(L, 1);
  std::string path = checked_path(L, given, Access::Read);
  SceneBox box;
  box.path = path;
  box.scene = guarded(L, "", [&] { return build_scene(box, {}); });
  guarded(L, "", [&] { return resolve_scene(*box.scene, ctx.registry); });
  push_scene(L, std::move(box));
  return 1;
}

int l_scene_gc(lua_State* L) {
  SceneBox* box = static_cast<SceneBox*>(luaL_checkudata(L, 1, kSceneMeta));
  box->~SceneBox();
  return 0;
}

int l_scene_tostring(lua_State* L) {
  SceneBox& box = check_scene(L, 1);
  lua_pushfstring(L, "scincus scene '%s' (%s)", box.scene->name().c_str(), box.path.c_str());
  return 1;
}

// Collects KEY=VALUE assignments from (key, value) or a table {key = value}.
std::vector<std::string> assignments_from(lua_State* L, int first) {
  std::vector<std::string> out;
  if (lua_istable(L, first)) {
    std::vector<std::pair<std::string, std::string>> items;
    lua_pushnil(L);
    while (lua_next(L, first)) {
      if (lua_type(L, -2) != LUA_TSTRING) raise(L, 2, "scene keys are strings");
      items.emplace_back(lua_tostring(L, -2), lua_to_yaml(L, -1));
      lua_pop(L, 1);
    }
    std::sort(items.begin(), items.end());
    for (auto& kv : items) out.push_back(kv.first + "=" + kv.second);
  } else {
    std::string key = luaL_checkstring(L, first);
    luaL_checkany(L, first + 1);
    out.push_back(key + "=" + lua_to_yaml(L, first + 1));
  }
  return out;
}

// s:set(key, value) / s:set{key = value, ...}: checked exactly as `--set`.
int l_scene_set(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  std::vector<std::string> as = assignments_from(L, 2);
  std::unique_ptr<Scene> fresh = guarded(L, "", [&] {
    auto s = build_scene(box, as);
    resolve_scene(*s, ctx.registry);
    return s;
  });
  box.scene = std::move(fresh);
  box.assignments.insert(box.assignments.end(), as.begin(), as.end());
  lua_settop(L, 1);
  return 1;  // the scene, for chaining
}

int l_scene_get(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  std::string key = luaL_checkstring(L, 2);
  std::string text = guarded(L, "", [&] { return box.scene->get(key, ctx.registry); });
  push_yaml_text(L, text);
  return 1;
}

int l_scene_params(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  ResolvedScene rs = guarded(L, "", [&] { return resolve_scene(*box.scene, ctx.registry); });
  lua_newtable(L);
  for (const auto& kv : rs.params) {
    lua_pushnumber(L, kv.second);
    lua_setfield(L, -2, kv.first.c_str());
  }
  return 1;
}

int l_scene_resolved(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  ResolvedScene rs = guarded(L, "", [&] { return resolve_scene(*box.scene, ctx.registry); });
  lua_pushlstring(L, rs.resolved_yaml.data(), rs.resolved_yaml.size());
  return 1;
}

int l_scene_copy(lua_State* L) {
  SceneBox& box = check_scene(L, 1);
  SceneBox copy;
  copy.path = box.path;
  copy.assignments = box.assignments;
  copy.scene = guarded(L, "", [&] { return build_scene(box, {}); });
  push_scene(L, std::move(copy));
  return 1;
}

int l_scene_path(lua_State* L) {
  lua_pushstring(L, check_scene(L, 1).path.c_str());
  return 1;
}

int l_scene_name(lua_State* L) {
  lua_pushstring(L, check_scene(L, 1).scene->name().c_str());
  return 1;
}

// ---------------------------------------------------------------- options

}  // namespace

// Shared with the Slurm backend (lua_sweep.h).
bool opt_bool(lua_State* L, int t, const char* name, bool def) {
  if (!lua_istable(L, t)) return def;
  lua_getfield(L, t, name);
  bool v = lua_isnil(L, -1) ? def : lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
  return v;
}

long long opt_int(lua_State* L, int t, const char* name, long long def) {
  if (!lua_istable(L, t)) return def;
  lua_getfield(L, t, name);
  long long v = def;
  if (!lua_isnil(L, -1)) {
    int ok = 0;
    v = lua_tointegerx(L, -1, &ok);
    if (!ok) {
      lua_pop(L, 1);
      raise(L, 2, std::string("option '") + name + "': an integer expected");
    }
  }
  lua_pop(L, 1);
  return v;
}

std::string opt_string(lua_State* L, int t, const char* name, const std::string& def) {
  if (!lua_istable(L, t)) return def;
  lua_getfield(L, t, name);
  std::string v = def;
  if (!lua_isnil(L, -1)) {
    if (!lua_isstring(L, -1)) {
      lua_pop(L, 1);
      raise(L, 2, std::string("option '") + name + "': a string expected");
    }
    v = lua_tostring(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

namespace {

void check_options(lua_State* L, int t, std::initializer_list<const char*> known, const char* what) {
  if (lua_isnoneornil(L, t)) return;
  luaL_checktype(L, t, LUA_TTABLE);
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    std::string key = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "?";
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (!found) {
      std::string list;
      for (const char* k : known) list += std::string(list.empty() ? "" : ", ") + k;
      raise(L, 2, std::string(what) + ": unknown option '" + key + "' (known: " + list + ")");
    }
  }
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string tail_of(const std::string& path, size_t max_chars) {
  std::string s = read_text_file(path);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  return s;
}

void push_summary_file(lua_State* L, const std::string& dir) {
  std::string f = dir + "/summary.json";
  std::error_code ec;
  if (fs::is_regular_file(f, ec)) push_yaml_file(L, f, true);
  else lua_newtable(L);
}

std::string describe_set(const std::vector<std::string>& as) {
  std::string s;
  for (const auto& a : as) s += (s.empty() ? "" : ", ") + a;
  return s;
}

std::string sweep_run_dir(const std::string& root, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%03d", index);
  return root + "/" + name;
}

namespace {

// ---------------------------------------------------------------- run

struct RunRequest {
  std::string out;  // empty: a temporary directory, removed after reading
  int threads = 0;
  bool quiet = false;
  bool check = true;
  bool series = true;
};

bool has_parent_component(const std::string& path) {
  for (const auto& part : fs::path(path)) if (part == "..") return true;
  return false;
}

// Under --sandbox, the files and programs a scene's plugins would use (their
// path-typed parameters) must stay inside what the sandbox allows, like the
// script's own file access: checked before anything runs.
void check_sandbox_paths(lua_State* L, const ResolvedScene& rs, const std::string& what) {
  Context& ctx = context(L);
  if (!ctx.sandbox) return;
  auto inside = [&](const std::string& path, Access access) {
    const std::string canon = canonical_for_check(path);
    return !canon.empty() && sandbox_allows(ctx, canon, access);
  };
  for (const ScenePath& p : scene_paths(rs, ctx.registry)) {
    const std::string where = what + p.key + " = '" + p.value + "': ";
    switch (p.use) {
      case PathUse::Program:
        if (!p.is_default) raise(L, 2, where + "sandbox: a sandboxed script's scene may not name a program to start");
        break;
      case PathUse::Read:
        // Relative names are looked up beside the scene and in the project.
        if (fs::path(p.value).is_absolute() && !inside(p.value, Access::Read))
          raise(L, 2, where + "sandbox: refusing to read outside the script's folders");
        else if (has_parent_component(p.value)) raise(L, 2, where + "sandbox: refusing a path with '..'");
        break;
      case PathUse::Write:
        if (has_parent_component(p.value)) raise(L, 2, where + "sandbox: refusing a path with '..'");
        if (!inside(p.value, Access::Write))
          raise(L, 2, where + "sandbox: refusing to write outside the output directory " + ctx.out_dir);
        break;
      case PathUse::WriteInRun:
        if (fs::path(p.value).is_absolute() || has_parent_component(p.value))
          raise(L, 2, where + "sandbox: must be a folder inside the run directory (relative, without '..')");
        break;
      case PathUse::None: break;
    }
  }
}

// Runs a scene in this process and pushes the result table.
void run_in_process(lua_State* L, const Scene& scene, const RunRequest& req, int params_index) {
  Context& ctx = context(L);
  check_wall(L);
  ResolvedScene rs = guarded(L, "", [&] { return resolve_scene(scene, ctx.registry); });
  check_sandbox_paths(L, rs, "");
  std::string dir;
  bool temp = req.out.empty();
  if (temp) {
    dir = make_temp_dir(L, "run");
  } else {
    make_dirs(L, req.out);
    dir = checked_path(L, req.out, Access::Write);
    // What a run writes: left over from an earlier run, it would be read
    // back as this run's.
    std::error_code ec;
    for (const char* f : {"summary.json", "scene.resolved.yaml"}) fs::remove(fs::path(dir) / f, ec);
    if (fs::is_directory(fs::path(dir) / "series", ec))
      for (const auto& entry : fs::directory_iterator(fs::path(dir) / "series", ec))
        if (entry.path().extension() == ".csv") fs::remove(entry.path(), ec);
  }
  RunOptions ro;
  ro.output_dir = dir;
  ro.threads = req.threads;
  ro.quiet = req.quiet;
  ro.progress = !req.quiet;
  std::string failure;
  int code = 0;
  Summary summary;
  ctx.plugin_error.clear();
  try {
    RunResult rr = run_scene(rs, ctx.registry, ro);
    summary = rr.summary;
  } catch (const InputError& e) {
    failure = e.what();
    code = 2;
  } catch (const SimulationError& e) {
    failure = e.what();
    code = 3;
  } catch (const std::exception& e) {
    failure = e.what();
    code = 1;
  }
  if (ctx.wall_exceeded) {
    if (temp) remove_tree(dir);
    raise_wall_limit(L);
  }
  if (!ctx.plugin_error.empty()) {
    std::string msg = ctx.plugin_error;
    ctx.plugin_error.clear();
    if (temp) remove_tree(dir);
    raise(L, 2, msg);
  }
  if (code == 2 || code == 1) {  // bad input or a bug: never a result to look at
    if (temp) remove_tree(dir);
    raise(L, code, failure);
  }
  if (code == 3 && req.check) {
    if (temp) remove_tree(dir);
    raise(L, 3, "run of scene '" + rs.name + "' failed: " + failure);
  }
  lua_newtable(L);
  int r = lua_gettop(L);
  lua_pushstring(L, code == 0 ? "ok" : "failed");
  lua_setfield(L, r, "status");
  lua_pushinteger(L, code);
  lua_setfield(L, r, "exit_code");
  if (code != 0) {
    lua_pushlstring(L, failure.data(), failure.size());
    lua_setfield(L, r, "error");
  }
  if (code == 0) push_summary(L, summary);
  else push_summary_file(L, dir);
  lua_setfield(L, r, "summary");
  if (req.series) {
    push_series_dir(L, dir);
    lua_setfield(L, r, "series");
  }
  if (params_index) {
    lua_pushvalue(L, params_index);
    lua_setfield(L, r, "params");
  }
  if (temp) {
    remove_tree(dir);
  } else {
    lua_pushlstring(L, req.out.data(), req.out.size());
    lua_setfield(L, r, "out");
  }
}

int l_scene_run(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  check_options(L, 2, {"out", "quiet", "threads", "check", "series"}, "run");
  RunRequest req;
  req.out = opt_string(L, 2, "out", "");
  req.quiet = opt_bool(L, 2, "quiet", ctx.options.quiet);
  req.threads = static_cast<int>(opt_int(L, 2, "threads", 0));
  req.check = opt_bool(L, 2, "check", true);
  req.series = opt_bool(L, 2, "series", true);
  run_in_process(L, *box.scene, req, 0);
  return 1;
}

// ---------------------------------------------------------------- sweep

struct Child {
  int index = 0;
  pid_t pid = -1;
  std::string dir;
  int exit_code = -1;
  std::string status;
  std::string error;
};

int cores() {
  unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

pid_t spawn_run(lua_State* L, const std::vector<std::string>& argv, const std::string& dir) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  std::string out = dir + "/stdout.log", err = dir + "/stderr.log";
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) raise(L, 1, "sweep: cannot start " + argv[0] + ": " + std::strerror(rc));
  register_child(pid);
  return pid;
}

// Simulated time a running child has reached: the first column of the last
// complete row of its series files (series are flushed row by row).
double child_sim_time(const std::string& dir) {
  std::error_code ec;
  fs::path sdir = fs::path(dir) / "series";
  double latest = 0.0;
  if (!fs::is_directory(sdir, ec)) return latest;
  for (const auto& entry : fs::directory_iterator(sdir, ec)) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    in.seekg(0, std::ios::end);
    std::streamoff size = in.tellg();
    if (size <= 0) continue;
    std::streamoff from = std::max<std::streamoff>(0, size - 512);
    in.seekg(from);
    std::string tail(static_cast<size_t>(size - from), '\0');
    in.read(&tail[0], static_cast<std::streamsize>(tail.size()));
    size_t end = tail.rfind('\n');
    if (end == std::string::npos || end == 0) continue;
    size_t start = tail.rfind('\n', end - 1);
    std::string line = tail.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1));
    char* stop = nullptr;
    double t = std::strtod(line.c_str(), &stop);
    if (stop != line.c_str() && t > latest) latest = t;
  }
  return latest;
}

// One line, rewritten in place: runs done, the running ones' progress, ETA.
void progress_line(int done, int total, const std::vector<double>& running_fraction, int failed, double elapsed) {
  double work = done;
  std::string running;
  for (double f : running_fraction) {
    work += f;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%.0f%%", running.empty() ? "" : " ", 100.0 * f);
    running += buf;
  }
  std::fprintf(stderr, "\rsweep: %d/%d done, %d failed", done, total, failed);
  if (!running.empty()) std::fprintf(stderr, ", running [%s]", running.c_str());
  std::fprintf(stderr, ", %.0f s elapsed", elapsed);
  if (work > 0.02 && done < total) std::fprintf(stderr, ", ETA %.0f s", elapsed / work * (total - work));
  std::fprintf(stderr, "\033[K");
  std::fflush(stderr);
}

// scincus.sweep(scene, sets, {jobs=, out=, threads=, check=, series=, quiet=, in_process=,
//                              backend=, and the Slurm backend's options})
int l_sweep(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  check_options(L, 3, {"jobs", "out", "threads", "check", "series", "quiet", "in_process", "backend", "cores",
                       "memory", "time", "partition", "sbatch_args", "wait", "poll_s", "checkpoint_every",
                       "prepare", "job_name"},
                "sweep");
  const std::string backend = opt_string(L, 3, "backend", "local");
  if (backend != "local" && backend != "slurm")
    raise(L, 2, "sweep: option 'backend': unknown backend '" + backend + "' (known: local, slurm)");
  if (backend == "local" && lua_istable(L, 3))
    for (const auto& name : kSlurmOnlyOptions) {
      const bool given = lua_getfield(L, 3, name.c_str()) != LUA_TNIL;
      lua_pop(L, 1);
      if (given) raise(L, 2, "sweep: option '" + name + "' is for backend = \"slurm\"");
    }
  int jobs = static_cast<int>(opt_int(L, 3, "jobs", cores()));
  if (jobs < 1) raise(L, 2, "sweep: jobs must be at least 1");
  std::string out = opt_string(L, 3, "out", "");
  int threads = static_cast<int>(opt_int(L, 3, "threads", 0));
  bool check = opt_bool(L, 3, "check", true);
  bool want_series = opt_bool(L, 3, "series", true);
  bool quiet = opt_bool(L, 3, "quiet", ctx.options.quiet);
  bool in_process = opt_bool(L, 3, "in_process", false);
  bool jobs_given = lua_istable(L, 3) && lua_getfield(L, 3, "jobs") != LUA_TNIL;
  if (lua_istable(L, 3)) lua_pop(L, 1);
  bool lua_plugin = false;
  SweepPlan plan;

  // Every set is checked before anything runs.
  const lua_Integer len = luaL_len(L, 2);  // may come from a __len metamethod
  if (len < 0 || len > 1000000) raise(L, 2, "sweep: the list of sets has " + std::to_string(len) + " entries");
  int n = static_cast<int>(len);
  std::vector<std::vector<std::string>> sets(static_cast<size_t>(n));
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<double> durations;
  scenes.reserve(static_cast<size_t>(n));
  for (int i = 1; i <= n; ++i) {
    lua_geti(L, 2, i);
    if (!lua_istable(L, -1)) raise(L, 2, "sweep: set #" + std::to_string(i) + " is not a table");
    sets[i - 1] = assignments_from(L, lua_gettop(L));
    lua_pop(L, 1);
    std::unique_ptr<Scene> s;
    ResolvedScene rs = guarded(L, "sweep set #" + std::to_string(i) + " (" + describe_set(sets[i - 1]) + "): ",
                               [&] {
                                 s = build_scene(box, sets[i - 1]);
                                 return resolve_scene(*s, ctx.registry);
                               });
    check_sandbox_paths(L, rs, "sweep set #" + std::to_string(i) + ": ");
    if (uses_lua_plugin(ctx, plugin_kinds_names(rs))) lua_plugin = in_process = true;
    scenes.push_back(std::move(s));
    durations.push_back(rs.world.has("duration_s") ? rs.world.real("duration_s") : 0.0);
    if (backend == "slurm") plan.resolved.push_back(std::move(rs));
  }

  if (backend == "slurm") {
    // Cluster nodes run `scincus run`: a plugin living in this script's Lua
    // state cannot go there.
    if (lua_plugin) raise(L, 2, "sweep: backend 'slurm': the scene uses a plugin written in Lua, which runs only in this process");
    if (in_process) raise(L, 2, "sweep: option 'in_process' does not go with backend = \"slurm\"");
    plan.scene_path = box.path;
    plan.scene_assignments = box.assignments;
    plan.sets = sets;
    plan.sets_index = 2;
    plan.options_index = lua_istable(L, 3) ? 3 : 0;
    plan.out = out;
    plan.threads = threads;
    plan.jobs_given = jobs_given;
    plan.jobs = jobs;
    plan.check = check;
    plan.series = want_series;
    plan.quiet = quiet;
    sweep_on_slurm(L, plan);
    return 1;
  }

  std::string root;
  bool temp = out.empty();
  if (temp) {
    root = make_temp_dir(L, "sweep");
  } else {
    make_dirs(L, out);
    root = checked_path(L, out, Access::Write);
  }
  auto run_dir = [&](int i) { return sweep_run_dir(root, i); };

  lua_createtable(L, n, 0);
  int results = lua_gettop(L);

  if (in_process) {
    // Lua plugins live in this script's Lua state: one run after another, here.
    if (lua_plugin && jobs_given && jobs > 1 && !quiet)
      std::fprintf(stderr, "sweep: the scene uses a plugin written in Lua: its %d runs go one after another in "
                           "this process (jobs = %d ignored)\n", n, jobs);
    for (int i = 1; i <= n; ++i) {
      RunRequest req;
      std::string d = run_dir(i);
      remove_tree(d);
      req.out = d;
      req.quiet = quiet;
      req.threads = threads;
      req.check = false;
      req.series = want_series;
      lua_geti(L, 2, i);
      int p = lua_gettop(L);
      run_in_process(L, *scenes[static_cast<size_t>(i - 1)], req, p);
      if (temp) {
        lua_pushnil(L);
        lua_setfield(L, -2, "out");
      } else {
        std::string rel = out + "/" + fs::path(d).filename().string();
        lua_pushstring(L, rel.c_str());
        lua_setfield(L, -2, "out");
      }
      lua_seti(L, results, i);
      lua_pop(L, 1);
    }
  } else {
    if (ctx.executable.empty()) raise(L, 1, "sweep: cannot find the scincus executable");
    int per_child = threads > 0 ? threads : std::max(1, cores() / std::min(jobs, std::max(n, 1)));
    std::vector<Child> children(static_cast<size_t>(n));
    std::vector<size_t> running;
    int next = 0, done = 0, failed = 0;
    bool show = !quiet && isatty(STDERR_FILENO);
    auto start = Clock::now();
    auto last_shown = start - std::chrono::seconds(1);
    while (done < n) {
      while (static_cast<int>(running.size()) < jobs && next < n) {
        Child& c = children[static_cast<size_t>(next)];
        c.index = next + 1;
        c.dir = run_dir(c.index);
        remove_tree(c.dir);
        std::error_code ec;
        fs::create_directories(c.dir, ec);
        std::vector<std::string> argv = {ctx.executable, "run", box.path};
        for (const auto& p : ctx.options.plugin_path) {
          argv.push_back("--plugin-path");
          argv.push_back(p);
        }
        for (const auto& a : box.assignments) {
          argv.push_back("--set");
          argv.push_back(a);
        }
        for (const auto& a : sets[static_cast<size_t>(next)]) {
          argv.push_back("--set");
          argv.push_back(a);
        }
        argv.insert(argv.end(), {"--out", c.dir, "--quiet", "--threads", std::to_string(per_child)});
        c.pid = spawn_run(L, argv, c.dir);
        running.push_back(static_cast<size_t>(next));
        ++next;
      }
      bool any = false;
      for (size_t k = 0; k < running.size();) {
        Child& c = children[running[k]];
        int st = 0;
        pid_t r = waitpid(c.pid, &st, WNOHANG);
        if (r == c.pid) {
          unregister_child(c.pid);
          c.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
          c.status = c.exit_code == 0 ? "ok" : c.exit_code == 3 ? "failed" : "error";
          if (c.exit_code != 0) {
            c.error = tail_of(c.dir + "/stderr.log");
            if (c.error.empty()) c.error = "exit code " + std::to_string(c.exit_code);
            ++failed;
          }
          ++done;
          any = true;
          running.erase(running.begin() + static_cast<long>(k));
        } else {
          ++k;
        }
      }
      if (ctx.has_deadline && Clock::now() > ctx.deadline) {
        for (size_t k : running) {
          ::kill(children[k].pid, SIGKILL);
          int st = 0;
          waitpid(children[k].pid, &st, 0);
          unregister_child(children[k].pid);
        }
        if (show) std::fprintf(stderr, "\n");
        if (temp) remove_tree(root);
        raise_wall_limit(L);
      }
      auto now = Clock::now();
      if (show && (any || now - last_shown > std::chrono::milliseconds(500))) {
        std::vector<double> fractions;
        for (size_t k : running) {
          double d = durations[k];
          fractions.push_back(d > 0 ? std::min(1.0, child_sim_time(children[k].dir) / d) : 0.0);
        }
        progress_line(done, n, fractions, failed, std::chrono::duration<double>(now - start).count());
        last_shown = now;
      }
      if (!any && done < n) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (show) std::fprintf(stderr, "\n");
    for (int i = 1; i <= n; ++i) {
      const Child& c = children[static_cast<size_t>(i - 1)];
      lua_createtable(L, 0, 7);
      int r = lua_gettop(L);
      lua_geti(L, 2, i);
      lua_setfield(L, r, "params");
      lua_pushstring(L, c.status.c_str());
      lua_setfield(L, r, "status");
      lua_pushinteger(L, c.exit_code);
      lua_setfield(L, r, "exit_code");
      if (!c.error.empty()) {
        lua_pushstring(L, c.error.c_str());
        lua_setfield(L, r, "error");
      }
      push_summary_file(L, c.dir);
      lua_setfield(L, r, "summary");
      if (want_series) {
        push_series_dir(L, c.dir);
        lua_setfield(L, r, "series");
      }
      if (!temp) {
        std::string rel = out + "/" + fs::path(c.dir).filename().string();
        lua_pushstring(L, rel.c_str());
        lua_setfield(L, r, "out");
      }
      lua_seti(L, results, i);
    }
  }
  if (temp) remove_tree(root);

  if (check) {
    std::string failures;
    int count = 0;
    bool bad_input = false;
    for (int i = 1; i <= n; ++i) {
      lua_geti(L, results, i);
      lua_getfield(L, -1, "exit_code");
      int code = static_cast<int>(lua_tointeger(L, -1));
      lua_getfield(L, -2, "error");
      std::string err = lua_isstring(L, -1) ? lua_tostring(L, -1) : "";
      lua_pop(L, 3);
      if (code == 0) continue;
      ++count;
      if (code != 3) bad_input = true;
      if (count <= 3)
        failures += "\n  run #" + std::to_string(i) + " (" + describe_set(sets[static_cast<size_t>(i - 1)]) +
                    "): " + err;
    }
    if (count)
      raise(L, bad_input ? 2 : 3,
            "sweep: " + std::to_string(count) + " of " + std::to_string(n) +
                " runs failed (pass check = false to get their results):" + failures);
  }
  lua_pushvalue(L, results);
  return 1;
}

int l_cores(lua_State* L) {
  lua_pushinteger(L, cores());
  return 1;
}

}  // namespace

void open_scene_api(lua_State* L, int m) {
  luaL_newmetatable(L, kSceneMeta);
  lua_pushcfunction(L, l_scene_gc);
  lua_setfield(L, -2, "__gc");
  lua_pushcfunction(L, l_scene_tostring);
  lua_setfield(L, -2, "__tostring");
  lua_newtable(L);
  const luaL_Reg methods[] = {{"set", l_scene_set},
                              {"get", l_scene_get},
                              {"run", l_scene_run},
                              {"params", l_scene_params},
                              {"resolved_yaml", l_scene_resolved},
                              {"copy", l_scene_copy},
                              {"path", l_scene_path},
                              {"name", l_scene_name},
                              {nullptr, nullptr}};
  luaL_setfuncs(L, methods, 0);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);

  static const luaL_Reg functions[] = {{"load", l_load}, {"sweep", l_sweep}, {"cores", l_cores}, {nullptr, nullptr}};
  lua_pushvalue(L, m);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace lua
}  // namespace scincus
