// The SDK's defaults are the safe ones: a plugin that keeps state without
// saving it is refused under checkpoints (naming it), and two plugins writing
// one summary key is an error naming both, never a silent overwrite.
#include <gtest/gtest.h>

#include "test_util.h"

namespace {

using scincus::test::run_scincus;

const std::string kCountingPlugin = std::string(SCINCUS_BINARY_DIR) + "/test_plugins/counting_sensor";

std::string scene_with_sensors(const std::string& sensors) {
  const std::string dir = scincus::test::make_temp_dir("sdk_defaults");
  const std::string path = dir + "/s.yaml";
  scincus::test::write_text(path,
                            "world: {dt_s: 1.0e-3, duration_s: 0.05}\n"
                            "robot: {type: segmented, segments: 3}\n"
                            "contacts: {rigid_floor: {}}\n"
                            "sensors:\n" + sensors);
  return path;
}

TEST(SdkDefaults, StatefulPluginWithoutSaveLoadIsRefusedUnderCheckpoints) {
  const std::string scene = scene_with_sensors("  counter: {type: counting_sensor}\n");
  const std::string out = scincus::test::make_temp_dir("sdk_defaults_out");
  auto r = run_scincus("run " + scene + " --quiet --checkpoint-every 0.01 --out " + out + " --plugin-path " +
                       kCountingPlugin);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sensor plugin 'counter'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("does not support checkpoints"), std::string::npos) << r.output;
  EXPECT_FALSE(scincus::test::file_exists(out + "/checkpoint.bin"));

  // Without checkpoints the same scene runs and the sensor counted every step.
  r = run_scincus("run " + scene + " --quiet --out " + out + " --plugin-path " + kCountingPlugin);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(scincus::test::json_number(scincus::test::read_text(out + "/summary.json"), "samples_counted"), 50);
}

TEST(SdkDefaults, BuiltInPluginsDeclareCheckpointSupport) {
  // The same scene without the test sensor checkpoints: every built-in plugin in it says so.
  const std::string scene = scene_with_sensors("  com_tracker: {}\n  joint_torque: {}\n");
  const std::string out = scincus::test::make_temp_dir("sdk_defaults_builtin");
  auto r = run_scincus("run " + scene + " --quiet --checkpoint-every 0.01 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(scincus::test::file_exists(out + "/checkpoint.bin"));
}

TEST(SdkDefaults, TwoPluginsWritingOneSummaryKeyIsAnErrorNamingBoth) {
  const std::string scene =
      scene_with_sensors("  first: {type: counting_sensor}\n  second: {type: counting_sensor}\n");
  const std::string out = scincus::test::make_temp_dir("sdk_defaults_dup");
  auto r = run_scincus("run " + scene + " --quiet --out " + out + " --plugin-path " + kCountingPlugin);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("summary key 'samples_counted' is written by both sensor plugin 'first' "
                           "(counting_sensor) and sensor plugin 'second' (counting_sensor)"),
            std::string::npos)
      << r.output;
  // The run's summary says so too, and keeps the first writer's value.
  const std::string summary = scincus::test::read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_EQ(scincus::test::json_number(summary, "samples_counted"), 50);
}

}  // namespace
