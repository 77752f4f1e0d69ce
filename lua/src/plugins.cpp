// Plugins written in Lua: scincus.gait and scincus.sensor register a gait or a
// sensor into the script's registry, under a name a YAML scene can use.
// They live in the script's Lua state, so runs that use them run in this
// process (a sweep over such a scene runs its runs one after another).
#include <algorithm>
#include <cmath>
#include <memory>

#include "internal.h"
#include "scincus/error.h"
#include "scincus/plugin.h"
#include "scincus/locomotion/robot.h"
#include "scincus/world.h"

namespace scincus {
namespace lua {
namespace {

int traceback_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (!msg) msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  luaL_traceback(L, L, msg, 1);
  return 1;
}

// Pushes a plugin instance's validated parameters as a Lua table.
void push_params(lua_State* L, const ParamSet& ps) {
  lua_newtable(L);
  for (const auto& kv : ps.values()) {
    const Value& v = kv.second;
    if (const double* d = std::get_if<double>(&v)) lua_pushnumber(L, *d);
    else if (const long long* i = std::get_if<long long>(&v)) lua_pushinteger(L, *i);
    else if (const bool* b = std::get_if<bool>(&v)) lua_pushboolean(L, *b);
    else if (const std::string* s = std::get_if<std::string>(&v)) lua_pushlstring(L, s->data(), s->size());
    else if (const Vec3* x = std::get_if<Vec3>(&v)) {
      lua_createtable(L, 3, 0);
      for (int k = 0; k < 3; ++k) {
        lua_pushnumber(L, (*x)[k]);
        lua_seti(L, -2, k + 1);
      }
    } else if (const auto* list = std::get_if<std::vector<double>>(&v)) {
      lua_createtable(L, static_cast<int>(list->size()), 0);
      for (size_t k = 0; k < list->size(); ++k) {
        lua_pushnumber(L, (*list)[k]);
        lua_seti(L, -2, static_cast<lua_Integer>(k + 1));
      }
    } else {
      continue;  // records are not declared by Lua plugins
    }
    lua_setfield(L, -2, kv.first.c_str());
  }
}

double param_or(const ParamSet& ps, const char* name, double def) {
  auto it = ps.values().find(name);
  if (it == ps.values().end()) return def;
  if (const double* d = std::get_if<double>(&it->second)) return *d;
  if (const long long* i = std::get_if<long long>(&it->second)) return static_cast<double>(*i);
  return def;
}

class LuaPluginBase {
 protected:
  LuaPluginBase(Context* ctx, int fn_ref, std::string plugin, const ParamSet& params)
      : ctx_(ctx), fn_ref_(fn_ref), plugin_(std::move(plugin)), params_(params) {}
  ~LuaPluginBase() {
    if (params_ref_ != LUA_NOREF && ctx_->L) luaL_unref(ctx_->L, LUA_REGISTRYINDEX, params_ref_);
  }
  void make_params_table() {
    push_params(ctx_->L, params_);
    params_ref_ = luaL_ref(ctx_->L, LUA_REGISTRYINDEX);
  }
  // Calls the function at fn_ref_ with the arguments pushed by push_args;
  // leaves its one result on the stack and returns the stack index of the
  // message handler (to pop down to). On a Lua error records it and throws.
  template <class PushArgs>
  int call(int nargs, PushArgs&& push_args) {
    lua_State* L = ctx_->L;
    lua_pushcfunction(L, traceback_handler);
    int base = lua_gettop(L);
    lua_rawgeti(L, LUA_REGISTRYINDEX, fn_ref_);
    push_args(L);
    if (lua_pcall(L, nargs, 1, base) != LUA_OK) {
      std::string msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error)";
      lua_settop(L, base - 1);
      fail(msg);
    }
    return base;
  }
  [[noreturn]] void fail(const std::string& msg) {
    std::string full = plugin_ + ": " + msg;
    if (ctx_->plugin_error.empty()) ctx_->plugin_error = full;
    throw SimulationError(full);
  }

  Context* ctx_;
  int fn_ref_;
  std::string plugin_;  // "gait 'name'"
  ParamSet params_;
  int params_ref_ = LUA_NOREF;
};

// ---------------------------------------------------------------- gait

class LuaGait : public GaitPlugin, LuaPluginBase {
 public:
  LuaGait(Context* ctx, int fn_ref, const std::string& name, const ParamSet& params)
      : LuaPluginBase(ctx, fn_ref, "Lua gait '" + name + "'", params) {}

  void setup(World& world) override {
    joints_ = robot_info(world).joints.size();
    make_params_table();
    // The swim summary needs the gait's frequency and wave: taken from the
    // parameters of those names when the gait declares them.
    if (params_.has("frequency_hz")) {
      GaitInfo info;
      info.present = true;
      info.frequency_hz = param_or(params_, "frequency_hz", 0.0);
      info.wavelengths_on_body = param_or(params_, "wavelengths_on_body", param_or(params_, "wavelengths", param_or(params_, "xi", 1.0)));
      info.amplitude_rad = param_or(params_, "beta0_rad", param_or(params_, "amplitude_rad", 0.0));
      info.A_over_lambda = param_or(params_, "A_over_lambda", 0.0);
      info.ramp_cycles = param_or(params_, "ramp_cycles", info.ramp_cycles);
      info.start_s = param_or(params_, "start_s", 0.0);
      publish_gait(world, info, instance_name);
    }
  }

  void joint_angles_rad(double t_s, std::vector<double>& angles_rad) override {
    if (angles_rad.empty()) angles_rad.resize(joints_);
    lua_State* L = ctx_->L;
    const lua_Integer n = static_cast<lua_Integer>(angles_rad.size()) + 1;
    for (size_t j = 0; j < angles_rad.size(); ++j) {
      int base = call(4, [&](lua_State* S) {
        lua_pushinteger(S, static_cast<lua_Integer>(j) + 1);
        lua_pushnumber(S, t_s);
        lua_pushinteger(S, n);
        lua_rawgeti(S, LUA_REGISTRYINDEX, params_ref_);
      });
      int isnum = 0;
      double a = lua_tonumberx(L, -1, &isnum);
      if (!isnum || !std::isfinite(a)) {
        std::string got = isnum ? "a non-finite number" : std::string("a ") + luaL_typename(L, -1);
        lua_settop(L, base - 1);
        fail("returned " + got + " for joint " + std::to_string(j + 1) + " at t = " + std::to_string(t_s) +
             " s (an angle in radians expected)");
      }
      angles_rad[j] = a;
      lua_settop(L, base - 1);
    }
  }

 private:
  size_t joints_ = 0;
};

// ---------------------------------------------------------------- sensor

class LuaSensor : public SensorPlugin, LuaPluginBase {
 public:
  LuaSensor(Context* ctx, int fn_ref, int finish_ref, const std::string& name, const ParamSet& params,
            std::vector<std::string> columns)
      : LuaPluginBase(ctx, fn_ref, "Lua sensor '" + name + "'", params),
        finish_ref_(finish_ref),
        columns_(std::move(columns)) {}

  void setup(World& world) override {
    (void)world;
    make_params_table();
    rate_hz_ = param_or(params_, "rate_hz", 100.0);
  }

  void sample(World& world) override {
    const double t = world.time_s();
    const double period = 1.0 / rate_hz_;
    if (t + 0.5 * world.dt_s() < next_index_ * period) return;
    while (next_index_ * period <= t + 0.5 * world.dt_s()) ++next_index_;
    lua_State* L = ctx_->L;
    int base = call(2, [&](lua_State* S) {
      push_state(S, world);
      lua_rawgeti(S, LUA_REGISTRYINDEX, params_ref_);
    });
    if (lua_isnil(L, -1)) {
      lua_settop(L, base - 1);
      return;
    }
    if (!lua_istable(L, -1)) {
      std::string got = luaL_typename(L, -1);
      lua_settop(L, base - 1);
      fail("returned a " + got + " (a table of numbers, or nil, expected)");
    }
    int res = lua_gettop(L);
    if (!series_.is_open() && !opened_) {
      if (columns_.empty()) {
        lua_pushnil(L);
        while (lua_next(L, res)) {
          lua_pop(L, 1);
          if (lua_type(L, -1) == LUA_TSTRING && std::string(lua_tostring(L, -1)) != "t_s")
            columns_.push_back(lua_tostring(L, -1));
        }
        std::sort(columns_.begin(), columns_.end());
      }
      std::vector<std::string> header = {"t_s"};
      header.insert(header.end(), columns_.begin(), columns_.end());
      series_ = world.open_series(instance_name, header);
      opened_ = true;
    }
    std::vector<double> row = {t};
    for (const auto& c : columns_) {
      lua_getfield(L, res, c.c_str());
      int isnum = 0;
      double v = lua_tonumberx(L, -1, &isnum);
      if (!isnum && !lua_isnil(L, -1)) {
        std::string got = luaL_typename(L, -1);
        lua_settop(L, base - 1);
        fail("value '" + c + "' is a " + got + ", not a number");
      }
      row.push_back(isnum ? v : std::nan(""));
      lua_pop(L, 1);
    }
    lua_settop(L, base - 1);
    series_.append(row);
  }

  // Whatever the script's function keeps in its Lua state is not saved.
  bool supports_checkpoint() const override { return false; }

  void finish(World& world) override {
    if (finish_ref_ == LUA_NOREF) return;
    lua_State* L = ctx_->L;
    int saved_fn = fn_ref_;
    fn_ref_ = finish_ref_;
    int base = 0;
    try {
      base = call(1, [&](lua_State* S) { lua_rawgeti(S, LUA_REGISTRYINDEX, params_ref_); });
    } catch (...) {
      fn_ref_ = saved_fn;
      throw;
    }
    fn_ref_ = saved_fn;
    if (lua_istable(L, -1)) {
      int res = lua_gettop(L);
      lua_pushnil(L);
      while (lua_next(L, res)) {
        if (lua_type(L, -2) == LUA_TSTRING) {
          std::string key = lua_tostring(L, -2);
          if (lua_isinteger(L, -1)) world.summary().set(key, static_cast<long long>(lua_tointeger(L, -1)));
          else if (lua_type(L, -1) == LUA_TNUMBER) world.summary().set(key, lua_tonumber(L, -1));
          else if (lua_isboolean(L, -1)) world.summary().set(key, lua_toboolean(L, -1) != 0);
          else if (lua_type(L, -1) == LUA_TSTRING) world.summary().set(key, std::string(lua_tostring(L, -1)));
        }
        lua_pop(L, 1);
      }
    }
    lua_settop(L, base - 1);
  }

 private:
  static void set_num(lua_State* L, const char* k, double v) {
    lua_pushnumber(L, v);
    lua_setfield(L, -2, k);
  }

  // The state table a sensor function receives.
  static void push_state(lua_State* L, World& world) {
    const RobotInfo& robot = robot_info(world);
    lua_createtable(L, 0, 10);
    set_num(L, "t_s", world.time_s());
    set_num(L, "dt_s", world.dt_s());
    lua_pushinteger(L, world.step_index());
    lua_setfield(L, -2, "step");
    lua_pushinteger(L, static_cast<lua_Integer>(robot.segments.size()));
    lua_setfield(L, -2, "n");
    // Robot segments, head first: position, velocity, yaw.
    lua_createtable(L, static_cast<int>(robot.segments.size()), 0);
    Vec3 com = Vec3::Zero();
    double mass = 0.0;
    for (size_t i = 0; i < robot.segments.size(); ++i) {
      BodyHandle b = robot.segments[i];
      Pose p = world.body_pose(b);
      Vec3 v = world.body_linear_velocity(b);
      double m = world.body_desc(b).mass_kg;
      com += m * p.position_m;
      mass += m;
      const Quat& q = p.orientation;
      double yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
      lua_createtable(L, 0, 7);
      set_num(L, "x", p.position_m.x());
      set_num(L, "y", p.position_m.y());
      set_num(L, "z", p.position_m.z());
      set_num(L, "vx", v.x());
      set_num(L, "vy", v.y());
      set_num(L, "vz", v.z());
      set_num(L, "yaw", yaw);
      lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
    }
    lua_setfield(L, -2, "bodies");
    if (mass > 0) {
      com /= mass;
      lua_createtable(L, 0, 3);
      set_num(L, "x", com.x());
      set_num(L, "y", com.y());
      set_num(L, "z", com.z());
      lua_setfield(L, -2, "com");
    }
    // Joints, head first (joint i links segments i and i + 1).
    const int nj = static_cast<int>(robot.joints.size());
    lua_createtable(L, nj, 0);
    for (int j = 0; j < nj; ++j) {
      lua_pushnumber(L, world.joint_angle_rad(robot.joints[static_cast<size_t>(j)]));
      lua_seti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "joints");
    lua_createtable(L, nj, 0);
    for (int j = 0; j < nj; ++j) {
      lua_pushnumber(L, world.joint_target_rad(robot.joints[static_cast<size_t>(j)]));
      lua_seti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "targets");
    lua_createtable(L, nj, 0);
    for (int j = 0; j < nj; ++j) {
      lua_pushnumber(L, world.joint_torque_N_m(robot.joints[static_cast<size_t>(j)]));
      lua_seti(L, -2, j + 1);
    }
    lua_setfield(L, -2, "torques");
  }

  int finish_ref_;
  std::vector<std::string> columns_;
  double rate_hz_ = 100.0;
  long long next_index_ = 0;
  bool opened_ = false;
  Series series_;
};

// ---------------------------------------------------------------- declarations

double field_number(lua_State* L, int t, const char* name, double def, bool& present) {
  lua_getfield(L, t, name);
  present = !lua_isnil(L, -1);
  double v = def;
  if (present) {
    int ok = 0;
    v = lua_tonumberx(L, -1, &ok);
    if (!ok) {
      lua_pop(L, 1);
      raise(L, 2, std::string("parameter declaration: '") + name + "' must be a number");
    }
  }
  lua_pop(L, 1);
  return v;
}

std::string field_string(lua_State* L, int t, const char* name) {
  lua_getfield(L, t, name);
  std::string v = lua_isstring(L, -1) ? lua_tostring(L, -1) : "";
  lua_pop(L, 1);
  return v;
}

// One parameter: `name = default` or `name = {default=, type=, unit=, doc=, min=, max=, choices=}`.
ParamDecl decl_from_lua(lua_State* L, const std::string& name, int index) {
  index = lua_absindex(L, index);
  switch (lua_type(L, index)) {
    case LUA_TNUMBER: return real_param(name, lua_tonumber(L, index), "", "");
    case LUA_TBOOLEAN: return bool_param(name, lua_toboolean(L, index) != 0, "");
    case LUA_TSTRING: return string_param(name, lua_tostring(L, index), "");
    case LUA_TTABLE: break;
    default: raise(L, 2, "parameter '" + name + "': a default value or a declaration table expected");
  }
  std::string type = field_string(L, index, "type");
  lua_getfield(L, index, "default");
  int def = lua_gettop(L);
  bool has_default = !lua_isnil(L, def);
  if (type.empty()) {
    if (lua_type(L, def) == LUA_TBOOLEAN) type = "bool";
    else if (lua_type(L, def) == LUA_TSTRING) type = "string";
    else if (lua_istable(L, def)) type = "real_list";
    else type = "real";
  }
  std::string unit = field_string(L, index, "unit");
  std::string doc = field_string(L, index, "doc");
  ParamDecl d;
  if (type == "real") {
    d = has_default ? real_param(name, luaL_checknumber(L, def), unit, doc) : required_real_param(name, unit, doc);
  } else if (type == "int") {
    d = int_param(name, has_default ? luaL_checkinteger(L, def) : 0, doc);
    d.unit = unit;
    if (!has_default) d.default_value.reset();
  } else if (type == "bool") {
    d = bool_param(name, has_default && lua_toboolean(L, def), doc);
    if (!has_default) d.default_value.reset();
  } else if (type == "string") {
    d = string_param(name, has_default ? luaL_checkstring(L, def) : "", doc);
    if (!has_default) d.default_value.reset();
  } else if (type == "choice") {
    std::vector<std::string> choices;
    lua_getfield(L, index, "choices");
    if (!lua_istable(L, -1)) raise(L, 2, "parameter '" + name + "': a choice needs a list 'choices'");
    for (lua_Integer i = 1; i <= luaL_len(L, -1); ++i) {
      lua_geti(L, -1, i);
      choices.push_back(luaL_checkstring(L, -1));
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    d = choice_param(name, has_default ? luaL_checkstring(L, def) : "", choices, doc);
    if (!has_default) d.default_value.reset();
  } else if (type == "real_list") {
    d = real_list_param(name, has_default ? check_number_list(L, def, name.c_str()) : std::vector<double>{}, unit,
                        doc);
    if (!has_default) d.default_value.reset();
  } else {
    raise(L, 2, "parameter '" + name + "': unknown type '" + type +
                    "' (real, int, bool, string, choice, real_list)");
  }
  lua_pop(L, 1);  // default
  bool present = false;
  double lo = field_number(L, index, "min", -INFINITY, present);
  if (present) d.min = lo;
  double hi = field_number(L, index, "max", INFINITY, present);
  if (present) d.max = hi;
  lua_getfield(L, index, "optional");
  if (lua_toboolean(L, -1)) d.optional = true;
  lua_pop(L, 1);
  return d;
}

std::vector<ParamDecl> decls_from_lua(lua_State* L, int index) {
  std::vector<ParamDecl> out;
  if (lua_isnoneornil(L, index)) return out;
  index = lua_absindex(L, index);
  luaL_checktype(L, index, LUA_TTABLE);
  std::vector<std::string> names;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) raise(L, 2, "parameter names are strings");
    names.push_back(lua_tostring(L, -1));
  }
  std::sort(names.begin(), names.end());
  for (const auto& n : names) {
    lua_getfield(L, index, n.c_str());
    out.push_back(decl_from_lua(L, n, -1));
    lua_pop(L, 1);
  }
  return out;
}

void add_lua_plugin(lua_State* L, PluginInfo info) {
  Context& ctx = context(L);
  // A plugin of the same name from a library is refused; a Lua one is replaced.
  bool replaced = false;
  for (auto& p : ctx.lua_plugins) {
    if (p.kind == info.kind && p.name == info.name) {
      p = info;
      replaced = true;
    }
  }
  if (!replaced) {
    if (const PluginInfo* existing = ctx.registry.find(info.kind, info.name))
      raise(L, 2, info.kind + " '" + info.name + "' is already defined by " + existing->library);
    ctx.lua_plugins.push_back(info);
  }
  std::string err;
  try {
    Registry fresh = default_registry(ctx.options.plugin_path);
    fresh.current_library = "Lua script " + ctx.script_path;
    for (const auto& p : ctx.lua_plugins) fresh.add(p);
    ctx.registry = std::move(fresh);
  } catch (const std::exception& e) {
    err = e.what();
  }
  if (!err.empty()) raise(L, 2, err);
}

// scincus.gait(name, function(joint, t_s, n, params) return angle_rad end [, params_decl [, {doc=}]])
int l_gait(lua_State* L) {
  Context& ctx = context(L);
  std::string name = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  if (name.empty()) raise(L, 2, "scincus.gait: an empty name");
  std::vector<ParamDecl> decls = decls_from_lua(L, 3);
  std::string doc = "gait written in Lua";
  if (lua_istable(L, 4)) {
    std::string d = field_string(L, 4, "doc");
    if (!d.empty()) doc = d;
  }
  lua_pushvalue(L, 2);
  int ref = luaL_ref(L, LUA_REGISTRYINDEX);
  PluginInfo info;
  info.kind = kind::kGait;
  info.name = name;
  info.version = "lua";
  info.doc = doc;
  info.params = decls;
  Context* c = &ctx;
  info.factory = [c, ref, name](const ParamSet& ps) -> std::unique_ptr<PluginBase> {
    return std::make_unique<LuaGait>(c, ref, name, ps);
  };
  add_lua_plugin(L, std::move(info));
  return 0;
}

// scincus.sensor(name, function(state, params) return {col = value} end,
//                {rate_hz=, columns=, params=, finish=function(params) end, doc=})
int l_sensor(lua_State* L) {
  Context& ctx = context(L);
  std::string name = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  if (name.empty()) raise(L, 2, "scincus.sensor: an empty name");
  double rate = 100.0;
  std::vector<std::string> columns;
  std::vector<ParamDecl> decls;
  std::string doc = "sensor written in Lua";
  int finish_ref = LUA_NOREF;
  if (!lua_isnoneornil(L, 3)) {
    luaL_checktype(L, 3, LUA_TTABLE);
    bool present = false;
    rate = field_number(L, 3, "rate_hz", 100.0, present);
    if (!(rate > 0)) raise(L, 2, "scincus.sensor: rate_hz must be positive");
    lua_getfield(L, 3, "columns");
    if (lua_istable(L, -1))
      for (lua_Integer i = 1; i <= luaL_len(L, -1); ++i) {
        lua_geti(L, -1, i);
        columns.push_back(luaL_checkstring(L, -1));
        lua_pop(L, 1);
      }
    lua_pop(L, 1);
    lua_getfield(L, 3, "params");
    decls = decls_from_lua(L, lua_gettop(L));
    lua_pop(L, 1);
    std::string d = field_string(L, 3, "doc");
    if (!d.empty()) doc = d;
    lua_getfield(L, 3, "finish");
    if (lua_isfunction(L, -1)) finish_ref = luaL_ref(L, LUA_REGISTRYINDEX);
    else lua_pop(L, 1);
  }
  for (const auto& d : decls)
    if (d.name == "rate_hz") raise(L, 2, "scincus.sensor: 'rate_hz' is declared by every sensor");
  ParamDecl rate_decl = real_param("rate_hz", rate, "Hz", "sampling rate");
  rate_decl.above(0.0);
  decls.insert(decls.begin(), rate_decl);
  lua_pushvalue(L, 2);
  int ref = luaL_ref(L, LUA_REGISTRYINDEX);
  PluginInfo info;
  info.kind = kind::kSensor;
  info.name = name;
  info.version = "lua";
  info.doc = doc;
  info.params = decls;
  Context* c = &ctx;
  info.factory = [c, ref, finish_ref, name, columns](const ParamSet& ps) -> std::unique_ptr<PluginBase> {
    return std::make_unique<LuaSensor>(c, ref, finish_ref, name, ps, columns);
  };
  add_lua_plugin(L, std::move(info));
  return 0;
}

// scincus.plugins([kind]) -> list of {kind=, name=, library=, doc=}
int l_plugins(lua_State* L) {
  Context& ctx = context(L);
  std::string k = luaL_optstring(L, 1, "");
  lua_newtable(L);
  lua_Integer i = 1;
  for (const PluginInfo* p : ctx.registry.all()) {
    if (!k.empty() && p->kind != k) continue;
    lua_createtable(L, 0, 4);
    lua_pushstring(L, p->kind.c_str());
    lua_setfield(L, -2, "kind");
    lua_pushstring(L, p->name.c_str());
    lua_setfield(L, -2, "name");
    lua_pushstring(L, p->library.c_str());
    lua_setfield(L, -2, "library");
    lua_pushstring(L, p->doc.c_str());
    lua_setfield(L, -2, "doc");
    lua_seti(L, -2, i++);
  }
  return 1;
}

}  // namespace

void open_plugin_api(lua_State* L, int m) {
  static const luaL_Reg functions[] = {{"gait", l_gait}, {"sensor", l_sensor}, {"plugins", l_plugins}, {nullptr, nullptr}};
  lua_pushvalue(L, m);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace lua
}  // namespace scincus
