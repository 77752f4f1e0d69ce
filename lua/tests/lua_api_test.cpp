// The `scincus` Lua module from `scincus script`: load/set/get and their
// errors, run, sweep (parallel equals sequential), CSV/JSON, plot, fit_line,
// Lua gaits and sensors, and script errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>

#include "scincus/lua/script.h"
#include "lua_test_util.h"

namespace {

using scincus::test::CommandResult;
using scincus::test::LuaFixture;
using scincus::test::read_csv_columns;
using scincus::test::read_text;

class LuaApi : public ::testing::Test, public LuaFixture {};

TEST_F(LuaApi, LoadSetGetAndErrorsWithScriptLine) {
  CommandResult r = script("api.lua", R"LUA(local s = scincus.load("tiny.yaml")
assert(s:get("frequency_hz") == 1.0, "param default")
assert(s:get("gait.amplitude_rad") == 0.6)
assert(s:get("robot.segments") == 3 and math.type(s:get("robot.segments")) == "integer")
assert(s:get("robot.motion") == "free_heave")
s:set("frequency_hz", 0.5)
assert(s:get("frequency_hz") == 0.5)
assert(s:get("gait.frequency_hz") == 0.5, "the parameter reaches the gait")
s:set{["gait.amplitude_rad"] = 0.4, duration_s = 0.1}
assert(s:get("gait.amplitude_rad") == 0.4 and s:get("world.duration_s") == 0.1)
local ok, err = pcall(function() s:set("gait.frequency_hzz", 1) end)
print("BADKEY " .. tostring(err))
assert(not ok)
assert(s:get("gait.frequency_hz") == 0.5, "a refused set leaves the scene as it was")
ok, err = pcall(function() s:set("robot.segments", "many") end)
print("BADTYPE " .. tostring(err))
assert(not ok)
ok, err = pcall(function() s:set("gait.frequency_hz", -1) end)
print("BADRANGE " .. tostring(err))
assert(not ok)
ok, err = pcall(function() scincus.load("missing.yaml") end)
print("MISSING " .. tostring(err))
assert(not ok)
print("ARGS", #scincus.args, scincus.args[1], scincus.args[2], scincus.version)
)LUA",
                           "", "one two");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The error names the script line of the call, then the kernel's --set message.
  EXPECT_NE(r.output.find("BADKEY api.lua:11: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("frequency_hzz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'frequency_hz'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("BADTYPE api.lua:15: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot.segments"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("BADRANGE api.lua:18: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("MISSING api.lua:21: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ARGS\t2\tone\ttwo\t0."), std::string::npos) << r.output;
}

TEST_F(LuaApi, SetErrorMessageIsTheCommandLineOne) {
  // The same assignment on the command line and from Lua gives the same text.
  CommandResult cli = scincus::test::run_command("cd '" + dir + "' && " + std::string(SCINCUS_EXE) +
                                                 " check tiny.yaml --set gait.frequency_hzz=1");
  EXPECT_EQ(cli.exit_code, 2) << cli.output;
  std::string message = cli.output.substr(0, cli.output.find('\n'));
  ASSERT_FALSE(message.empty());
  CommandResult r = script("set.lua", "local s = scincus.load('tiny.yaml')\ns:set('gait.frequency_hzz', 1)\n");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("set.lua:2: " + message), std::string::npos) << "CLI: " << message << "\nLua: " << r.output;
}

TEST_F(LuaApi, RunReturnsSummaryAndSeries) {
  CommandResult r = script("run.lua", R"LUA(local s = scincus.load("tiny.yaml")
local r = s:run{out = "out/r1", quiet = true}
assert(r.status == "ok" and r.out == "out/r1")
print(string.format("SIM %.6f STEPS %d", r.summary.sim_time_s, r.summary.steps))
local c = r.series.com_tracker
print("ROWS", #c.t_s, #c.x_m)
print("LAST", string.format("%.17g", c.x_m[#c.x_m]))
assert(r.series.joint_torque.torque_N_m_1, "joint torque series")
assert(type(r.summary.joint_torque_amplitude_N_m) == "table" and #r.summary.joint_torque_amplitude_N_m == 2)
-- without out: a temporary directory, removed after reading
local r2 = s:run{quiet = true}
assert(r2.out == nil and #r2.series.com_tracker.t_s == #c.t_s)
assert(r2.series.com_tracker.x_m[#c.t_s] == c.x_m[#c.t_s], "a rerun is identical")
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SIM 0.200000 STEPS 200"), std::string::npos) << r.output;
  auto cols = read_csv_columns(dir + "/out/r1/series/com_tracker.csv");
  ASSERT_FALSE(cols.empty());
  EXPECT_NE(r.output.find("ROWS\t" + std::to_string(cols[0].size()) + "\t" + std::to_string(cols[0].size())),
            std::string::npos)
      << r.output;
  EXPECT_GT(cols[0].size(), 15u);
  EXPECT_TRUE(scincus::test::file_exists(dir + "/out/r1/summary.json"));
}

TEST_F(LuaApi, SimulationFailureRaisesUnlessCheckFalse) {
  // A body leaving a tiny domain fails the run (exit 3 when not caught).
  CommandResult r = script("fail.lua", R"LUA(local s = scincus.load("tiny.yaml")
s:set("world.domain_max_m", "[0.001, 10, 10]")
local r = s:run{out = "out/f", quiet = true, check = false}
print("STATUS", r.status, r.exit_code)
assert(r.status == "failed" and r.error and #r.error > 0)
s:run{out = "out/f2", quiet = true}
)LUA");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("STATUS\tfailed\t3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fail.lua:6: run of scene 'tiny' failed"), std::string::npos) << r.output;
}

TEST_F(LuaApi, ParallelSweepEqualsSequentialAndKeepsOrder) {
  CommandResult r = script("sweep.lua", R"LUA(local s = scincus.load("tiny.yaml")
local sets = {{frequency_hz = 2}, {frequency_hz = 0.5}, {frequency_hz = 1, ["gait.amplitude_rad"] = 0.3}}
local a = scincus.sweep(s, sets, {jobs = 1, out = "out/seq", quiet = true})
local b = scincus.sweep(s, sets, {jobs = 2, out = "out/par", quiet = true})
assert(#a == 3 and #b == 3)
for i = 1, 3 do
  assert(a[i].status == "ok" and b[i].status == "ok", a[i].error or b[i].error)
  assert(a[i].params == sets[i] and b[i].params.frequency_hz == sets[i].frequency_hz)
  local ca, cb = a[i].series.com_tracker, b[i].series.com_tracker
  assert(#ca.t_s == #cb.t_s and #ca.t_s > 10)
  for k = 1, #ca.t_s do
    assert(ca.x_m[k] == cb.x_m[k] and ca.y_m[k] == cb.y_m[k], "row " .. k .. " of run " .. i)
  end
  for key, v in pairs(a[i].summary) do
    if not key:match("wall_s$") and key ~= "particle_steps_per_s" and type(v) == "number" then
      assert(v == b[i].summary[key] or (v ~= v and b[i].summary[key] ~= b[i].summary[key]), key)
    end
  end
  print("RUN", i, a[i].out, string.format("%.17g", ca.x_m[#ca.x_m]))
end
-- the runs differ from each other: the sets reached the children
assert(a[1].series.com_tracker.x_m[20] ~= a[2].series.com_tracker.x_m[20])
-- an in-process run of the same set equals the child's
local c = s:copy():set("frequency_hz", 2):run{quiet = true}
assert(c.series.com_tracker.x_m[20] == a[1].series.com_tracker.x_m[20])
-- a bad set is refused before anything runs, naming the set
local ok, err = pcall(function() scincus.sweep(s, {{frequency_hz = 1}, {frequnecy_hz = 1}}) end)
print("BADSET", err)
assert(not ok)
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("RUN\t1\tout/seq/run_001"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("BADSET\tsweep.lua:27: sweep set #2 (frequnecy_hz=1): "), std::string::npos) << r.output;
  EXPECT_TRUE(scincus::test::file_exists(dir + "/out/par/run_003/summary.json"));
}

TEST_F(LuaApi, CsvAndJsonRoundTrip) {
  CommandResult r = script("io.lua", R"LUA(
local rows = {
  {f = 0.1, v = 1/3, n = 7, name = "a, \"quoted\" name", ok = true},
  {f = 1e-300, v = -2.5e10, n = -1, name = "plain", ok = false},
  {f = 0.25, v = 0/0, n = 0, name = "", ok = true},
}
scincus.write_csv("t.csv", rows)
local t, cols = scincus.read_csv("t.csv")
assert(table.concat(cols, ",") == "f,n,name,ok,v", table.concat(cols, ","))
for i, row in ipairs(rows) do
  assert(t.f[i] == row.f, "f " .. i)
  assert(t.n[i] == row.n and math.type(t.n[i]) == "integer", "n " .. i)
  assert(t.name[i] == row.name, "name " .. i .. ": " .. tostring(t.name[i]))
  assert(t.ok[i] == tostring(row.ok))
  if row.v == row.v then assert(t.v[i] == row.v, "v " .. i) else assert(t.v[i] ~= t.v[i]) end
end
-- explicit column order, positional rows
scincus.write_csv("p.csv", {columns = {"x_m", "y_m"}, rows = {{1, 2}, {3.5, 4}}})
local p, pc = scincus.read_csv("p.csv")
assert(pc[1] == "x_m" and pc[2] == "y_m" and p.y_m[2] == 4 and p.x_m[2] == 3.5)
local data = {name = "run", values = {0.1, 0.2, 1/3}, nested = {a = 1, b = {true, false}}, text = "line\nbreak \"q\""}
scincus.write_json("t.json", data)
local back = scincus.read_json("t.json")
assert(back.name == "run" and back.text == data.text)
for i = 1, 3 do assert(back.values[i] == data.values[i]) end
assert(back.nested.a == 1 and back.nested.b[1] == true and back.nested.b[2] == false)
local m, b, se, seb, r2 = scincus.fit_line({1, 2, 3, 4}, {3.1, 4.9, 7.2, 8.8})
print(string.format("FIT %.6f %.6f %.6f %.6f", m, b, se, r2))
local m2, b2, se2 = scincus.fit_line({0, 1, 2}, {1, 3, 5})
assert(math.abs(m2 - 2) < 1e-12 and math.abs(b2 - 1) < 1e-12 and se2 < 1e-12)
print("OK")
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("OK"), std::string::npos);
  // slope 1.94, intercept 1.15, slope s.e. sqrt(SSR/(n-2)/Sxx) with SSR = 0.082, Sxx = 5.
  EXPECT_NE(r.output.find("FIT 1.940000 1.150000 0.090554 0.995661"), std::string::npos) << r.output;
  std::string csv = read_text(dir + "/t.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "f,n,name,ok,v");
  EXPECT_NE(csv.find("0.1,7,\"a, \"\"quoted\"\" name\",true,0.3333333333333333\n1e-300,-1,plain,false,-2.5e+10\n"), std::string::npos) << csv;
}

// JSON is read as JSON (not as YAML): a key given twice, an unquoted key and
// YAML's bare `on` are errors naming the file; numbers are written as the
// shortest text that reads back exactly.
TEST_F(LuaApi, JsonIsStrictAndNumbersAreShortest) {
  scincus::test::write_text(dir + "/dup.json", "{\"a\": 1, \"b\": {\"c\": 2, \"c\": 3}}\n");
  scincus::test::write_text(dir + "/unquoted.json", "{a: 1}\n");
  scincus::test::write_text(dir + "/on.json", "{\"flag\": on}\n");
  CommandResult r = script("json.lua", R"LUA(
for _, name in ipairs({"dup.json", "unquoted.json", "on.json"}) do
  local ok, err = pcall(scincus.read_json, name)
  assert(not ok, name .. " was accepted")
  print("REFUSED", err)
end
scincus.write_json("n.json", {mu_pp = 0.08, wall_s = 1.155881836, third = 1/3, tiny = 1e-5, count = 3})
local back = scincus.read_json("n.json")
assert(back.mu_pp == 0.08 and back.third == 1/3 and back.tiny == 1e-5 and math.type(back.count) == "integer")
print("OK")
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dup.json: not valid JSON: the key \"c\" appears twice"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unquoted.json: not valid JSON"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("on.json: not valid JSON"), std::string::npos) << r.output;
  const std::string text = read_text(dir + "/n.json");
  EXPECT_NE(text.find("\"mu_pp\": 0.08,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"wall_s\": 1.155881836"), std::string::npos) << text;
  EXPECT_NE(text.find("\"third\": 0.3333333333333333,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"tiny\": 1e-05"), std::string::npos) << text;
}

// Width and height from a PNG's IHDR chunk.
bool png_size(const std::string& path, uint32_t& w, uint32_t& h) {
  std::ifstream f(path, std::ios::binary);
  unsigned char b[24];
  if (!f.read(reinterpret_cast<char*>(b), 24)) return false;
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  for (int i = 0; i < 8; ++i)
    if (b[i] != sig[i]) return false;
  if (std::string(reinterpret_cast<char*>(b) + 12, 4) != "IHDR") return false;
  w = (uint32_t(b[16]) << 24) | (uint32_t(b[17]) << 16) | (uint32_t(b[18]) << 8) | b[19];
  h = (uint32_t(b[20]) << 24) | (uint32_t(b[21]) << 16) | (uint32_t(b[22]) << 8) | b[23];
  return true;
}

TEST_F(LuaApi, PlotWritesPngOfTheRequestedSize) {
  CommandResult r = script("plot.lua", R"LUA(
local x, y = {}, {}
for i = 1, 50 do x[i] = i / 10; y[i] = math.sin(x[i]) end
scincus.plot{file = "a.png", x = x, y = y, xlabel = "t (s)", ylabel = "y (m)", title = "it's a sine",
             width = 640, height = 480}
scincus.plot{file = "b.png", series = {{x = x, y = y, label = "sin"}, {x = {1, 2, 3}, y = {0, 0.5, 1},
             yerr = {0.1, 0.1, 0.2}, label = "with errors"}}, xlabel = "f (Hz)", ylabel = "v (m/s)"}
local ok, err = pcall(scincus.plot, {file = "c.png", x = {1, 2}, y = {1}})
assert(not ok and err:find("2 x values and 1 y values"), err)
print("OK")
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  uint32_t w = 0, h = 0;
  ASSERT_TRUE(png_size(dir + "/a.png", w, h));
  EXPECT_EQ(w, 640u);
  EXPECT_EQ(h, 480u);
  ASSERT_TRUE(png_size(dir + "/b.png", w, h));
  EXPECT_EQ(w, 800u);
  EXPECT_EQ(h, 600u);
  // Without gnuplot on PATH: a clear error naming the package.
  scincus::test::write_text(dir + "/nognuplot.lua", "scincus.plot{file = 'n.png', x = {1, 2}, y = {1, 2}}\n");
  r = scincus::test::run_command("cd '" + dir + "' && PATH=/nonexistent " + std::string(SCINCUS_EXE) +
                                 " script nognuplot.lua");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nognuplot.lua:1: plot: gnuplot was not found on PATH (install the Debian package "
                          "gnuplot-nox)"),
            std::string::npos)
      << r.output;
}

// The built-in traveling_wave written as a Lua gait, with its smoothstep ramp:
// the same trajectory to round-off, and the joints follow the Lua function.
TEST_F(LuaApi, LuaGaitEqualsBuiltinTravelingWave) {
  // The scene using the Lua gait (and sensor) by name.
  std::string lua_scene = scincus::test::kTinyScene;
  lua_scene.replace(lua_scene.find("type: traveling_wave"), 20, "type: lua_wave");
  lua_scene += "  lua_joints: {rate_hz: 50}\n";
  scincus::test::write_text(dir + "/lua_gait.yaml", lua_scene);
  CommandResult r = script("gait.lua", R"LUA(
scincus.gait("lua_wave", function(joint, t, n, p)
  local s = p.ramp_cycles > 0 and t * p.frequency_hz / p.ramp_cycles or 1.0
  local ramp = s >= 1.0 and 1.0 or (s <= 0.0 and 0.0 or s * s * (3.0 - 2.0 * s))
  return p.amplitude_rad * p.wavelengths * math.sin(2 * math.pi * p.wavelengths * joint / n
                                                    - 2 * math.pi * p.frequency_hz * t) * ramp
end, {frequency_hz = {default = 0.5, unit = "Hz", min = 0}, amplitude_rad = 0.5, wavelengths = 1.0,
      ramp_cycles = 1.0})
-- a Lua sensor recording the joints as the state table gives them
scincus.sensor("lua_joints", function(state)
  return {a1 = state.joints[1], a2 = state.joints[2], target1 = state.targets[1], comx = state.com.x,
          n = state.n}
end, {rate_hz = 100})
local builtin = scincus.load("tiny.yaml")
local lua = scincus.load("lua_gait.yaml")
local a = builtin:run{out = "out/builtin", quiet = true}
local b = lua:run{out = "out/lua", quiet = true}
local ca, cb = a.series.com_tracker, b.series.com_tracker
assert(#ca.t_s == #cb.t_s)
local worst = 0
for k = 1, #ca.t_s do
  worst = math.max(worst, math.abs(ca.x_m[k] - cb.x_m[k]), math.abs(ca.y_m[k] - cb.y_m[k]))
end
print(string.format("WORST %.3g", worst))
local ja, jb = a.series.joint_torque, b.series.joint_torque
for k = 1, #ja.t_s do
  assert(math.abs(ja.target_rad_1[k] - jb.target_rad_1[k]) < 1e-12, "target row " .. k)
end
local lj = b.series.lua_joints
assert(#lj.t_s > 10 and lj.n[1] == 3)
-- the joints follow the prescribed angles (position control)
local gap = 0
for k = 1, #lj.t_s do gap = math.max(gap, math.abs(lj.a1[k] - lj.target1[k])) end
print(string.format("GAP %.3g", gap))
assert(gap < 0.05)
-- and the prescribed angles are the Lua function's
local t = lj.t_s[#lj.t_s]
print(string.format("TARGET %.6f %.6f", lj.target1[#lj.t_s], 0.6 * math.sin(2 * math.pi / 3 - 2 * math.pi * t)))
assert(math.abs(lj.target1[#lj.t_s] - 0.6 * math.sin(2 * math.pi / 3 - 2 * math.pi * t)) < 1e-9)
local names = {}
for _, p in ipairs(scincus.plugins("gait")) do names[#names + 1] = p.name end
print("GAITS " .. table.concat(names, " "))
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("WORST 0\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GAITS "), std::string::npos);
  EXPECT_NE(r.output.find("lua_wave"), std::string::npos);
  EXPECT_NE(r.output.find("traveling_wave"), std::string::npos);
  // The Lua sensor wrote its series: 50 Hz over 0.2 s.
  auto cols = read_csv_columns(dir + "/out/lua/series/lua_joints.csv");
  ASSERT_EQ(cols.size(), 6u);  // t_s + 5 values
  EXPECT_GE(cols[0].size(), 10u);
  EXPECT_LE(cols[0].size(), 12u);
  EXPECT_EQ(scincus::test::csv_header(dir + "/out/lua/series/lua_joints.csv"), "t_s,a1,a2,comx,n,target1");
}

TEST_F(LuaApi, LuaGaitParametersAreValidatedLikeAnyPlugin) {
  std::string lua_scene = scincus::test::kTinyScene;
  lua_scene.replace(lua_scene.find("type: traveling_wave"), 20, "type: checked_gait");
  const std::string wave_params = "  amplitude_rad: 0.6\n  ramp_cycles: 0.1\n";
  lua_scene.replace(lua_scene.find(wave_params), wave_params.size(), "  mode: fast\n");
  scincus::test::write_text(dir + "/checked.yaml", lua_scene);
  CommandResult r = script("decl.lua", R"LUA(
scincus.gait("checked_gait", function() return 0 end,
  {frequency_hz = {default = 0.5, unit = "Hz", min = 0, max = 5, doc = "f"},
   mode = {type = "choice", choices = {"slow", "fast"}, default = "slow"},
   count = {type = "int", default = 2}})
local s = scincus.load("checked.yaml")
assert(s:get("gait.mode") == "fast" and s:get("gait.count") == 2)
local function err(k, v) local ok, e = pcall(function() s:set(k, v) end); assert(not ok); print("ERR " .. e) end
err("gait.frequency_hz", 7)
err("gait.mode", "medium")
err("gait.frequnecy_hz", 1)
err("gait.count", 1.5)
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ERR decl.lua:8: --set gait.frequency_hz=7: gait.frequency_hz: "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("gait.mode"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'frequency_hz'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gait.count"), std::string::npos) << r.output;
}

// run_lua_script called in this process (the test binary is not `scincus`:
// sweeps find the executable through ScriptOptions::executable).
TEST_F(LuaApi, InProcessScriptReturnsExitCodes) {
  scincus::test::write_text(dir + "/inproc.lua", "local s = scincus.load('" + dir + "/tiny.yaml')\n"
                            "local rs = scincus.sweep(s, {{frequency_hz = 2}, {frequency_hz = 3}}, {jobs = 2})\n"
                            "assert(rs[1].status == 'ok' and rs[2].status == 'ok')\n"
                            "scincus.write_json('" + dir + "/inproc.json', {n = #rs})\n");
  scincus::ScriptOptions options;
  options.script_path = dir + "/inproc.lua";
  options.executable = SCINCUS_EXE;
  options.quiet = true;
  EXPECT_EQ(scincus::run_lua_script(options), 0);
  EXPECT_NE(read_text(dir + "/inproc.json").find("\"n\": 2"), std::string::npos);
  scincus::test::write_text(dir + "/inproc3.lua", "local s = scincus.load('" + dir + "/tiny.yaml')\n"
                            "s:set('world.domain_max_m', '[0.001, 1, 1]')\ns:run{quiet = true}\n");
  options.script_path = dir + "/inproc3.lua";
  EXPECT_EQ(scincus::run_lua_script(options), 3);
  scincus::test::write_text(dir + "/inproc2.lua", "error('no')\n");
  options.script_path = dir + "/inproc2.lua";
  EXPECT_EQ(scincus::run_lua_script(options), 2);
}

TEST_F(LuaApi, SweepWithLuaPluginRunsInProcess) {
  std::string lua_scene = scincus::test::kTinyScene;
  lua_scene.replace(lua_scene.find("type: traveling_wave"), 20, "type: lua_sine");
  const std::string wave_params = "  amplitude_rad: 0.6\n  ramp_cycles: 0.1\n";
  lua_scene.replace(lua_scene.find(wave_params), wave_params.size(), "");
  scincus::test::write_text(dir + "/lua_sine.yaml", lua_scene);
  CommandResult r = script("lsweep.lua", R"LUA(
local calls = 0
scincus.gait("lua_sine", function(joint, t, n, p)
  calls = calls + 1
  return 0.3 * math.sin(2 * math.pi * (joint / n - p.frequency_hz * t))
end, {frequency_hz = 1.0})
local s = scincus.load("lua_sine.yaml")
local rs = scincus.sweep(s, {{frequency_hz = 0.5}, {frequency_hz = 2}}, {jobs = 4, quiet = true})
assert(#rs == 2 and rs[1].status == "ok" and rs[2].status == "ok")
print("CALLS", calls)
-- each run got its own set's frequency: the prescribed angle of joint 1 at
-- the last sampled time is the Lua function's at that frequency
for i, f in ipairs({0.5, 2}) do
  local jt = rs[i].series.joint_torque
  local t, got = jt.t_s[#jt.t_s], jt.target_rad_1[#jt.t_s]
  local want = 0.3 * math.sin(2 * math.pi * (1 / 3 - f * t))
  print("FREQ", f, got, want)
  assert(math.abs(got - want) < 1e-9, "run " .. i .. ": target " .. got .. " is not the gait's at " .. f .. " Hz")
end
)LUA");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("CALLS\t800"), std::string::npos) << r.output;  // 2 runs x 200 steps x 2 joints
}

TEST_F(LuaApi, LuaPluginErrorNamesTheScriptLine) {
  std::string lua_scene = scincus::test::kTinyScene;
  lua_scene.replace(lua_scene.find("type: traveling_wave"), 20, "type: bad_gait");
  const std::string wave_params = "  amplitude_rad: 0.6\n  ramp_cycles: 0.1\n";
  lua_scene.replace(lua_scene.find(wave_params), wave_params.size(), "");
  scincus::test::write_text(dir + "/bad.yaml", lua_scene);
  CommandResult r = script("badgait.lua", R"LUA(scincus.gait("bad_gait", function(joint, t)
  if t > 0.05 then
    error("too late")
  end
  return 0
end, {frequency_hz = 1.0})
scincus.load("bad.yaml"):run{quiet = true}
)LUA");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("badgait.lua:3: too late"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stack traceback"), std::string::npos) << r.output;
}

TEST_F(LuaApi, ScriptErrorExits2WithFileLineAndTraceback) {
  CommandResult r = script("err.lua", "local function f()\n  error('boom')\nend\nf()\n");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("err.lua:2: boom"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stack traceback:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("err.lua:4:"), std::string::npos) << r.output;  // the caller in the traceback
  r = script("syntax.lua", "local x = 1\nlocal y = = 2\n");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("syntax.lua:2:"), std::string::npos) << r.output;
  r = script("nil.lua", "local t = nil\nprint(t.x)\n");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nil.lua:2: attempt to index a nil value"), std::string::npos) << r.output;
  r = script("ok.lua", "print('fine')\n");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = scincus::test::run_scincus("script /nonexistent/x.lua");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
