// JSON for Lua scripts and run summaries (nlohmann-json): strict reading
// (no duplicate keys, unquoted keys or YAML words like `on`), writing with
// sorted keys and the shortest numbers that read back exactly.
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "internal.h"

namespace scincus {
namespace lua {

namespace {

void push_json(lua_State* L, const nlohmann::json& j, int depth, bool null_as_nan) {
  luaL_checkstack(L, 4, "JSON nested too deep");
  if (depth > 200) raise(L, 2, "JSON nested too deep");
  switch (j.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      if (null_as_nan) lua_pushnumber(L, NAN);
      else lua_pushnil(L);
      return;
    case nlohmann::json::value_t::boolean: lua_pushboolean(L, j.get<bool>()); return;
    case nlohmann::json::value_t::number_integer: lua_pushinteger(L, j.get<long long>()); return;
    case nlohmann::json::value_t::number_unsigned: {
      const auto u = j.get<unsigned long long>();
      if (u <= static_cast<unsigned long long>(LUA_MAXINTEGER)) lua_pushinteger(L, static_cast<lua_Integer>(u));
      else lua_pushnumber(L, static_cast<double>(u));
      return;
    }
    case nlohmann::json::value_t::number_float: lua_pushnumber(L, j.get<double>()); return;
    case nlohmann::json::value_t::string: {
      const auto& s = j.get_ref<const std::string&>();
      lua_pushlstring(L, s.data(), s.size());
      return;
    }
    case nlohmann::json::value_t::array: {
      lua_createtable(L, static_cast<int>(j.size()), 0);
      lua_Integer i = 1;
      for (const auto& child : j) {
        push_json(L, child, depth + 1, null_as_nan);
        lua_seti(L, -2, i++);
      }
      return;
    }
    case nlohmann::json::value_t::object: {
      lua_createtable(L, 0, static_cast<int>(j.size()));
      for (const auto& [key, child] : j.items()) {
        lua_pushlstring(L, key.data(), key.size());
        push_json(L, child, depth + 1, null_as_nan);
        lua_settable(L, -3);
      }
      return;
    }
    case nlohmann::json::value_t::binary: break;
  }
  lua_pushnil(L);
}

// nlohmann keeps the last of two equal keys; a file that says a value twice
// is an error here. The callback sees each key as it is read, per object.
nlohmann::json parse_strict(const std::string& text, std::string& error) {
  std::vector<std::set<std::string>> open_objects;  // the keys of each object being read
  std::string duplicate;
  auto check = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) open_objects.emplace_back();
    else if (event == Event::object_end && !open_objects.empty()) open_objects.pop_back();
    else if (event == Event::key && !open_objects.empty() && duplicate.empty() &&
             !open_objects.back().insert(parsed.get<std::string>()).second)
      duplicate = parsed.get<std::string>();
    return true;
  };
  try {
    nlohmann::json j = nlohmann::json::parse(text, check);
    if (!duplicate.empty()) error = "the key \"" + duplicate + "\" appears twice in one object";
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    error = e.what();
  }
  return {};
}

}  // namespace

void push_json_text(lua_State* L, const std::string& text, const std::string& what, bool null_as_nan) {
  std::string error;
  nlohmann::json j = parse_strict(text, error);
  if (!error.empty()) raise(L, 2, what + ": not valid JSON: " + error);
  push_json(L, j, 0, null_as_nan);
}

void push_json_file(lua_State* L, const std::string& path, bool null_as_nan) {
  std::ifstream in(path, std::ios::binary);
  if (!in) raise(L, 2, path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  push_json_text(L, text.str(), path, null_as_nan);
}


namespace {

nlohmann::json json_of(lua_State* L, int index, int depth) {
  index = lua_absindex(L, index);
  if (depth > 100) raise(L, 2, "write_json: a table nested too deep (a cycle?)");
  // One value pushed per level: past LUA_MINSTACK the Lua API does not check.
  luaL_checkstack(L, 4, "write_json: a table nested too deep");
  switch (lua_type(L, index)) {
    case LUA_TNIL: return nullptr;
    case LUA_TBOOLEAN: return lua_toboolean(L, index) != 0;
    case LUA_TNUMBER: {
      if (lua_isinteger(L, index)) return static_cast<long long>(lua_tointeger(L, index));
      const double v = lua_tonumber(L, index);
      return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
    }
    case LUA_TSTRING: {
      size_t n = 0;
      const char* text = lua_tolstring(L, index, &n);
      return std::string(text, n);
    }
    case LUA_TTABLE: break;
    default: raise(L, 2, std::string("write_json: a ") + luaL_typename(L, index) + " has no JSON form");
  }
  const lua_Integer n = static_cast<lua_Integer>(lua_rawlen(L, index));
  lua_Integer count = 0;
  bool string_keys = true;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    lua_pop(L, 1);
    ++count;
    string_keys = string_keys && lua_type(L, -1) == LUA_TSTRING;
  }
  if (count == 0) return nlohmann::json::array();
  if (count == n) {
    nlohmann::json list = nlohmann::json::array();
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, index, i);
      list.push_back(json_of(L, -1, depth + 1));
      lua_pop(L, 1);
    }
    return list;
  }
  if (!string_keys) raise(L, 2, "write_json: a table mixes list entries and named fields");
  nlohmann::json object = nlohmann::json::object();  // keys sorted: the same table, the same file
  lua_pushnil(L);
  while (lua_next(L, index)) {
    size_t len = 0;
    const char* key = lua_tolstring(L, -2, &len);
    object[std::string(key, len)] = json_of(L, -1, depth + 1);
    lua_pop(L, 1);
  }
  return object;
}

}  // namespace

std::string lua_to_json(lua_State* L, int index) { return json_of(L, index, 0).dump(2); }

}  // namespace lua
}  // namespace scincus
