#pragma once
// Helpers of the Lua tests: a tiny scene (3 segments on the rigid floor,
// 0.2 s at dt = 1e-3) and running `scincus script` on a script text.
#include <string>

#include "test_util.h"

namespace scincus::test {

inline const char* kTinyScene = R"(name: tiny
params:
  frequency_hz: 1.0
  duration_s: 0.2
world:
  dt_s: 1.0e-3
  duration_s: ${duration_s}
robot:
  type: segmented
  segments: 3
  length_m: 0.2
  motion: free_heave
  center_m: [0, 0, 0.027]
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  amplitude_rad: 0.6
  ramp_cycles: 0.1
contacts:
  rigid_floor: {friction: 0.3}
sensors:
  com_tracker: {rate_hz: 100}
  joint_torque: {rate_hz: 100}
)";

struct LuaFixture {
  std::string dir;
  LuaFixture() {
    dir = make_temp_dir("lua");
    write_text(dir + "/tiny.yaml", kTinyScene);
  }
  ~LuaFixture() {
    if (!dir.empty() && std::getenv("SCINCUS_KEEP_TEST_DIRS") == nullptr)
      run_command("rm -rf '" + dir + "'");
  }
  /// Writes NAME with TEXT into the test folder and runs `scincus script
  /// [OPTIONS] NAME ARGS` from that folder.
  CommandResult script(const std::string& name, const std::string& text, const std::string& options = "",
                       const std::string& args = "") {
    write_text(dir + "/" + name, text);
    return run_command("cd '" + dir + "' && " + std::string(SCINCUS_EXE) + " script " + options + " " + name +
                       " " + args);
  }
};

}  // namespace scincus::test
