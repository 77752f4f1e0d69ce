// Every column, summary key and file a run writes is declared, by a plugin
// of its scene (PluginInfo::outputs) or by the kernel, so the reference
// (`scincus plugins`, the READMEs' Outputs tables) lists all of it; and every
// series column a plugin declares is in its series. Small scenes between them
// use every plugin kind and most plugins.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "scincus/scene.h"
#include "scincus/scincus.h"
#include "test_util.h"

namespace {

using scincus::OutputDecl;
using scincus::OutputKind;

struct Instance {
  std::string name;  // the key in the scene
  const scincus::PluginInfo* info = nullptr;
};

std::vector<Instance> scene_instances(const std::string& scene_path, const std::vector<std::string>& sets) {
  scincus::Registry& registry = scincus::default_registry();
  scincus::Scene scene = scincus::Scene::load_file(scene_path);
  for (const auto& s : sets) scene.set_assignment(s);
  const scincus::ResolvedScene resolved = scincus::resolve_scene(scene, registry);
  std::vector<Instance> out;
  auto add = [&](const char* kind, const std::shared_ptr<scincus::ParamSet>& set) {
    if (!set) return;
    const auto dot = set->path.rfind('.');
    out.push_back({dot == std::string::npos ? set->path : set->path.substr(dot + 1),
                   registry.find(kind, set->type_name)});
  };
  add(scincus::kind::kRobot, resolved.robot);
  add(scincus::kind::kGait, resolved.gait);
  for (const auto& c : resolved.contacts) add(scincus::kind::kContact, c);
  for (const auto& s : resolved.sensors) add(scincus::kind::kSensor, s);
  return out;
}

bool declared(const std::vector<OutputDecl>& decls, OutputKind kind, const std::string& name,
              const std::string& instance) {
  for (const auto& d : decls)
    if (d.kind == kind && scincus::output_name_matches(d.name, name, instance)) return true;
  return false;
}

bool declared_anywhere(const std::vector<Instance>& instances, OutputKind kind, const std::string& name) {
  if (declared(scincus::kernel_output_decls(), kind, name, "")) return true;
  for (const auto& i : instances)
    if (i.info && declared(i.info->outputs, kind, name, i.name)) return true;
  return false;
}

void list_files(const std::string& root, const std::string& relative, std::vector<std::string>& out) {
  DIR* dir = opendir((root + "/" + relative).c_str());
  if (!dir) return;
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    const std::string rel = relative.empty() ? name : relative + "/" + name;
    struct stat st;
    if (stat((root + "/" + rel).c_str(), &st) == 0 && S_ISDIR(st.st_mode)) list_files(root, rel, out);
    else out.push_back(rel);
  }
  closedir(dir);
}

struct Case {
  std::string scene;
  std::vector<std::string> sets;
};

void expect_outputs_declared(const Case& c) {
  SCOPED_TRACE(c.scene);
  const std::string scene_path = scincus::test::source_path(c.scene);
  const auto instances = scene_instances(scene_path, c.sets);
  for (const auto& i : instances) ASSERT_NE(i.info, nullptr) << i.name;

  const std::string dir = scincus::test::make_temp_dir("outputs");
  std::string args = "--quiet run " + scene_path + " --threads 1 --out " + dir;
  for (const auto& s : c.sets) args += " --set " + s;
  const auto r = scincus::test::run_scincus(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const auto summary = nlohmann::json::parse(scincus::test::read_text(dir + "/summary.json"));
  for (const auto& [key, value] : summary.items())
    EXPECT_TRUE(declared_anywhere(instances, OutputKind::SummaryKey, key)) << "summary key '" << key << "' undeclared";

  std::vector<std::string> files;
  list_files(dir, "", files);
  for (const auto& f : files) {
    if (f.rfind("series/", 0) == 0 && f.size() > 11 && f.substr(f.size() - 4) == ".csv") {
      const std::string instance = f.substr(7, f.size() - 11);
      const Instance* owner = nullptr;
      for (const auto& i : instances)
        if (i.name == instance) owner = &i;
      ASSERT_NE(owner, nullptr) << f << ": no plugin of the scene is named " << instance;
      std::vector<std::string> columns;
      scincus::test::read_csv_columns(dir + "/" + f, &columns);
      for (const auto& col : columns)
        EXPECT_TRUE(declared(owner->info->outputs, OutputKind::SeriesColumn, col, owner->name))
            << f << ": column '" << col << "' undeclared by " << owner->info->name;
      for (const auto& d : owner->info->outputs) {
        if (d.kind != OutputKind::SeriesColumn) continue;
        bool found = false;
        for (const auto& col : columns) found = found || scincus::output_name_matches(d.name, col, owner->name);
        EXPECT_TRUE(found) << f << ": declared column '" << d.name << "' not written";
      }
      continue;
    }
    EXPECT_TRUE(declared_anywhere(instances, OutputKind::File, f)) << "file '" << f << "' undeclared";
  }
}

TEST(DeclaredOutputs, DeclarationsAreCompleteAndUnique) {
  for (const auto* p : scincus::default_registry().all()) {
    std::set<std::pair<int, std::string>> seen;
    for (const auto& d : p->outputs) {
      EXPECT_FALSE(d.doc.empty()) << p->name << ": " << d.name << " has no doc";
      EXPECT_TRUE(seen.insert({static_cast<int>(d.kind), d.name}).second) << p->name << ": " << d.name << " twice";
      EXPECT_FALSE(declared(scincus::kernel_output_decls(), d.kind, d.name, ""))
          << p->name << " declares the kernel's " << d.name;
    }
  }
}

TEST(DeclaredOutputs, PlaceholdersMatchIndicesAndTheInstance) {
  using scincus::output_name_matches;
  EXPECT_TRUE(output_name_matches("torque_N_m_<j>", "torque_N_m_12", ""));
  EXPECT_FALSE(output_name_matches("torque_N_m_<j>", "torque_N_m_", ""));
  EXPECT_FALSE(output_name_matches("torque_N_m_<j>", "torque_N_m_1x", ""));
  EXPECT_TRUE(output_name_matches("<instance>_file", "cam_file", "cam"));
  EXPECT_FALSE(output_name_matches("<instance>_file", "snapshots_file", "cam"));
  EXPECT_TRUE(output_name_matches("<instance>/frame_<j>.png", "cam/frame_00042.png", "cam"));
}

TEST(DeclaredOutputs, ParticleScenesWriteOnlyWhatTheyDeclare) {
  expect_outputs_declared({"scenes/collision_pair.yaml", {}});
  expect_outputs_declared({"scenes/impact_sphere.yaml",
                           {"bed_length_pd=16", "bed_width_pd=16", "fill_pd=8", "duration_s=0.004",
                            "contacts.dem.snapshot_interval_s=0.002", "contacts.dem.snapshot_format=both",
                            "contacts.dem.snapshot_final=true"}});
}

TEST(DeclaredOutputs, RobotScenesWriteOnlyWhatTheyDeclare) {
  expect_outputs_declared({"scenes/rod_drag_rft.yaml", {"travel_m=0.02"}});
  expect_outputs_declared({"scenes/subsurface_swim_rft.yaml", {"cycles=2", "frequency_hz=2"}});
  expect_outputs_declared({"scenes/rigid_floor_isotropic.yaml",
                           {"cycles=2", "frequency_hz=2", "sensors.camera.rate_hz=2", "sensors.camera.width=64",
                            "sensors.camera.height=48", "sensors.snapshots.rate_hz=5"}});
}

}  // namespace
