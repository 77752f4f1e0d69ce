// `scincus script --sandbox`: each forbidden call is refused with a clear
// error, files are written under the output directory only (no `..` or
// symbolic-link escapes), and the wall-clock limit stops a script.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>

#include "lua_test_util.h"

namespace {

using scincus::test::CommandResult;
using scincus::test::file_exists;
using scincus::test::LuaFixture;

class LuaSandbox : public ::testing::Test, public LuaFixture {
 protected:
  // Runs TEXT under the sandbox with output directory `out` (in the test folder).
  CommandResult sandboxed(const std::string& text, const std::string& extra = "") {
    return script("s.lua", text, "--sandbox --out out " + extra);
  }
};

// One forbidden operation per script: each one ends the script with exit 2
// and names the script line.
struct Forbidden {
  const char* code;
  const char* expect;  // in the error output
};

TEST_F(LuaSandbox, EachForbiddenCallIsRefused) {
  const Forbidden cases[] = {
      {"os.execute('touch pwned')", "s.lua:1: attempt to call a nil value (field 'execute')"},
      {"io.popen('touch pwned')", "s.lua:1: attempt to call a nil value (field 'popen')"},
      {"package.loadlib('libc.so.6', 'system')", "s.lua:1: attempt to call a nil value (field 'loadlib')"},
      {"require('lfs')", "module 'lfs' not found"},
      {"require('..pwned')", "sandbox: module name '..pwned' refused"},
      {"os.getenv('HOME')", "s.lua:1: attempt to call a nil value (field 'getenv')"},
      {"io.open('pwned.txt', 'w')", "s.lua:1: sandbox: refusing to write 'pwned.txt'"},
      {"io.open('out/../pwned.txt', 'w')", "s.lua:1: sandbox: refusing to write 'out/../pwned.txt'"},
      {"io.open('/etc/passwd')", "s.lua:1: sandbox: refusing to read '/etc/passwd'"},
      {"io.lines('/etc/passwd')", "s.lua:1: sandbox: refusing to read '/etc/passwd'"},
      {"io.output('pwned.txt')", "s.lua:1: sandbox: refusing to write 'pwned.txt'"},
      {"os.remove('tiny.yaml')", "s.lua:1: sandbox: refusing to write 'tiny.yaml'"},
      {"os.rename('out/a', 'pwned.txt')", "s.lua:1: sandbox: refusing to write 'pwned.txt'"},
      {"dofile('/etc/passwd')", "s.lua:1: sandbox: refusing to read '/etc/passwd'"},
      {"scincus.write_csv('pwned.csv', {{a = 1}})", "s.lua:1: sandbox: refusing to write 'pwned.csv'"},
      {"scincus.write_json('out/../../pwned.json', {a = 1})", "sandbox: refusing to write 'out/../../pwned.json'"},
      {"scincus.plot{file = 'pwned.png', x = {1, 2}, y = {1, 2}}", "s.lua:1: sandbox: refusing to write 'pwned.png'"},
      {"scincus.load('tiny.yaml'):run{out = 'pwned_run', quiet = true}", "s.lua:1: sandbox: refusing to write 'pwned_run'"},
      {"scincus.sweep(scincus.load('tiny.yaml'), {{}}, {out = '/tmp/pwned_sweep'})",
       "sandbox: refusing to write '/tmp/pwned_sweep'"},
      {"scincus.mkdir('out/../pwned_dir')", "sandbox: refusing to write 'out/../pwned_dir'"},
      {"assert(load(string.dump(function() end)))", "attempt to load a binary chunk"},
      {"debug.sethook()", "s.lua:1: attempt to call a nil value (field 'sethook')"},
  };
  for (const auto& c : cases) {
    CommandResult r = sandboxed(std::string(c.code) + "\n");
    EXPECT_EQ(r.exit_code, 2) << c.code << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.code << "\n" << r.output;
  }
  EXPECT_FALSE(file_exists(dir + "/pwned"));
  EXPECT_FALSE(file_exists(dir + "/pwned.txt"));
  EXPECT_FALSE(file_exists(dir + "/pwned.csv"));
  EXPECT_FALSE(file_exists(dir + "/pwned.png"));
  EXPECT_FALSE(file_exists(dir + "/pwned_run"));
  EXPECT_FALSE(file_exists(dir + "/pwned_dir"));
  EXPECT_TRUE(file_exists(dir + "/tiny.yaml"));
}

TEST_F(LuaSandbox, SymlinkOutOfTheOutputDirectoryIsRefused) {
  ASSERT_EQ(system(("mkdir -p '" + dir + "/out' '" + dir + "/elsewhere' && ln -s ../elsewhere '" + dir +
                    "/out/link'")
                       .c_str()),
            0);
  CommandResult r = sandboxed("io.open('out/link/pwned.txt', 'w')\n");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("refusing to write 'out/link/pwned.txt'"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(dir + "/elsewhere/pwned.txt"));
}

TEST_F(LuaSandbox, AllowedWorkRunsUnderTheOutputDirectory) {
  scincus::test::write_text(dir + "/helper.lua", "return {answer = 42}\n");
  CommandResult r = sandboxed(R"LUA(
local h = require("helper")           -- a Lua file next to the script
assert(h.answer == 42)
assert(os.execute == nil and io.popen == nil and package.loadlib == nil and package.cpath == "")
local f = assert(io.open("out/note.txt", "w")); f:write("hello"); f:close()
assert(io.open("out/note.txt"):read("a") == "hello")
scincus.write_csv("out/t.csv", {{a = 1, b = 2}})
scincus.write_json("out/t.json", {a = 1})
scincus.plot{file = "out/p.png", x = {1, 2, 3}, y = {1, 4, 9}, xlabel = "x (1)", ylabel = "y (1)"}
local s = scincus.load("tiny.yaml")   -- the script's own folder may be read
local r = s:run{out = "out/run", quiet = true}
assert(#r.series.com_tracker.t_s > 10)
local rs = scincus.sweep(s, {{frequency_hz = 0.5}, {frequency_hz = 2}}, {jobs = 2, out = "out/sweep", quiet = true})
assert(rs[2].status == "ok", rs[2].error)
print("SANDBOX", scincus.sandbox)
)LUA",
                              "--wall-limit 60");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SANDBOX\ttrue"), std::string::npos) << r.output;
  EXPECT_TRUE(file_exists(dir + "/out/p.png"));
  EXPECT_TRUE(file_exists(dir + "/out/run/summary.json"));
  EXPECT_TRUE(file_exists(dir + "/out/sweep/run_002/summary.json"));
}

TEST_F(LuaSandbox, ScenePathsOutsideTheSandboxAreRefusedBeforeTheRun) {
  // A scene's plugins name files and programs through their parameters: a
  // shared script must not reach outside the sandbox through them either.
  const Forbidden cases[] = {
      {"s:set('sensors.camera', {ffmpeg = '/bin/sh'}); s:run{out = 'out/r', quiet = true}",
       "sensors.camera.ffmpeg = '/bin/sh': sandbox: a sandboxed script's scene may not name a program"},
      {"s:set('sensors.camera', {folder = '../../pwned'}); s:run{out = 'out/r', quiet = true}",
       "sensors.camera.folder = '../../pwned': sandbox: must be a folder inside the run directory"},
      {"s:set('contacts.dem', {cache_dir = '/tmp/pwned_cache', particles = {{position_m = {0, 0, 0.1}}}});"
       " s:run{out = 'out/r', quiet = true}",
       "contacts.dem.cache_dir = '/tmp/pwned_cache': sandbox: refusing to write outside the output directory"},
      {"s:set('contacts.rft', {medium = '/etc/passwd'}); s:run{out = 'out/r', quiet = true}",
       "contacts.rft.medium = '/etc/passwd': sandbox: refusing to read outside the script's folders"},
      {"s:set('contacts.rft', {medium = '../../../etc/passwd'}); scincus.sweep(s, {{}}, {out = 'out/sw', quiet = true})",
       "sweep set #1: contacts.rft.medium = '../../../etc/passwd': sandbox: refusing a path with '..'"},
  };
  for (const auto& c : cases) {
    CommandResult r = sandboxed("local s = scincus.load('tiny.yaml')\n" + std::string(c.code) + "\n");
    EXPECT_EQ(r.exit_code, 2) << c.code << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.code << "\n" << r.output;
    EXPECT_FALSE(file_exists(dir + "/out/r/summary.json")) << c.code;
  }
  EXPECT_FALSE(file_exists("/tmp/pwned_cache"));
}

TEST_F(LuaSandbox, WallClockLimitStopsTheScript) {
  auto t0 = std::chrono::steady_clock::now();
  CommandResult r = sandboxed("local n = 0\nwhile true do n = n + 1 end\n", "--wall-limit 1");
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.lua:2: wall-clock limit of 1 s exceeded"), std::string::npos) << r.output;
  EXPECT_LT(elapsed, 10.0);
  // Catching the error does not help: every later instruction fails too.
  t0 = std::chrono::steady_clock::now();
  r = sandboxed("while true do pcall(function() while true do end end) end\n", "--wall-limit 1");
  elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("wall-clock limit of 1 s exceeded"), std::string::npos) << r.output;
  EXPECT_LT(elapsed, 10.0);
  // A long simulation run from the script is stopped too.
  t0 = std::chrono::steady_clock::now();
  r = sandboxed("scincus.load('tiny.yaml'):set('duration_s', 1000):run{out = 'out/long', quiet = true}\n",
                "--wall-limit 1");
  elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("wall-clock limit of 1 s exceeded"), std::string::npos) << r.output;
  EXPECT_LT(elapsed, 10.0);
}

}  // namespace
