// The `scincus` command line (CLI11): typed options, unknown options and
// stray words refused with exit 2, --help per subcommand, the plugin
// reference in its three forms, and the heartbeat a long run prints into a
// log (stderr not a terminal).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test_util.h"

namespace {

using scincus::test::run_scincus;

TEST(CommandLine, BadOptionsAreRefusedWithExitTwo) {
  const std::string scene = scincus::test::source_path("scenes/impact.yaml");
  struct Case {
    std::string args, says;
  };
  for (const Case& k : {Case{"run " + scene + " --threads abc", "--threads"},
                        Case{"run " + scene + " --threads 0", "--threads"},
                        Case{"run " + scene + " --stop-at -1", "--stop-at"},
                        Case{"run " + scene + " --checkpoint-every abc", "--checkpoint-every"},
                        Case{"run " + scene + " --frobnicate", "--frobnicate"},
                        Case{"plugins --threads 3", "--threads"},
                        Case{"check " + scene + " --out x", "--out"},
                        Case{"script --wall-limit abc x.lua", "--wall-limit"},
                        Case{"--heartbeat -1 run " + scene, "--heartbeat"},
                        Case{"", "subcommand"}}) {
    const auto r = run_scincus(k.args);
    EXPECT_EQ(r.exit_code, 2) << k.args << "\n" << r.output;
    EXPECT_NE(r.output.find(k.says), std::string::npos) << k.args << "\n" << r.output;
  }
}

TEST(CommandLine, EverySubcommandHasHelp) {
  for (const char* sub : {"run", "check", "plugins", "script", "export"}) {
    const auto r = run_scincus(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub << "\n" << r.output;
    EXPECT_NE(r.output.find("Usage:"), std::string::npos) << sub << "\n" << r.output;
  }
  EXPECT_NE(run_scincus("run --help").output.find("--checkpoint-every"), std::string::npos);
}

TEST(CommandLine, PluginReferenceFiltersAndFormats) {
  const auto one = run_scincus("plugins dem");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("contact/dem"), std::string::npos);
  EXPECT_EQ(one.output.find("robot/segmented"), std::string::npos) << "the filter was ignored";
  EXPECT_EQ(run_scincus("plugins nosuch").exit_code, 2);

  const auto text = run_scincus("plugins");
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.output.find("world:"), std::string::npos);
  std::istringstream lines(text.output);
  std::string line;
  while (std::getline(lines, line)) EXPECT_LE(line.size(), 120u) << line;

  const auto json = run_scincus("plugins --json");
  ASSERT_EQ(json.exit_code, 0);
  const nlohmann::json doc = nlohmann::json::parse(json.output);
  ASSERT_TRUE(doc.contains("world"));
  bool dt_s = false;
  for (const auto& p : doc["world"]) dt_s = dt_s || p["name"] == "dt_s";
  EXPECT_TRUE(dt_s);
  bool segmented = false;
  for (const auto& p : doc["plugins"])
    if (p["name"] == "segmented") {
      segmented = true;
      bool end_shape = false;
      for (const auto& q : p["params"]) end_shape = end_shape || (q["name"] == "end_shape" && q["choices"].size() == 2);
      EXPECT_TRUE(end_shape) << p.dump(2);
    }
  EXPECT_TRUE(segmented);

  const auto md = run_scincus("plugins --markdown segmented");
  ASSERT_EQ(md.exit_code, 0);
  EXPECT_NE(md.output.find("| parameter | unit | default | range | meaning |"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("| segments | 1 | 7 | 2..48 |"), std::string::npos) << md.output;
}

// A run whose stderr is a file prints a progress line every --heartbeat
// seconds of wall time (here a robot in empty space, a few seconds of wall).
TEST(CommandLine, RunOffATerminalPrintsAHeartbeat) {
  const std::string dir = scincus::test::make_temp_dir("heartbeat");
  scincus::test::write_text(dir + "/s.yaml",
                            "world: {dt_s: 2.0e-5, duration_s: 1.0}\n"
                            "robot: {type: segmented, segments: 7, motion: fixed_depth}\n"
                            "gait: {type: traveling_wave, frequency_hz: 1.0}\n");
  const auto r = run_scincus("--heartbeat 0.05 run " + dir + "/s.yaml --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto first = r.output.find("scincus: t = ");
  ASSERT_NE(first, std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scincus: t = ", first + 1), std::string::npos) << "one heartbeat only:\n" << r.output;
  EXPECT_NE(r.output.find("ETA"), std::string::npos);
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << "in-place progress in a log";
  const auto quiet = run_scincus("--heartbeat 0.05 run " + dir + "/s.yaml --quiet --out " + dir + "/quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("scincus: t = "), std::string::npos) << quiet.output;
  EXPECT_EQ(scincus::test::read_text(dir + "/out/status"), "ok\n");
}

}  // namespace
