#include <gtest/gtest.h>
#include <scincus/scincus.h>

#include "test_util.h"

namespace {

const std::string kPlugins = std::string(SCINCUS_BINARY_DIR) + "/plugins";

TEST(PluginLoader, LoadsBuiltInLibraryAndItsDeclarations) {
  scincus::Registry registry;
  scincus::load_plugin_library(registry, kPlugins + "/scincus_segmented.so");
  const scincus::PluginInfo* info = registry.find(scincus::kind::kRobot, "segmented");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->library, kPlugins + "/scincus_segmented.so");
  bool has_segments = false;
  for (const auto& d : info->params)
    if (d.name == "segments") {
      has_segments = true;
      EXPECT_EQ(d.type, scincus::ParamType::Int);
      EXPECT_EQ(std::get<long long>(*d.default_value), 7);
      EXPECT_EQ(d.min, 2);
      EXPECT_EQ(d.max, 48);
    }
  EXPECT_TRUE(has_segments);
}

TEST(PluginLoader, LoadsEveryLibraryOnThePath) {
  scincus::Registry registry;
  scincus::load_plugin_libraries(registry, {kPlugins, "/nonexistent/folder"});
  for (const char* name : {"segmented"}) EXPECT_NE(registry.find("robot", name), nullptr);
  EXPECT_NE(registry.find("gait", "traveling_wave"), nullptr);
  EXPECT_NE(registry.find("contact", "rigid_floor"), nullptr);
  for (const char* name : {"com_tracker", "markers", "joint_torque", "swim_summary"})
    EXPECT_NE(registry.find("sensor", name), nullptr) << name;
}

TEST(PluginLoader, RefusesLibraryOfThisVersionBuiltWithAnotherStringAbi) {
  scincus::Registry registry;
  const std::string path = std::string(SCINCUS_BINARY_DIR) + "/test_plugins/wrong_abi/scincus_test_wrong_abi.so";
  try {
    scincus::load_plugin_library(registry, path);
    FAIL() << "a library built with another std::string ABI was loaded";
  } catch (const scincus::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("std::string ABI (_GLIBCXX_USE_CXX11_ABI=0 against 1)"), std::string::npos) << msg;
  }
  EXPECT_TRUE(registry.all().empty());
  // The same SDK's own plugins carry this build's ABI and load.
  EXPECT_EQ(scincus::kernel_plugin_abi().cxx11_string_abi, 1);
}

TEST(PluginLoader, RefusesLibraryBuiltForAnotherSdkVersion) {
  scincus::Registry registry;
  const std::string path = std::string(SCINCUS_BINARY_DIR) + "/test_plugins/wrong_sdk/scincus_test_wrong_sdk.so";
  try {
    scincus::load_plugin_library(registry, path);
    FAIL() << "a library built for another SDK version was loaded";
  } catch (const scincus::InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("version " + std::to_string(SCINCUS_SDK_VERSION + 41)), std::string::npos) << msg;
    EXPECT_NE(msg.find("SDK version " + std::to_string(SCINCUS_SDK_VERSION)), std::string::npos) << msg;
  }
  EXPECT_TRUE(registry.all().empty());
}

TEST(PluginLoader, RefusesFileThatIsNotAPlugin) {
  std::string dir = scincus::test::make_temp_dir("notplugin");
  std::string path = dir + "/scincus_garbage.so";
  scincus::test::write_text(path, "not an ELF file");
  scincus::Registry registry;
  EXPECT_THROW(scincus::load_plugin_library(registry, path), scincus::InputError);
}

TEST(PluginLoader, CommandLineRefusesWrongSdkOnPluginPath) {
  auto r = scincus::test::run_scincus("plugins --plugin-path " + std::string(SCINCUS_BINARY_DIR) +
                                      "/test_plugins/wrong_sdk");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scincus_test_wrong_sdk.so was built for Scincus SDK version"), std::string::npos) << r.output;
}

TEST(PluginLoader, PluginsCommandPrintsEveryPluginAndParameterTable) {
  auto r = scincus::test::run_scincus("plugins");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* s : {"robot/segmented", "gait/traveling_wave", "contact/rigid_floor", "sensor/swim_summary",
                        "A_over_lambda", "frequency_hz", "version 1.0"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
}

}  // namespace
