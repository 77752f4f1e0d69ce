// scincus.load and the scene object (set, get, run); the sweeps are in sweep/.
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

#include "internal.h"
#include "scene_object.h"
#include "sweep.h"
#include "scincus/error.h"
#include "scincus/scene.h"

extern char** environ;

namespace fs = std::filesystem;

namespace scincus {
namespace lua {
namespace {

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
  if (fs::is_regular_file(f, ec)) push_json_file(L, f, true);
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

bool has_parent_component(const std::string& path) {
  for (const auto& part : fs::path(path)) if (part == "..") return true;
  return false;
}

}  // namespace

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

namespace {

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

  static const luaL_Reg functions[] = {{"load", l_load}, {nullptr, nullptr}};
  lua_pushvalue(L, m);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
  open_sweep_api(L, m);
}

}  // namespace lua
}  // namespace scincus
