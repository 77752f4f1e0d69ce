// The SDK installs, and a plugin builds against it out of tree and loads.
#include <gtest/gtest.h>

#include "test_util.h"

namespace {

TEST(OutOfTreePlugin, BuildsAgainstInstalledSdkAndRuns) {
  using scincus::test::run_command;
  std::string tmp = scincus::test::make_temp_dir("sdk");
  std::string prefix = tmp + "/prefix";
  auto r = run_command("cmake --install " + std::string(SCINCUS_BINARY_DIR) + " --prefix " + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(scincus::test::file_exists(prefix + "/include/scincus/scincus.h"));
  r = run_command("cmake -S " + scincus::test::source_path("examples/hello_sensor") + " -B " + tmp +
                  "/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=" + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command("cmake --build " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(scincus::test::file_exists(tmp + "/build/scincus_hello_sensor.so"));

  // The installed program finds its own built-in plugins and the new one.
  std::string exe = prefix + "/bin/scincus";
  r = run_command("env -u SCINCUS_PLUGIN_PATH " + exe + " plugins --plugin-path " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sensor/head_height  version 0.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot/segmented"), std::string::npos) << r.output;

  scincus::test::write_text(tmp + "/s.yaml",
                            "world: {dt_s: 1.0e-3, duration_s: 0.2}\nrobot: {type: segmented, segments: 3}\n"
                            "contacts: {rigid_floor: {}}\nsensors: {head_height: {rate_hz: 100}}\n");
  r = run_command("env -u SCINCUS_PLUGIN_PATH " + exe + " run " + tmp + "/s.yaml --quiet --out " + tmp +
                  "/out --plugin-path " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(scincus::test::csv_header(tmp + "/out/series/head_height.csv"), "t_s,head_z_m");
  EXPECT_NE(scincus::test::read_text(tmp + "/out/summary.json").find("\"highest_head_m\""), std::string::npos);
}

}  // namespace
