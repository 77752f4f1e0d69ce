// The SDK installs, and a plugin builds against it out of tree and loads.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace {

TEST(OutOfTreePlugin, BuildsAgainstInstalledSdkAndRuns) {
  using scincus::test::run_command;
  std::string tmp = scincus::test::make_temp_dir("sdk");
  std::string prefix = tmp + "/prefix";
  auto r = run_command("cmake --install " + std::string(SCINCUS_BINARY_DIR) + " --prefix " + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(scincus::test::file_exists(prefix + "/include/scincus/scincus.h"));
  // No build type given: the SDK's default (Release) applies.
  r = run_command("cmake -S " + scincus::test::source_path("examples/hello_sensor") + " -B " + tmp +
                  "/build -DCMAKE_PREFIX_PATH=" + prefix);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command("cmake --build " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(scincus::test::file_exists(tmp + "/build/scincus_hello_sensor.so"));

  // The installed program finds its own built-in plugins and the new one.
  std::string exe = prefix + "/bin/scincus";
  r = run_command("env -u SCINCUS_PLUGIN_PATH " + exe + " plugins --plugin-path " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("sensor/head_height  (version 0.1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot/segmented"), std::string::npos) << r.output;

  scincus::test::write_text(tmp + "/s.yaml",
                            "world: {dt_s: 1.0e-3, duration_s: 0.2}\nrobot: {type: segmented, segments: 3}\n"
                            "contacts: {rigid_floor: {}}\nsensors: {head_height: {rate_hz: 100}}\n");
  r = run_command("env -u SCINCUS_PLUGIN_PATH " + exe + " run " + tmp + "/s.yaml --quiet --out " + tmp +
                  "/out --plugin-path " + tmp + "/build");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(scincus::test::csv_header(tmp + "/out/series/head_height.csv"), "t_s,head_z_m");
  EXPECT_NE(scincus::test::read_text(tmp + "/out/summary.json").find("\"highest_head_m\""), std::string::npos);
  EXPECT_NE(scincus::test::read_text(tmp + "/build/CMakeCache.txt").find("CMAKE_BUILD_TYPE:STRING=Release"),
            std::string::npos);
}

TEST(OutOfTreePlugin, BuildsAgainstTheBuildTreeOptimisedAndResumesExactly) {
  using scincus::test::run_command;
  std::string tmp = scincus::test::make_temp_dir("sdk_build_tree");
  auto r = run_command("cmake -S " + scincus::test::source_path("examples/hello_sensor") + " -B " + tmp +
                       "/build -DCMAKE_PREFIX_PATH=" + std::string(SCINCUS_BINARY_DIR));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(scincus::test::read_text(tmp + "/build/CMakeCache.txt").find("CMAKE_BUILD_TYPE:STRING=Release"),
            std::string::npos);
  r = run_command("cmake --build " + tmp + "/build --verbose");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("-O3"), std::string::npos) << "the plugin was compiled without optimisation:\n" << r.output;
  ASSERT_TRUE(scincus::test::file_exists(tmp + "/build/scincus_hello_sensor.so"));

  // The example keeps state (its highest point): dropped from 0.3 m, the
  // head is highest at the start, long before the stop, so a resumed run
  // that forgot it would report a lower value.
  scincus::test::write_text(tmp + "/s.yaml",
                            "world: {dt_s: 1.0e-3, duration_s: 0.4}\n"
                            "robot: {type: segmented, segments: 3, center_m: [0, 0, 0.3]}\n"
                            "contacts: {rigid_floor: {}}\nsensors: {head_height: {rate_hz: 100}}\n");
  const std::string plugin = " --plugin-path " + tmp + "/build";
  r = scincus::test::run_scincus("run " + tmp + "/s.yaml --quiet --out " + tmp + "/whole" + plugin);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = scincus::test::run_scincus("run " + tmp + "/s.yaml --quiet --stop-at 0.3 --out " + tmp + "/parts" + plugin);
  ASSERT_EQ(r.exit_code, 3) << r.output;
  r = scincus::test::run_scincus("run --resume " + tmp + "/parts --quiet" + plugin);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double whole = scincus::test::json_number(scincus::test::read_text(tmp + "/whole/summary.json"), "highest_head_m");
  const double parts = scincus::test::json_number(scincus::test::read_text(tmp + "/parts/summary.json"), "highest_head_m");
  EXPECT_NEAR(whole, 0.3, 1e-3);
  EXPECT_EQ(whole, parts);
}

}  // namespace
