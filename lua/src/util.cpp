// Helpers shared by the Lua module: paths and the sandbox check, errors that
// carry an exit code, conversions between Lua values, YAML/JSON text and CSV.
#include <signal.h>
#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "scincus/number_text.h"
#include "internal.h"

namespace fs = std::filesystem;

namespace scincus {
namespace lua {

Context& context(lua_State* L) { return **static_cast<Context**>(lua_getextraspace(L)); }

// ---------------------------------------------------------------- errors

void raise(lua_State* L, int exit_code, const std::string& message) {
  Context& ctx = context(L);
  luaL_where(L, 1);
  std::string where = lua_tostring(L, -1);
  lua_pop(L, 1);
  ctx.raised_message = where + message;
  ctx.raised_code = exit_code;
  lua_pushlstring(L, ctx.raised_message.data(), ctx.raised_message.size());
  lua_error(L);
  std::abort();  // not reached: lua_error does not return
}

void raise_wall_limit(lua_State* L) {
  Context& ctx = context(L);
  ctx.wall_exceeded = true;
  char buf[128];
  std::snprintf(buf, sizeof buf, "wall-clock limit of %g s exceeded", ctx.wall_limit_s);
  raise(L, 2, buf);
}

void check_wall(lua_State* L) {
  Context& ctx = context(L);
  if (ctx.wall_exceeded || (ctx.has_deadline && Clock::now() > ctx.deadline)) raise_wall_limit(L);
}

// ---------------------------------------------------------------- paths

bool path_is_under(const std::string& path, const std::string& root) {
  if (root.empty()) return false;
  if (path == root) return true;
  std::string r = root;
  if (r.back() != '/') r += '/';
  return path.compare(0, r.size(), r) == 0;
}

std::string canonical_for_check(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(fs::path(path), ec);
  if (ec) return std::string();
  // Resolves symbolic links in the part that exists, and `..` everywhere.
  fs::path canon = fs::weakly_canonical(abs, ec);
  if (ec) return std::string();
  return canon.lexically_normal().string();
}

bool sandbox_allows(const Context& ctx, const std::string& canon, Access access) {
  if (path_is_under(canon, ctx.out_dir)) return true;
  if (access == Access::Read)
    for (const auto& root : ctx.read_roots)
      if (path_is_under(canon, root)) return true;
  return false;
}

std::string checked_path(lua_State* L, const std::string& path, Access access) {
  Context& ctx = context(L);
  if (path.empty()) raise(L, 2, "an empty file name");
  if (!ctx.sandbox) return path;
  std::string canon = canonical_for_check(path);
  if (canon.empty()) raise(L, 2, "sandbox: cannot resolve the path '" + path + "'");
  if (sandbox_allows(ctx, canon, access)) return canon;
  if (access == Access::Write)
    raise(L, 2, "sandbox: refusing to write '" + path + "' (resolves to " + canon +
                    "): a sandboxed script may only write under its output directory " + ctx.out_dir);
  std::string roots = ctx.out_dir;
  for (const auto& r : ctx.read_roots) roots += ", " + r;
  raise(L, 2, "sandbox: refusing to read '" + path + "' (resolves to " + canon +
                  "): a sandboxed script may only read under " + roots);
}

void make_dirs(lua_State* L, const std::string& dir) {
  std::string d = checked_path(L, dir, Access::Write);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) raise(L, 2, "cannot create the directory '" + dir + "': " + ec.message());
}

std::string make_temp_dir(lua_State* L, const std::string& prefix) {
  Context& ctx = context(L);
  std::string base;
  if (ctx.sandbox) {
    base = ctx.out_dir;
  } else {
    std::error_code ec;
    base = fs::temp_directory_path(ec).string();
    if (ec || base.empty()) base = "/tmp";
  }
  std::string templ = base + "/.scincus-" + prefix + "-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data()))
    raise(L, 1, "cannot create a temporary directory under " + base + ": " + std::strerror(errno));
  return std::string(buf.data());
}

void remove_tree(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// ---------------------------------------------------------------- numbers

std::string format_number(double v) { return shortest_number_text(v); }

static bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(b, &end);
  if (end == b || *end != '\0') return false;
  out = v;
  return true;
}

static bool parse_integer(const std::string& s, long long& out) {
  if (s.empty()) return false;
  size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i >= s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  errno = 0;
  char* end = nullptr;
  long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno == ERANGE) return false;
  out = v;
  return true;
}

std::vector<double> check_number_list(lua_State* L, int index, const char* what) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index))
    raise(L, 2, std::string(what) + ": a list of numbers expected, got " + luaL_typename(L, index));
  std::vector<double> out;
  lua_Integer n = luaL_len(L, index);
  // The length may come from a __len metamethod: reserve only what a real
  // list could hold (the loop below stops at the first missing element).
  if (n > 0) out.reserve(static_cast<size_t>(std::min<lua_Integer>(n, lua_Integer(1) << 16)));
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, index, i);
    int isnum = 0;
    double v = lua_tonumberx(L, -1, &isnum);
    if (!isnum) {
      std::string t = luaL_typename(L, -1);
      lua_pop(L, 1);
      raise(L, 2, std::string(what) + "[" + std::to_string(i) + "] is a " + t + ", not a number");
    }
    out.push_back(v);
    lua_pop(L, 1);
  }
  return out;
}

// ---------------------------------------------------------------- Lua -> YAML

static bool is_sequence(lua_State* L, int index, lua_Integer& n) {
  n = static_cast<lua_Integer>(lua_rawlen(L, index));
  lua_Integer count = 0;
  lua_pushnil(L);
  while (lua_next(L, index)) {
    ++count;
    lua_pop(L, 1);
  }
  return count == n;
}

static std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

static std::string yaml_value(lua_State* L, int index, bool top, int depth) {
  index = lua_absindex(L, index);
  if (depth > 50) raise(L, 2, "a table nested too deep (a cycle?)");
  // Each level pushes up to three values: without this, 50 levels run past
  // the LUA_MINSTACK slots a C function is given (the API does not check).
  luaL_checkstack(L, 4, "a table nested too deep");
  switch (lua_type(L, index)) {
    case LUA_TNIL: return "null";
    case LUA_TBOOLEAN: return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TNUMBER: {
      if (lua_isinteger(L, index)) return std::to_string(static_cast<long long>(lua_tointeger(L, index)));
      double v = lua_tonumber(L, index);
      if (std::isnan(v)) return ".nan";
      if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
      return format_number(v);
    }
    case LUA_TSTRING: {
      size_t len = 0;
      const char* s = lua_tolstring(L, index, &len);
      // At the top a string is YAML text, exactly as after `--set KEY=`;
      // inside a list or mapping it is a plain string.
      return top ? std::string(s, len) : yaml_quoted(std::string(s, len));
    }
    case LUA_TTABLE: {
      lua_Integer n = 0;
      std::string out;
      if (is_sequence(L, index, n)) {
        out = "[";
        for (lua_Integer i = 1; i <= n; ++i) {
          lua_geti(L, index, i);
          if (i > 1) out += ", ";
          out += yaml_value(L, -1, false, depth + 1);
          lua_pop(L, 1);
        }
        return out + "]";
      }
      std::vector<std::pair<std::string, std::string>> items;
      lua_pushnil(L);
      while (lua_next(L, index)) {
        lua_pushvalue(L, -2);
        std::string key = luaL_tolstring(L, -1, nullptr);
        lua_pop(L, 2);
        items.emplace_back(key, yaml_value(L, -1, false, depth + 1));
        lua_pop(L, 1);
      }
      std::sort(items.begin(), items.end());
      out = "{";
      for (size_t i = 0; i < items.size(); ++i) {
        if (i) out += ", ";
        out += yaml_quoted(items[i].first) + ": " + items[i].second;
      }
      return out + "}";
    }
    default:
      raise(L, 2, std::string("a ") + luaL_typename(L, index) + " cannot be a scene value");
  }
}

std::string lua_to_yaml(lua_State* L, int index) { return yaml_value(L, index, true, 0); }

// ---------------------------------------------------------------- YAML/JSON -> Lua

static void push_node(lua_State* L, const YAML::Node& node, int depth, bool null_nan = false) {
  luaL_checkstack(L, 4, "YAML too deep");
  if (depth > 200) raise(L, 2, "YAML nested too deep");
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      if (null_nan) lua_pushnumber(L, NAN);
      else lua_pushnil(L);
      return;
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() == "!") {  // quoted: a string
        lua_pushlstring(L, s.data(), s.size());
        return;
      }
      if (s == "true" || s == "True" || s == "TRUE") { lua_pushboolean(L, 1); return; }
      if (s == "false" || s == "False" || s == "FALSE") { lua_pushboolean(L, 0); return; }
      if (s == "null" || s == "~" || s == "Null" || s == "NULL") {
        if (null_nan) lua_pushnumber(L, NAN);
        else lua_pushnil(L);
        return;
      }
      long long iv = 0;
      if (parse_integer(s, iv)) { lua_pushinteger(L, iv); return; }
      if (s == ".nan" || s == ".NaN" || s == ".NAN") { lua_pushnumber(L, NAN); return; }
      if (s == ".inf" || s == ".Inf" || s == "+.inf") { lua_pushnumber(L, INFINITY); return; }
      if (s == "-.inf" || s == "-.Inf") { lua_pushnumber(L, -INFINITY); return; }
      double dv = 0;
      if (parse_double(s, dv) && s.find_first_of("0123456789") != std::string::npos) {
        lua_pushnumber(L, dv);
        return;
      }
      lua_pushlstring(L, s.data(), s.size());
      return;
    }
    case YAML::NodeType::Sequence: {
      lua_createtable(L, static_cast<int>(node.size()), 0);
      lua_Integer i = 1;
      for (const auto& child : node) {
        push_node(L, child, depth + 1, null_nan);
        lua_seti(L, -2, i++);
      }
      return;
    }
    case YAML::NodeType::Map: {
      lua_createtable(L, 0, static_cast<int>(node.size()));
      for (const auto& kv : node) {
        std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
        lua_pushlstring(L, key.data(), key.size());
        push_node(L, kv.second, depth + 1, null_nan);
        lua_settable(L, -3);
      }
      return;
    }
  }
  lua_pushnil(L);
}

void push_yaml_text(lua_State* L, const std::string& text) {
  YAML::Node node;
  std::string err;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    err = e.what();
  }
  if (!err.empty()) raise(L, 2, "cannot read the value '" + text + "': " + err);
  push_node(L, node, 0);
}

void push_yaml_file(lua_State* L, const std::string& path, bool null_as_nan) {
  YAML::Node node;
  std::string err;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    err = "cannot open the file";
  } catch (const YAML::Exception& e) {
    err = e.what();
  }
  if (!err.empty()) raise(L, 2, path + ": " + err);
  push_node(L, node, 0, null_as_nan);
}

void push_summary(lua_State* L, const Summary& summary) {
  lua_createtable(L, 0, static_cast<int>(summary.entries().size()));
  for (const auto& kv : summary.entries()) {
    const auto& e = kv.second;
    if (const double* d = std::get_if<double>(&e)) lua_pushnumber(L, *d);
    else if (const long long* i = std::get_if<long long>(&e)) lua_pushinteger(L, *i);
    else if (const bool* b = std::get_if<bool>(&e)) lua_pushboolean(L, *b);
    else if (const std::string* s = std::get_if<std::string>(&e)) lua_pushlstring(L, s->data(), s->size());
    else if (const auto* v = std::get_if<std::vector<double>>(&e)) {
      lua_createtable(L, static_cast<int>(v->size()), 0);
      for (size_t k = 0; k < v->size(); ++k) {
        lua_pushnumber(L, (*v)[k]);
        lua_seti(L, -2, static_cast<lua_Integer>(k + 1));
      }
    } else {
      const auto& t = std::get<std::vector<std::string>>(e);
      lua_createtable(L, static_cast<int>(t.size()), 0);
      for (size_t k = 0; k < t.size(); ++k) {
        lua_pushlstring(L, t[k].data(), t[k].size());
        lua_seti(L, -2, static_cast<lua_Integer>(k + 1));
      }
    }
    lua_setfield(L, -2, kv.first.c_str());
  }
}

// ---------------------------------------------------------------- CSV

namespace {
struct Cell {
  std::string text;
  bool quoted = false;
};

// RFC 4180 records: quoted fields may hold commas, quotes ("") and newlines.
bool parse_csv(const std::string& data, std::vector<std::vector<Cell>>& records, std::string& error) {
  size_t i = 0, n = data.size();
  int line = 1;
  while (i < n) {
    std::vector<Cell> rec;
    while (true) {
      Cell cell;
      if (i < n && data[i] == '"') {
        cell.quoted = true;
        ++i;
        while (true) {
          if (i >= n) {
            error = "line " + std::to_string(line) + ": unterminated quoted field";
            return false;
          }
          char c = data[i++];
          if (c == '"') {
            if (i < n && data[i] == '"') {
              cell.text += '"';
              ++i;
            } else {
              break;
            }
          } else {
            if (c == '\n') ++line;
            cell.text += c;
          }
        }
      }
      while (i < n && data[i] != ',' && data[i] != '\n' && data[i] != '\r') cell.text += data[i++];
      rec.push_back(std::move(cell));
      if (i < n && data[i] == ',') {
        ++i;
        continue;
      }
      if (i < n && data[i] == '\r') ++i;
      if (i < n && data[i] == '\n') ++i;
      ++line;
      break;
    }
    if (!(rec.size() == 1 && rec[0].text.empty() && !rec[0].quoted)) records.push_back(std::move(rec));
  }
  return true;
}
}  // namespace

void push_csv_file(lua_State* L, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) raise(L, 2, "cannot open '" + path + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<std::vector<Cell>> records;
  std::string error;
  if (!parse_csv(ss.str(), records, error)) raise(L, 2, path + ": " + error);
  if (records.empty()) raise(L, 2, path + ": no header row");
  const auto& header = records[0];
  size_t ncol = header.size();
  lua_createtable(L, 0, static_cast<int>(ncol));  // columns
  int columns_index = lua_gettop(L);
  lua_createtable(L, static_cast<int>(ncol), 0);  // header names
  int names_index = lua_gettop(L);
  for (size_t c = 0; c < ncol; ++c) {
    lua_pushlstring(L, header[c].text.data(), header[c].text.size());
    lua_seti(L, names_index, static_cast<lua_Integer>(c + 1));
    lua_createtable(L, static_cast<int>(records.size() - 1), 0);
    for (size_t r = 1; r < records.size(); ++r) {
      const auto& rec = records[r];
      if (c < rec.size()) {
        const Cell& cell = rec[c];
        double v = 0;
        long long iv = 0;
        if (!cell.quoted && parse_integer(cell.text, iv)) lua_pushinteger(L, iv);
        else if (!cell.quoted && parse_double(cell.text, v)) lua_pushnumber(L, v);
        else lua_pushlstring(L, cell.text.data(), cell.text.size());
      } else {
        lua_pushliteral(L, "");
      }
      lua_seti(L, -2, static_cast<lua_Integer>(r));
    }
    lua_setfield(L, columns_index, header[c].text.c_str());
  }
}

void push_series_dir(lua_State* L, const std::string& dir) {
  lua_newtable(L);
  std::vector<fs::path> files;
  std::error_code ec;
  fs::path sdir = fs::path(dir) / "series";
  if (fs::is_directory(sdir, ec)) {
    for (const auto& entry : fs::directory_iterator(sdir, ec))
      if (entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    push_csv_file(L, f.string());
    lua_pop(L, 1);  // header names
    lua_setfield(L, -2, f.stem().string().c_str());
  }
}

// ---------------------------------------------------------------- children

namespace {
std::mutex g_children_mutex;
std::set<int> g_children;
}  // namespace

void register_child(int pid) {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  g_children.insert(pid);
}
void unregister_child(int pid) {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  g_children.erase(pid);
}
void kill_children() {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  for (int pid : g_children) ::kill(pid, SIGKILL);
}

bool uses_lua_plugin(const Context& ctx,
                     const std::vector<std::pair<std::string, std::string>>& kinds_names) {
  for (const auto& kn : kinds_names)
    for (const auto& info : ctx.lua_plugins)
      if (info.kind == kn.first && info.name == kn.second) return true;
  return false;
}

}  // namespace lua
}  // namespace scincus
