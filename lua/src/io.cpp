// scincus.write_csv / read_csv / write_json / read_json / plot / fit_line /
// mkdir / clock.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "scincus/log.h"
#include "internal.h"


namespace fs = std::filesystem;

namespace scincus {
namespace lua {
namespace {

void write_file(lua_State* L, const std::string& given, const std::string& text) {
  std::string path = checked_path(L, given, Access::Write);
  std::error_code ec;
  fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::exists(parent, ec))
    raise(L, 2, "cannot write '" + given + "': the directory " + parent.string() + " does not exist");
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) raise(L, 2, "cannot write '" + given + "': " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) raise(L, 2, "cannot write '" + given + "': " + std::strerror(errno));
}

// ---------------------------------------------------------------- CSV

std::string csv_cell(lua_State* L, int index, const std::string& column) {
  switch (lua_type(L, index)) {
    case LUA_TNIL: return "";
    case LUA_TBOOLEAN: return lua_toboolean(L, index) ? "true" : "false";
    case LUA_TNUMBER:
      if (lua_isinteger(L, index)) return std::to_string(static_cast<long long>(lua_tointeger(L, index)));
      return format_number(lua_tonumber(L, index));
    case LUA_TSTRING: {
      std::string s = lua_tostring(L, index);
      if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
      std::string q = "\"";
      for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
      return q + "\"";
    }
    default:
      raise(L, 2, "write_csv: column '" + column + "' holds a " + luaL_typename(L, index) +
                      " (numbers, strings, booleans only)");
  }
}

std::vector<std::string> string_list(lua_State* L, int index, const char* what) {
  index = lua_absindex(L, index);
  if (!lua_istable(L, index)) raise(L, 2, std::string(what) + ": a list of names expected");
  std::vector<std::string> out;
  for (lua_Integer i = 1; i <= luaL_len(L, index); ++i) {
    lua_geti(L, index, i);
    if (!lua_isstring(L, -1)) raise(L, 2, std::string(what) + ": names are strings");
    out.push_back(lua_tostring(L, -1));
    lua_pop(L, 1);
  }
  return out;
}

// write_csv(path, rows [, columns]) or write_csv(path, {columns = {...}, rows = {...}}).
// Each row is a table keyed by column name, or (with columns given) a list.
int l_write_csv(lua_State* L) {
  std::string path = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  int rows = 2;
  std::vector<std::string> columns;
  lua_getfield(L, 2, "rows");
  if (lua_istable(L, -1)) {
    rows = lua_gettop(L);
    lua_getfield(L, 2, "columns");
    if (!lua_isnil(L, -1)) columns = string_list(L, -1, "write_csv columns");
    lua_pop(L, 1);
  } else {
    lua_pop(L, 1);
    if (!lua_isnoneornil(L, 3)) columns = string_list(L, 3, "write_csv columns");
  }
  lua_Integer n = luaL_len(L, rows);
  if (columns.empty()) {
    std::set<std::string> keys;
    for (lua_Integer i = 1; i <= n; ++i) {
      lua_geti(L, rows, i);
      if (!lua_istable(L, -1)) raise(L, 2, "write_csv: row " + std::to_string(i) + " is not a table");
      lua_pushnil(L);
      while (lua_next(L, -2)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) == LUA_TSTRING) keys.insert(lua_tostring(L, -1));
      }
      lua_pop(L, 1);
    }
    columns.assign(keys.begin(), keys.end());
  }
  if (columns.empty()) raise(L, 2, "write_csv: no columns (give rows with named fields, or columns)");
  std::string text;
  for (size_t c = 0; c < columns.size(); ++c) {
    lua_pushstring(L, columns[c].c_str());
    text += (c ? "," : "") + csv_cell(L, -1, columns[c]);
    lua_pop(L, 1);
  }
  text += "\n";
  for (lua_Integer i = 1; i <= n; ++i) {
    lua_geti(L, rows, i);
    if (!lua_istable(L, -1)) raise(L, 2, "write_csv: row " + std::to_string(i) + " is not a table");
    bool positional = lua_rawlen(L, -1) > 0;
    for (size_t c = 0; c < columns.size(); ++c) {
      if (positional) lua_geti(L, -1, static_cast<lua_Integer>(c + 1));
      else lua_getfield(L, -1, columns[c].c_str());
      text += (c ? "," : "") + csv_cell(L, -1, columns[c]);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    text += "\n";
  }
  write_file(L, path, text);
  return 0;
}

// read_csv(path) -> {column = {values...}}, {column names in order}
int l_read_csv(lua_State* L) {
  std::string path = checked_path(L, luaL_checkstring(L, 1), Access::Read);
  push_csv_file(L, path);
  return 2;
}

// ---------------------------------------------------------------- JSON


int l_write_json(lua_State* L) {
  std::string path = luaL_checkstring(L, 1);
  luaL_checkany(L, 2);
  write_file(L, path, lua_to_json(L, 2) + "\n");
  return 0;
}

int l_read_json(lua_State* L) {
  std::string path = checked_path(L, luaL_checkstring(L, 1), Access::Read);
  push_json_file(L, path);
  return 1;
}

// ---------------------------------------------------------------- fit

// fit_line(x, y) -> slope, intercept, slope standard error, intercept standard
// error, r^2 (ordinary least squares; pairs with a NaN are left out).
int l_fit_line(lua_State* L) {
  std::vector<double> x = check_number_list(L, 1, "fit_line x");
  std::vector<double> y = check_number_list(L, 2, "fit_line y");
  if (x.size() != y.size())
    raise(L, 2, "fit_line: x has " + std::to_string(x.size()) + " values, y " + std::to_string(y.size()));
  std::vector<std::pair<double, double>> p;
  for (size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) p.emplace_back(x[i], y[i]);
  size_t n = p.size();
  if (n < 2) raise(L, 2, "fit_line: at least two (finite) points needed");
  double mx = 0, my = 0;
  for (auto& q : p) {
    mx += q.first;
    my += q.second;
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (auto& q : p) {
    sxx += (q.first - mx) * (q.first - mx);
    sxy += (q.first - mx) * (q.second - my);
    syy += (q.second - my) * (q.second - my);
  }
  if (!(sxx > 0)) raise(L, 2, "fit_line: every x is the same");
  double slope = sxy / sxx;
  double intercept = my - slope * mx;
  double ssr = 0;
  for (auto& q : p) {
    double r = q.second - (intercept + slope * q.first);
    ssr += r * r;
  }
  double se_slope = NAN, se_intercept = NAN;
  if (n > 2) {
    double s2 = ssr / static_cast<double>(n - 2);
    se_slope = std::sqrt(s2 / sxx);
    double sumx2 = 0;
    for (auto& q : p) sumx2 += q.first * q.first;
    se_intercept = std::sqrt(s2 * sumx2 / (static_cast<double>(n) * sxx));
  }
  double r2 = syy > 0 ? 1.0 - ssr / syy : 1.0;
  lua_pushnumber(L, slope);
  lua_pushnumber(L, intercept);
  lua_pushnumber(L, se_slope);
  lua_pushnumber(L, se_intercept);
  lua_pushnumber(L, r2);
  return 5;
}

// ---------------------------------------------------------------- plot

// A gnuplot single-quoted string: '' is a quote, nothing else is special (no
// backquote substitution inside single quotes).
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "''";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "'";
}

struct PlotSeries {
  std::vector<double> x, y, yerr;
  std::string label;
  std::string with;
  std::string color;  // a gnuplot colour name or #rrggbb; empty: the default cycle
};

std::string field_str(lua_State* L, int t, const char* name, const std::string& def) {
  lua_getfield(L, t, name);
  std::string v = def;
  if (!lua_isnil(L, -1)) {
    if (!lua_isstring(L, -1)) raise(L, 2, std::string("plot: '") + name + "' must be a string");
    v = lua_tostring(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

bool field_bool(lua_State* L, int t, const char* name) {
  lua_getfield(L, t, name);
  bool v = lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
  return v;
}

double field_num(lua_State* L, int t, const char* name, double def) {
  lua_getfield(L, t, name);
  double v = lua_isnil(L, -1) ? def : luaL_checknumber(L, -1);
  lua_pop(L, 1);
  return v;
}

PlotSeries read_series(lua_State* L, int t, const std::string& what, const std::string& default_with) {
  PlotSeries s;
  lua_getfield(L, t, "x");
  if (lua_isnil(L, -1)) raise(L, 2, "plot: " + what + " has no x");
  s.x = check_number_list(L, -1, (what + ".x").c_str());
  lua_pop(L, 1);
  lua_getfield(L, t, "y");
  if (lua_isnil(L, -1)) raise(L, 2, "plot: " + what + " has no y");
  s.y = check_number_list(L, -1, (what + ".y").c_str());
  lua_pop(L, 1);
  lua_getfield(L, t, "yerr");
  if (!lua_isnil(L, -1)) s.yerr = check_number_list(L, -1, (what + ".yerr").c_str());
  lua_pop(L, 1);
  if (s.x.size() != s.y.size())
    raise(L, 2, "plot: " + what + " has " + std::to_string(s.x.size()) + " x values and " +
                    std::to_string(s.y.size()) + " y values");
  if (!s.yerr.empty() && s.yerr.size() != s.y.size())
    raise(L, 2, "plot: " + what + ".yerr has " + std::to_string(s.yerr.size()) + " values, y " +
                    std::to_string(s.y.size()));
  if (s.x.empty()) raise(L, 2, "plot: " + what + " has no points");
  s.label = field_str(L, t, "label", "");
  s.with = field_str(L, t, "with", s.yerr.empty() ? default_with : "yerrorlines");
  static const std::set<std::string> styles = {"lines", "points", "linespoints", "yerrorbars", "yerrorlines",
                                               "impulses", "steps"};
  if (!styles.count(s.with))
    raise(L, 2, "plot: " + what + ": unknown style '" + s.with +
                    "' (lines, points, linespoints, yerrorbars, yerrorlines, impulses, steps)");
  s.color = field_str(L, t, "color", "");
  for (char c : s.color)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '#' || c == '-'))
      raise(L, 2, "plot: " + what + ": colour '" + s.color + "' (a name such as 'dark-red', or '#rrggbb')");
  if ((s.with == "yerrorbars" || s.with == "yerrorlines") && s.yerr.empty())
    raise(L, 2, "plot: " + what + ": style '" + s.with + "' needs yerr");
  return s;
}

std::string gnuplot_terminal(lua_State* L, std::string& scratch_dir) {
  static std::string cached;
  if (!cached.empty()) return cached;
  std::string probe = scratch_dir + "/probe.gp";
  {
    std::ofstream f(probe);
    f << "set terminal pngcairo\n";
  }
  ProgramResult r = run_program({"gnuplot", probe});
  if (r.spawn_error == ENOENT)
    raise(L, 2, "plot: gnuplot was not found on PATH (install the Debian package gnuplot-nox)");
  if (r.spawn_error) raise(L, 1, std::string("plot: cannot start gnuplot: ") + std::strerror(r.spawn_error));
  cached = r.exit_code == 0 ? "pngcairo" : "png";
  return cached;
}

// plot{file=, x=, y=, label=, series={{x=, y=, yerr=, label=, with=}, ...}, xlabel=, ylabel=,
//      title=, width=800, height=600, logx=, logy=, xmin=, xmax=, ymin=, ymax=, with=, key=}
int l_plot(lua_State* L) {
  luaL_checktype(L, 1, LUA_TTABLE);
  std::string file = field_str(L, 1, "file", "");
  if (file.empty()) raise(L, 2, "plot: 'file' (the PNG to write) is required");
  std::string out = checked_path(L, file, Access::Write);
  std::string default_with = field_str(L, 1, "with", "linespoints");
  std::vector<PlotSeries> series;
  lua_getfield(L, 1, "series");
  if (lua_istable(L, -1)) {
    int t = lua_gettop(L);
    for (lua_Integer i = 1; i <= luaL_len(L, t); ++i) {
      lua_geti(L, t, i);
      if (!lua_istable(L, -1)) raise(L, 2, "plot: series[" + std::to_string(i) + "] is not a table");
      series.push_back(read_series(L, lua_gettop(L), "series[" + std::to_string(i) + "]", default_with));
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  lua_getfield(L, 1, "x");
  bool has_x = !lua_isnil(L, -1);
  lua_pop(L, 1);
  if (has_x) series.insert(series.begin(), read_series(L, 1, "the plot", default_with));
  if (series.empty()) raise(L, 2, "plot: nothing to plot (give x and y, or series)");
  const double w = field_num(L, 1, "width", 800), h = field_num(L, 1, "height", 600);
  // Checked as doubles: casting NaN or 1e300 to int is undefined behaviour.
  if (!(w >= 50 && h >= 50 && w <= 10000 && h <= 10000))
    raise(L, 2, "plot: width and height must be between 50 and 10000 pixels");
  const int width = static_cast<int>(w), height = static_cast<int>(h);

  std::string scratch = make_temp_dir(L, "plot");
  std::string term = gnuplot_terminal(L, scratch);
  std::ostringstream gp;
  gp << "set terminal " << term << " size " << width << "," << height << " noenhanced";
  if (term == "pngcairo") gp << " font 'Sans,11'";
  gp << "\nset output " << gp_quote(out) << "\n";
  std::string title = field_str(L, 1, "title", "");
  if (!title.empty()) gp << "set title " << gp_quote(title) << "\n";
  gp << "set xlabel " << gp_quote(field_str(L, 1, "xlabel", "")) << "\n";
  gp << "set ylabel " << gp_quote(field_str(L, 1, "ylabel", "")) << "\n";
  gp << "set grid\n";
  {
    std::string key = field_str(L, 1, "key", "top left");
    static const std::set<std::string> keys = {"off",          "top left",    "top right", "bottom left",
                                               "bottom right", "outside",     "top center", "bottom center"};
    if (!keys.count(key)) raise(L, 2, "plot: unknown key position '" + key + "'");
    gp << "set key " << (key == "off" ? "off" : key) << "\n";
  }
  if (field_bool(L, 1, "logx")) gp << "set logscale x\n";
  if (field_bool(L, 1, "logy")) gp << "set logscale y\n";
  auto range = [&](const char* axis, const char* lo, const char* hi) {
    double a = field_num(L, 1, lo, NAN), b = field_num(L, 1, hi, NAN);
    if (std::isnan(a) && std::isnan(b)) return;
    gp << "set " << axis << "range [" << (std::isnan(a) ? "*" : format_number(a)) << ":"
       << (std::isnan(b) ? "*" : format_number(b)) << "]\n";
  };
  range("x", "xmin", "xmax");
  range("y", "ymin", "ymax");
  bool any_label = false;
  for (size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    any_label = any_label || !s.label.empty();
    gp << "$d" << i << " << EOD\n";
    for (size_t k = 0; k < s.x.size(); ++k) {
      gp << (std::isfinite(s.x[k]) ? format_number(s.x[k]) : "NaN") << " "
         << (std::isfinite(s.y[k]) ? format_number(s.y[k]) : "NaN");
      if (!s.yerr.empty()) gp << " " << (std::isfinite(s.yerr[k]) ? format_number(s.yerr[k]) : "NaN");
      gp << "\n";
    }
    gp << "EOD\n";
  }
  if (!any_label) gp << "set key off\n";
  gp << "plot ";
  for (size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    gp << (i ? ", " : "") << "$d" << i << " using 1:2" << (s.yerr.empty() ? "" : ":3") << " with " << s.with
       << (s.with == "linespoints" || s.with == "points" ? " pointtype 7 pointsize 1.3" : "")
       << (s.color.empty() ? "" : " linecolor rgb " + gp_quote(s.color)) << " linewidth 2 title "
       << gp_quote(s.label);
  }
  gp << "\nunset output\n";

  std::string script = scratch + "/plot.gp";
  {
    std::ofstream f(script);
    f << gp.str();
  }
  std::error_code ec;
  fs::remove(out, ec);
  ProgramResult r = run_program({"gnuplot", script});
  remove_tree(scratch);
  if (r.spawn_error == ENOENT)
    raise(L, 2, "plot: gnuplot was not found on PATH (install the Debian package gnuplot-nox)");
  const std::string said = r.out + r.err;
  if (r.exit_code != 0 || !fs::is_regular_file(out, ec) || fs::file_size(out, ec) == 0)
    raise(L, 2, "plot: gnuplot could not write " + file + ":\n" + said);
  if (!said.empty()) {
    // Warnings (an empty range, say) are worth seeing.
    std::string text = said;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    log_message(LogLevel::Warning, "plot " + file, "gnuplot: " + text);
  }
  return 0;
}

// ---------------------------------------------------------------- misc

int l_mkdir(lua_State* L) {
  make_dirs(L, luaL_checkstring(L, 1));
  return 0;
}

int l_exists(lua_State* L) {
  std::string p = checked_path(L, luaL_checkstring(L, 1), Access::Read);
  std::error_code ec;
  lua_pushboolean(L, fs::exists(p, ec));
  return 1;
}

int l_clock(lua_State* L) {
  static const Clock::time_point start = Clock::now();
  lua_pushnumber(L, std::chrono::duration<double>(Clock::now() - start).count());
  return 1;
}

int l_read_yaml_text(lua_State* L) {
  push_yaml_text(L, luaL_checkstring(L, 1));
  return 1;
}

}  // namespace

void open_io_api(lua_State* L, int m) {
  const luaL_Reg fns[] = {{"write_csv", l_write_csv},   {"read_csv", l_read_csv},   {"write_json", l_write_json},
                          {"read_json", l_read_json},   {"fit_line", l_fit_line},   {"plot", l_plot},
                          {"mkdir", l_mkdir},           {"exists", l_exists},       {"clock", l_clock},
                          {"parse_yaml", l_read_yaml_text}, {nullptr, nullptr}};
  lua_pushvalue(L, m);
  luaL_setfuncs(L, fns, 0);
  lua_pop(L, 1);
}

}  // namespace lua
}  // namespace scincus
