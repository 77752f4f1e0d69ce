// `scincus script`: the Lua state, the sandbox, the wall-clock limit and the
// top level (file:line and a traceback on error, exit codes).
#include "scincus/lua/script.h"

#include <unistd.h>

#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <regex>
#include <thread>

#include "internal.h"
#include "scincus/scene.h"
#include "scincus/version.h"

namespace fs = std::filesystem;

namespace scincus {
namespace lua {
namespace {

// ---------------------------------------------------------------- memory

void* counting_alloc(void* ud, void* ptr, size_t osize, size_t nsize) {
  Context* ctx = static_cast<Context*>(ud);
  size_t old = ptr ? osize : 0;
  if (nsize == 0) {
    std::free(ptr);
    ctx->mem_used -= old;
    return nullptr;
  }
  if (ctx->mem_limit && nsize > old && ctx->mem_used + (nsize - old) > ctx->mem_limit) return nullptr;
  void* p = std::realloc(ptr, nsize);
  if (!p) return nullptr;
  ctx->mem_used = ctx->mem_used - old + nsize;
  return p;
}

int panic(lua_State* L) {
  const char* msg = lua_tostring(L, -1);
  std::fprintf(stderr, "scincus script: unprotected Lua error: %s\n", msg ? msg : "?");
  std::fflush(stderr);
  std::_Exit(1);
}

// ---------------------------------------------------------------- wall clock

void wall_hook(lua_State* L, lua_Debug* ar) {
  (void)ar;
  Context& ctx = context(L);
  if (!ctx.wall_exceeded && !(ctx.has_deadline && Clock::now() > ctx.deadline)) return;
  ctx.wall_exceeded = true;
  // From now on every instruction fails, so a script cannot catch the error
  // with pcall and carry on.
  lua_sethook(L, wall_hook, LUA_MASKCOUNT, 1);
  lua_Debug here;
  std::string where;
  if (lua_getstack(L, 0, &here) && lua_getinfo(L, "Sl", &here) && here.currentline > 0)
    where = std::string(here.short_src) + ":" + std::to_string(here.currentline) + ": ";
  char buf[128];
  std::snprintf(buf, sizeof buf, "wall-clock limit of %g s exceeded", ctx.wall_limit_s);
  ctx.raised_message = where + buf;
  ctx.raised_code = 2;
  lua_pushlstring(L, ctx.raised_message.data(), ctx.raised_message.size());
  lua_error(L);
}

// A last resort for a script stuck inside one C function (a pathological
// pattern match, a blocking read): the process ends some time after the limit.
class Watchdog {
 public:
  Watchdog(Clock::time_point deadline, double limit_s) {
    thread_ = std::thread([this, deadline, limit_s] {
      std::unique_lock<std::mutex> lock(mutex_);
      auto hard = deadline + std::chrono::seconds(30);
      if (cv_.wait_until(lock, hard, [this] { return stop_; })) return;
      std::fprintf(stderr, "scincus script: wall-clock limit of %g s exceeded; stopping\n", limit_s);
      std::fflush(stderr);
      kill_children();
      std::_Exit(2);
    });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

// ---------------------------------------------------------------- sandbox

// Wrappers that check a file name against the sandbox, then call the
// original function (upvalue 1) with the checked name.
int forward_checked(lua_State* L, int name_arg, Access access) {
  if (lua_type(L, name_arg) == LUA_TSTRING) {
    std::string p = checked_path(L, lua_tostring(L, name_arg), access);
    lua_pushlstring(L, p.data(), p.size());
    lua_replace(L, name_arg);
  }
  int nargs = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, nargs, LUA_MULTRET);
  return lua_gettop(L);
}

int sb_io_open(lua_State* L) {
  const char* name = luaL_checkstring(L, 1);
  const char* mode = luaL_optstring(L, 2, "r");
  (void)name;
  bool write = std::strpbrk(mode, "wa+") != nullptr;
  return forward_checked(L, 1, write ? Access::Write : Access::Read);
}

int sb_io_lines(lua_State* L) {
  if (lua_isnoneornil(L, 1)) return forward_checked(L, 1, Access::Read);
  luaL_checkstring(L, 1);
  return forward_checked(L, 1, Access::Read);
}

int sb_io_input(lua_State* L) { return forward_checked(L, 1, Access::Read); }
int sb_io_output(lua_State* L) { return forward_checked(L, 1, Access::Write); }

int sb_os_remove(lua_State* L) {
  luaL_checkstring(L, 1);
  return forward_checked(L, 1, Access::Write);
}

int sb_os_rename(lua_State* L) {
  std::string a = checked_path(L, luaL_checkstring(L, 1), Access::Write);
  std::string b = checked_path(L, luaL_checkstring(L, 2), Access::Write);
  lua_settop(L, 0);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushlstring(L, a.data(), a.size());
  lua_pushlstring(L, b.data(), b.size());
  lua_call(L, 2, LUA_MULTRET);
  return lua_gettop(L);
}

// load(chunk [, chunkname [, mode [, env]]]) with mode forced to text:
// precompiled chunks can crash the interpreter.
int sb_load(lua_State* L) {
  int nargs = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushvalue(L, 1);
  if (nargs >= 2) lua_pushvalue(L, 2); else lua_pushnil(L);
  lua_pushliteral(L, "t");
  int n = 3;
  if (nargs >= 4) {
    lua_pushvalue(L, 4);
    n = 4;
  }
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L) - nargs;
}

int sb_loadfile(lua_State* L) {
  std::string p = checked_path(L, luaL_checkstring(L, 1), Access::Read);
  int nargs = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_pushlstring(L, p.data(), p.size());
  lua_pushliteral(L, "t");
  int n = 2;
  if (nargs >= 3) {
    lua_pushvalue(L, 3);
    n = 3;
  }
  lua_call(L, n, LUA_MULTRET);
  return lua_gettop(L) - nargs;
}

int sb_dofile(lua_State* L) {
  std::string p = checked_path(L, luaL_checkstring(L, 1), Access::Read);
  lua_settop(L, 0);
  if (luaL_loadfilex(L, p.c_str(), "t") != LUA_OK) return lua_error(L);
  lua_call(L, 0, LUA_MULTRET);
  return lua_gettop(L);
}

// package.searchers[2] in a sandbox: Lua files next to the script only.
int sb_searcher(lua_State* L) {
  Context& ctx = context(L);
  std::string name = luaL_checkstring(L, 1);
  static const std::regex ok("[A-Za-z0-9_]+(\\.[A-Za-z0-9_]+)*");
  if (!std::regex_match(name, ok)) {
    lua_pushfstring(L, "\n\tsandbox: module name '%s' refused (letters, digits, '_' and '.' only)",
                    name.c_str());
    return 1;
  }
  std::string rel = name;
  for (char& c : rel)
    if (c == '.') c = '/';
  std::string file = ctx.script_dir + "/" + rel + ".lua";
  std::string canon = canonical_for_check(file);
  std::error_code ec;
  if (canon.empty() || !path_is_under(canon, ctx.script_dir) || !fs::is_regular_file(canon, ec)) {
    lua_pushfstring(L, "\n\tno file '%s' (a sandboxed script may require Lua files next to it only)",
                    file.c_str());
    return 1;
  }
  if (luaL_loadfilex(L, canon.c_str(), "t") != LUA_OK)
    return luaL_error(L, "error loading module '%s' from file '%s':\n\t%s", name.c_str(), canon.c_str(),
                      lua_tostring(L, -1));
  lua_pushlstring(L, canon.data(), canon.size());
  return 2;
}

void replace_with_checked(lua_State* L, const char* lib, const char* name, lua_CFunction f) {
  lua_getglobal(L, lib);
  lua_getfield(L, -1, name);
  lua_pushcclosure(L, f, 1);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

void remove_field(lua_State* L, const char* lib, const char* name) {
  lua_getglobal(L, lib);
  lua_pushnil(L);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

void install_sandbox(lua_State* L) {
  Context& ctx = context(L);
  // Base library.
  lua_getglobal(L, "load");
  lua_pushcclosure(L, sb_load, 1);
  lua_setglobal(L, "load");
  lua_getglobal(L, "loadfile");
  lua_pushcclosure(L, sb_loadfile, 1);
  lua_setglobal(L, "loadfile");
  lua_pushcfunction(L, sb_dofile);
  lua_setglobal(L, "dofile");

  // io: files through the sandbox check; no processes, no temporary files elsewhere.
  replace_with_checked(L, "io", "open", sb_io_open);
  replace_with_checked(L, "io", "lines", sb_io_lines);
  replace_with_checked(L, "io", "input", sb_io_input);
  replace_with_checked(L, "io", "output", sb_io_output);
  remove_field(L, "io", "popen");
  remove_field(L, "io", "tmpfile");

  // os: time only, and file removal/renaming under the output directory.
  replace_with_checked(L, "os", "remove", sb_os_remove);
  replace_with_checked(L, "os", "rename", sb_os_rename);
  for (const char* f : {"execute", "exit", "getenv", "setlocale", "tmpname"}) remove_field(L, "os", f);

  // package: no C modules, Lua files next to the script only.
  lua_getglobal(L, "package");
  lua_pushnil(L);
  lua_setfield(L, -2, "loadlib");
  lua_pushnil(L);
  lua_setfield(L, -2, "searchpath");
  lua_pushliteral(L, "");
  lua_setfield(L, -2, "cpath");
  std::string path = ctx.script_dir + "/?.lua";
  lua_pushlstring(L, path.data(), path.size());
  lua_setfield(L, -2, "path");
  lua_getfield(L, -1, "searchers");
  lua_geti(L, -1, 1);  // the preload searcher
  lua_createtable(L, 2, 0);
  lua_insert(L, -2);
  lua_seti(L, -2, 1);
  lua_pushcfunction(L, sb_searcher);
  lua_seti(L, -2, 2);
  lua_setfield(L, -3, "searchers");
  lua_pop(L, 2);  // old searchers, package
  // The loaded-module cache still holds the removed functions' libraries by
  // name; drop the ones a script must not reach.
  lua_getfield(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  lua_pushnil(L);
  lua_setfield(L, -2, "debug");
  lua_pop(L, 1);

  // debug: hooks could remove the wall-clock limit; keep the traceback only.
  lua_getglobal(L, "debug");
  lua_getfield(L, -1, "traceback");
  lua_createtable(L, 0, 1);
  lua_insert(L, -2);
  lua_setfield(L, -2, "traceback");
  lua_setglobal(L, "debug");
  lua_pop(L, 1);
}

// ---------------------------------------------------------------- errors

int message_handler(lua_State* L) {
  Context& ctx = context(L);
  std::string msg;
  if (const char* s = lua_tostring(L, 1)) {
    msg = s;
  } else if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) {
    msg = lua_tostring(L, -1);
    lua_pop(L, 1);
  } else {
    msg = std::string("(error object is a ") + luaL_typename(L, 1) + " value)";
  }
  int code = 2;
  if (!ctx.raised_message.empty() && msg == ctx.raised_message) code = ctx.raised_code;
  if (ctx.wall_exceeded) code = 2;
  lua_sethook(L, nullptr, 0, 0);  // the traceback must not trip the wall-clock hook
  luaL_traceback(L, L, msg.c_str(), 1);
  lua_pushinteger(L, code);
  lua_setfield(L, LUA_REGISTRYINDEX, "scincus.exit_code");
  return 1;
}

void push_args(lua_State* L, const ScriptOptions& options) {
  lua_createtable(L, static_cast<int>(options.args.size()), 1);
  lua_pushstring(L, options.script_path.c_str());
  lua_seti(L, -2, 0);
  for (size_t i = 0; i < options.args.size(); ++i) {
    lua_pushstring(L, options.args[i].c_str());
    lua_seti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

int open_module(lua_State* L) {
  Context& ctx = context(L);
  lua_newtable(L);
  int m = lua_gettop(L);
  lua_pushstring(L, kVersionString);
  lua_setfield(L, m, "version");
  lua_pushinteger(L, kSdkVersion);
  lua_setfield(L, m, "sdk_version");
  push_args(L, ctx.options);
  lua_pushnil(L);
  lua_seti(L, -2, 0);
  lua_setfield(L, m, "args");
  lua_pushboolean(L, ctx.sandbox);
  lua_setfield(L, m, "sandbox");
  lua_pushstring(L, ctx.script_dir.c_str());
  lua_setfield(L, m, "script_dir");
  lua_pushstring(L, ctx.script_path.c_str());
  lua_setfield(L, m, "script_path");
  if (ctx.sandbox) {
    lua_pushstring(L, ctx.out_dir.c_str());
    lua_setfield(L, m, "out_dir");
  }
  open_scene_api(L, m);
  open_io_api(L, m);
  open_plugin_api(L, m);
  return 1;
}

}  // namespace
}  // namespace lua

int run_lua_script(const ScriptOptions& options) {
  using namespace lua;
  auto ctx = std::make_unique<Context>();
  ctx->options = options;
  ctx->script_path = options.script_path;
  ctx->sandbox = options.sandbox;

  std::error_code ec;
  if (!fs::is_regular_file(options.script_path, ec)) {
    std::fprintf(stderr, "scincus script: %s: no such script file\n", options.script_path.c_str());
    return 2;
  }
  ctx->script_dir = fs::canonical(fs::absolute(options.script_path).parent_path(), ec).string();

  if (!options.executable.empty()) {
    ctx->executable = options.executable;
  } else {
    char buf[4096];
    ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n > 0) ctx->executable.assign(buf, static_cast<size_t>(n));
  }

  if (ctx->sandbox) {
    std::string out = options.sandbox_out_dir.empty() ? "runs" : options.sandbox_out_dir;
    fs::create_directories(out, ec);
    ctx->out_dir = fs::canonical(out, ec).string();
    if (ec || ctx->out_dir.empty()) {
      std::fprintf(stderr, "scincus script: cannot create the sandbox output directory '%s'\n",
                   out.c_str());
      return 2;
    }
    ctx->read_roots.push_back(ctx->script_dir);
    // Prepared DEM beds go to a cache inside the sandbox, not the user's.
    ::setenv("SCINCUS_CACHE_DIR", (ctx->out_dir + "/cache").c_str(), 1);
#ifdef SCINCUS_SOURCE_DIR
    {
      std::string scenes = canonical_for_check(std::string(SCINCUS_SOURCE_DIR) + "/scenes");
      if (!scenes.empty()) ctx->read_roots.push_back(scenes);
    }
#endif
    for (const auto& d : options.sandbox_read_dirs) {
      std::string c = canonical_for_check(d);
      if (!c.empty()) ctx->read_roots.push_back(c);
    }
    ctx->mem_limit = options.memory_limit_bytes ? options.memory_limit_bytes : (std::size_t(4) << 30);
  } else {
    ctx->mem_limit = options.memory_limit_bytes;
  }

  ctx->wall_limit_s = options.wall_limit_s > 0 ? options.wall_limit_s : (ctx->sandbox ? 3600.0 : 0.0);
  std::unique_ptr<Watchdog> watchdog;
  if (ctx->wall_limit_s > 0) {
    ctx->has_deadline = true;
    ctx->deadline = Clock::now() + std::chrono::microseconds(
                                       static_cast<long long>(std::llround(ctx->wall_limit_s * 1e6)));
    watchdog = std::make_unique<Watchdog>(ctx->deadline, ctx->wall_limit_s);
  }

  // The plugins on the search path; the script's Lua plugins are added to a copy.
  try {
    ctx->registry = default_registry(options.plugin_path);
  } catch (const InputError& e) {
    std::fprintf(stderr, "scincus script: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus script: %s\n", e.what());
    return 1;
  }

  lua_State* L = lua_newstate(counting_alloc, ctx.get());
  if (!L) {
    std::fprintf(stderr, "scincus script: cannot create a Lua state\n");
    return 1;
  }
  ctx->L = L;
  *static_cast<Context**>(lua_getextraspace(L)) = ctx.get();
  lua_atpanic(L, panic);
  luaL_openlibs(L);

  // require: Lua files next to the script first.
  lua_getglobal(L, "package");
  lua_getfield(L, -1, "path");
  std::string path = ctx->script_dir + "/?.lua;" + lua_tostring(L, -1);
  lua_pop(L, 1);
  lua_pushstring(L, path.c_str());
  lua_setfield(L, -2, "path");
  lua_pop(L, 1);

  if (ctx->sandbox) install_sandbox(L);

  luaL_requiref(L, "scincus", open_module, 1);
  lua_pop(L, 1);
  push_args(L, options);
  lua_setglobal(L, "arg");

  if (ctx->has_deadline) {
    lua_sethook(L, wall_hook, LUA_MASKCOUNT, 1000);
    Context* raw = ctx.get();
    set_step_observer([raw](double, double) {
      if (raw->wall_exceeded || Clock::now() > raw->deadline) {
        raw->wall_exceeded = true;
        throw SimulationError("wall-clock limit exceeded");
      }
    });
  }

  int code = 0;
  lua_pushcfunction(L, message_handler);
  int msgh = lua_gettop(L);
  int status = luaL_loadfilex(L, options.script_path.c_str(), "t");
  if (status != LUA_OK) {
    std::fprintf(stderr, "scincus script: %s\n", lua_tostring(L, -1));
    code = 2;
  } else {
    for (const auto& a : options.args) lua_pushstring(L, a.c_str());
    status = lua_pcall(L, static_cast<int>(options.args.size()), 0, msgh);
    if (status != LUA_OK) {
      const char* msg = lua_tostring(L, -1);
      std::fflush(stdout);
      std::fprintf(stderr, "scincus script: %s\n", msg ? msg : "(error)");
      lua_getfield(L, LUA_REGISTRYINDEX, "scincus.exit_code");
      code = lua_isinteger(L, -1) ? static_cast<int>(lua_tointeger(L, -1)) : 2;
      if (status == LUA_ERRMEM) code = 2;
    }
  }
  std::fflush(stdout);
  if (ctx->has_deadline) set_step_observer(nullptr);
  lua_sethook(L, nullptr, 0, 0);
  lua_close(L);
  watchdog.reset();
  return code;
}

}  // namespace scincus
