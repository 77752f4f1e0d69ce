#pragma once
// The scene object of the Lua API (scincus.load) and the in-process run,
// shared by the scene API (scene.cpp) and the sweeps (sweep/).
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "internal.h"
#include "scincus/error.h"
#include "scincus/scene.h"

namespace scincus {
namespace lua {

inline constexpr const char* kSceneMeta = "scincus.Scene";

// A scene as the script sees it: the file plus the assignments made to it.
// Every changed scene is built afresh from the file and the assignments, never
// by copying a Scene: each is rebuilt from the file and the assignments.
struct SceneBox {
  std::unique_ptr<Scene> scene;
  std::string path;                  // as loaded (children of a sweep load it again)
  std::vector<std::string> assignments;  // KEY=VALUE, in the order set
};

inline std::unique_ptr<Scene> build_scene(const SceneBox& box, const std::vector<std::string>& extra) {
  auto s = std::make_unique<Scene>(Scene::load_file(box.path));
  for (const auto& a : box.assignments) s->set_assignment(a);
  for (const auto& a : extra) s->set_assignment(a);
  return s;
}

inline SceneBox& check_scene(lua_State* L, int index) {
  return *static_cast<SceneBox*>(luaL_checkudata(L, index, kSceneMeta));
}

inline SceneBox& push_scene(lua_State* L, SceneBox&& from) {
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

inline std::vector<std::pair<std::string, std::string>> plugin_kinds_names(const ResolvedScene& rs) {
  std::vector<std::pair<std::string, std::string>> out;
  if (rs.robot) out.emplace_back(kind::kRobot, rs.robot->type_name);
  if (rs.gait) out.emplace_back(kind::kGait, rs.gait->type_name);
  for (const auto& c : rs.contacts) out.emplace_back(kind::kContact, c->type_name);
  for (const auto& s : rs.sensors) out.emplace_back(kind::kSensor, s->type_name);
  return out;
}

/// What scene:run() and an in-process sweep ask of a run.
struct RunRequest {
  std::string out;  // empty: a temporary directory, removed after reading
  int threads = 0;
  bool quiet = false;
  bool check = true;
  bool series = true;
};

/// Collects KEY=VALUE assignments from (key, value) or a table {key = value}.
std::vector<std::string> assignments_from(lua_State* L, int first);
/// Raises unless every key of the options table at `t` is in `known`.
void check_options(lua_State* L, int t, std::initializer_list<const char*> known, const char* what);
/// Under --sandbox, refuses a scene whose path-typed parameters leave the sandbox.
void check_sandbox_paths(lua_State* L, const ResolvedScene& rs, const std::string& what);
/// Runs a scene in this process and pushes the result table.
void run_in_process(lua_State* L, const Scene& scene, const RunRequest& req, int params_index);
/// Adds scincus.sweep and scincus.cores to the module table at `module_index` (sweep/local.cpp).
void open_sweep_api(lua_State* L, int module_index);

}  // namespace lua
}  // namespace scincus
