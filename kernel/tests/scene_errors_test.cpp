// Every kind of scene error names file:line:column and the dotted key.
#include <gtest/gtest.h>

#include <filesystem>
#include <scincus/scincus.h>
#include <scincus/scene.h>

#include "test_util.h"

namespace {

scincus::Registry& registry() { return scincus::default_registry(); }

const char* kGoodScene = R"(name: t
params:
  frequency_hz: 0.5
  cycles: 2
world:
  dt_s: 1.0e-3
  duration_s: ${cycles / frequency_hz}
robot:
  type: segmented
  segments: 5
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
contacts:
  rigid_floor: {friction: 0.3}
sensors:
  swim_summary: {}
)";

std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    scincus::Scene scene = scincus::Scene::load_string(yaml, "scene.yaml");
    for (const auto& s : sets) scene.set_assignment(s);
    scincus::resolve_scene(scene, registry());
  } catch (const scincus::InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(SceneErrors, GoodSceneResolvesWithDefaultsAndExpressions) {
  scincus::Scene scene = scincus::Scene::load_string(kGoodScene, "scene.yaml");
  scincus::ResolvedScene r = scincus::resolve_scene(scene, registry());
  EXPECT_DOUBLE_EQ(r.world.real("duration_s"), 4.0);
  EXPECT_DOUBLE_EQ(r.gait->real("frequency_hz"), 0.5);
  EXPECT_DOUBLE_EQ(r.gait->real("A_over_lambda"), 0.2);  // default filled
  EXPECT_EQ(r.robot->integer("segments"), 5);
  EXPECT_DOUBLE_EQ(r.robot->real("length_m"), 0.48);
  EXPECT_NE(r.resolved_yaml.find("A_over_lambda: 0.2"), std::string::npos) << r.resolved_yaml;
  EXPECT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0]->type_name, "rigid_floor");
}

TEST(SceneErrors, UnknownKeyHasLocationAndSuggestion) {
  std::string e = error_of(replace(kGoodScene, "  segments: 5", "  segmnets: 5"));
  EXPECT_EQ(e, "scene.yaml:10:3: robot.segmnets: unknown key (did you mean 'segments'?)");
}

TEST(SceneErrors, UnknownKeyInNestedInstance) {
  std::string e = error_of(replace(kGoodScene, "{friction: 0.3}", "{fricton: 0.3}"));
  EXPECT_EQ(e, "scene.yaml:15:17: contacts.rigid_floor.fricton: unknown key (did you mean 'friction'?)");
}

TEST(SceneErrors, UnknownTopLevelKey) {
  std::string e = error_of(replace(kGoodScene, "sensors:", "sensor:"));
  EXPECT_NE(e.find("scene.yaml:16:1: sensor: unknown top-level key (did you mean 'sensors'?)"), std::string::npos) << e;
}

TEST(SceneErrors, MissingRequiredKeyIsNamed) {
  std::string e = error_of(replace(kGoodScene, "  duration_s: ${cycles / frequency_hz}\n", ""));
  EXPECT_NE(e.find("scene.yaml:6:3: world.duration_s: missing required key 'duration_s'"), std::string::npos) << e;
}

TEST(SceneErrors, WrongTypeIsReported) {
  std::string e = error_of(replace(kGoodScene, "  segments: 5", "  segments: five"));
  EXPECT_EQ(e, "scene.yaml:10:13: robot.segments: expected an integer, got 'five'");
  e = error_of(replace(kGoodScene, "{friction: 0.3}", "{friction: [1, 2]}"));
  EXPECT_NE(e.find("scene.yaml:15:27: contacts.rigid_floor.friction: expected a real"), std::string::npos) << e;
}

TEST(SceneErrors, OutOfRangeIsReportedWithRangeAndUnit) {
  std::string e = error_of(replace(kGoodScene, "  segments: 5", "  segments: 60"));
  EXPECT_EQ(e, "scene.yaml:10:13: robot.segments: value 60 is out of range [2, 48]");
  e = error_of(replace(kGoodScene, "  dt_s: 1.0e-3", "  dt_s: -1"));
  EXPECT_EQ(e, "scene.yaml:6:9: world.dt_s: value -1 is out of range (0, 1] (s)");
}

TEST(SceneErrors, UnknownPluginTypeSuggestsOne) {
  std::string e = error_of(replace(kGoodScene, "type: traveling_wave", "type: travelling_wave"));
  EXPECT_EQ(e, "scene.yaml:12:9: gait.type: no gait plugin named 'travelling_wave' (did you mean 'traveling_wave'?)");
}

TEST(SceneErrors, BadChoiceIsReported) {
  std::string e = error_of(replace(kGoodScene, "  segments: 5", "  segments: 5\n  motion: fixed_dept"));
  EXPECT_NE(e.find("scene.yaml:11:11: robot.motion: 'fixed_dept' is not one of fixed_depth, free_heave, free (did you mean 'fixed_depth'?)"), std::string::npos) << e;
}

TEST(SceneErrors, ExpressionErrorsNameTheKey) {
  std::string e = error_of(replace(kGoodScene, "${frequency_hz}", "${frequncy_hz}"));
  EXPECT_NE(e.find("scene.yaml:13:17: gait.frequency_hz: in '${frequncy_hz}'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'frequency_hz'"), std::string::npos) << e;
  e = error_of(replace(kGoodScene, "${cycles / frequency_hz}", "${cycles / (frequency_hz - 0.5)}"));
  EXPECT_NE(e.find("world.duration_s"), std::string::npos) << e;
  EXPECT_NE(e.find("division by zero"), std::string::npos) << e;
}

TEST(SceneErrors, YamlSyntaxErrorHasLineAndColumn) {
  std::string e = error_of("world:\n  dt_s: [1, 2\n");
  EXPECT_EQ(e.rfind("scene.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find(":3:"), std::string::npos) << e;
}

TEST(SceneSet, OverridesParameterAndDottedKey) {
  scincus::Scene scene = scincus::Scene::load_string(kGoodScene, "scene.yaml");
  scene.set_assignment("frequency_hz=1");
  scene.set_assignment("robot.segments=15");
  scene.set_assignment("contacts.rigid_floor.friction=0.6");
  scincus::ResolvedScene r = scincus::resolve_scene(scene, registry());
  EXPECT_DOUBLE_EQ(r.gait->real("frequency_hz"), 1.0);
  EXPECT_DOUBLE_EQ(r.world.real("duration_s"), 2.0);  // cycles / frequency_hz follows the parameter
  EXPECT_EQ(r.robot->integer("segments"), 15);
  EXPECT_DOUBLE_EQ(r.contacts[0]->real("friction"), 0.6);
  EXPECT_EQ(scene.get("robot.segments", registry()), "15");
  EXPECT_EQ(scene.get("frequency_hz", registry()), "1");
  EXPECT_EQ(scene.get("gait.A_over_lambda", registry()), "0.2");
}

TEST(SceneSet, OverrideErrorsNameTheAssignment) {
  EXPECT_EQ(error_of(kGoodScene, {"robot.segments=1"}),
            "--set robot.segments=1: robot.segments: value 1 is out of range [2, 48]");
  EXPECT_EQ(error_of(kGoodScene, {"robot.segmets=9"}),
            "--set robot.segmets=9: robot.segmets: unknown key (did you mean 'segments'?)");
  EXPECT_EQ(error_of(kGoodScene, {"frequency_hz=fast"}),
            "--set frequency_hz=fast: frequency_hz: scene parameter 'frequency_hz' takes a number, got 'fast'");
  EXPECT_EQ(error_of(kGoodScene, {"frequncy_hz=1"}),
            "--set frequncy_hz=1: frequncy_hz: not a scene parameter nor a key (did you mean 'frequency_hz'?)");
  EXPECT_EQ(error_of(kGoodScene, {"nonsense"}), "--set nonsense: nonsense: expected KEY=VALUE");
}

TEST(SceneSet, ResolvedSceneResolvesToItself) {
  scincus::Scene scene = scincus::Scene::load_string(kGoodScene, "scene.yaml");
  scene.set_assignment("frequency_hz=0.75");
  scincus::ResolvedScene first = scincus::resolve_scene(scene, registry());
  scincus::ResolvedScene second =
      scincus::resolve_scene(scincus::Scene::load_string(first.resolved_yaml, "resolved.yaml"), registry());
  EXPECT_EQ(first.resolved_yaml, second.resolved_yaml);
}

TEST(SceneCheckCommand, BrokenSceneExits2WithLocation) {
  std::string dir = scincus::test::make_temp_dir("check");
  scincus::test::write_text(dir + "/broken.yaml", replace(kGoodScene, "  segments: 5", "  segmnets: 5"));
  auto r = scincus::test::run_scincus("check " + dir + "/broken.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(dir + "/broken.yaml:10:3: robot.segmnets: unknown key (did you mean 'segments'?)"),
            std::string::npos) << r.output;
  scincus::test::write_text(dir + "/good.yaml", kGoodScene);
  r = scincus::test::run_scincus("check " + dir + "/good.yaml --set robot.segments=99");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("robot.segments: value 99 is out of range [2, 48]"), std::string::npos) << r.output;
  r = scincus::test::run_scincus("check " + dir + "/good.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(SceneCheckCommand, AllShippedScenesValidate) {
  // every scene file shipped under scenes/ (demos included), found on disk
  // so that a new scene is checked without being listed here
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(scincus::test::source_path("scenes"))) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    auto r = scincus::test::run_scincus("check '" + e.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << e.path() << "\n" << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 16);
}

}  // namespace

namespace {
TEST(SceneSet, CopiesAreIndependent) {
  scincus::Scene a = scincus::Scene::load_string(kGoodScene, "scene.yaml");
  scincus::Scene b = a;
  b.set_assignment("robot.segments=9");
  scincus::Scene c;
  c = a;
  c.set_assignment("robot.segments=11");
  EXPECT_EQ(a.get("robot.segments", registry()), "5");
  EXPECT_EQ(b.get("robot.segments", registry()), "9");
  EXPECT_EQ(c.get("robot.segments", registry()), "11");
}
}  // namespace
