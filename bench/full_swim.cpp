// bench/full_swim: a fixed window of the full-size subsurface swim, timed by
// phase, and the projected time of the whole run.
//
//   full_swim [--scene FILE] [--start-s T] [--window-s W] [--threads N] [--work DIR]
//             [--set KEY=VALUE ...]
//
// The scene (default scenes/subsurface_swim.yaml: the study's bed, law and
// robot) runs once up to the window's start T (default: the first measured
// cycle, relax_s + 1 / frequency_hz) and leaves a checkpoint in DIR/start
// (default build/bench/full_swim_work/<scene>); later calls reuse it. Each call
// then resumes that checkpoint in DIR/window and runs W seconds (default 0.1)
// of simulated time, so the figures are those of a swimming robot in a
// relaxed bed, without the bed's preparation. Prints the window's throughput,
// each phase's share of its wall time (the kernel's phases: gait, contacts,
// multibody, sensors; inside the contacts the DEM engine's: pair forces, body
// contacts, neighbour rebuilds, integration), and the projected time of the
// scene's whole duration at the window's rate plus the bed's load from the
// cache; then one JSON line with the same figures.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scincus/error.h"
#include "scincus/registry.h"
#include "scincus/scene.h"

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string scene = "scenes/subsurface_swim.yaml";
  double start_s = NAN;
  double window_s = 0.1;
  int threads = 2;
  std::string work;
  std::vector<std::string> sets;
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "full_swim: %s\nusage: full_swim [--scene FILE] [--start-s T] [--window-s W] [--threads N] "
               "[--work DIR] [--set KEY=VALUE ...]\n",
               why);
  std::exit(2);
}

double positive_number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v > 0)) usage((option + " needs a positive number").c_str());
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) usage((k + " needs a value").c_str());
      return argv[++a];
    };
    if (k == "--scene") o.scene = value();
    else if (k == "--start-s") o.start_s = positive_number(k, value());
    else if (k == "--window-s") o.window_s = positive_number(k, value());
    else if (k == "--threads") o.threads = static_cast<int>(positive_number(k, value()));
    else if (k == "--work") o.work = value();
    else if (k == "--set") o.sets.push_back(value());
    else if (k == "-h" || k == "--help") usage("times a window of a swim");
    else usage(("unknown argument " + k).c_str());
  }
  if (o.work.empty()) o.work = "build/bench/full_swim_work/" + fs::path(o.scene).stem().string();
  return o;
}

scincus::ResolvedScene resolve(const Options& o, const scincus::Registry& registry) {
  scincus::Scene scene = scincus::Scene::load_file(o.scene);
  for (const auto& s : o.sets) scene.set_assignment(s);
  return scincus::resolve_scene(scene, registry);
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The start checkpoint belongs to this scene as resolved (any --set included).
bool start_is_usable(const fs::path& dir, const scincus::ResolvedScene& scene, double start_s) {
  if (!fs::exists(dir / "checkpoint.bin") || read_text(dir / "scene.resolved.yaml") != scene.resolved_yaml) return false;
  std::ifstream f(dir / "start_s");
  double t = NAN;
  return static_cast<bool>(f >> t) && std::fabs(t - start_s) < 1e-12;
}

// A run stopped at its stop_at_s ends "interrupted" (run_scene throws, as for
// any run that did not reach its end) and leaves its checkpoint.
void run_until(const scincus::ResolvedScene& scene, const scincus::Registry& registry,
               const scincus::RunOptions& options) {
  try {
    scincus::run_scene(scene, registry, options);
  } catch (const scincus::SimulationError& e) {
    const fs::path dir = options.output_dir;
    if (read_text(dir / "status") != "interrupted\n" || !fs::exists(dir / "checkpoint.bin")) throw;
  }
}

double number(const nlohmann::json& s, const char* key) {
  const auto it = s.find(key);
  return it != s.end() && it->is_number() ? it->get<double>() : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    scincus::Registry& registry = scincus::default_registry();
    const scincus::ResolvedScene scene = resolve(o, registry);
    double start_s = o.start_s;
    if (std::isnan(start_s)) {
      const auto relax = scene.params.find("relax_s"), f = scene.params.find("frequency_hz");
      if (relax == scene.params.end() || f == scene.params.end() || !(f->second > 0))
        usage("the scene has no relax_s and frequency_hz parameters: give --start-s");
      start_s = relax->second + 1.0 / f->second;
    }
    const double duration_s = scene.world.real("duration_s");
    if (start_s + o.window_s > duration_s + 1e-12) usage("the window ends after the scene's duration");

    const fs::path work = o.work, start_dir = work / "start", window_dir = work / "window";
    if (!start_is_usable(start_dir, scene, start_s)) {
      std::fprintf(stderr, "full_swim: running %s up to t = %g s once (checkpoint in %s)\n", o.scene.c_str(), start_s,
                   start_dir.c_str());
      fs::remove_all(start_dir);
      fs::create_directories(start_dir);
      scincus::RunOptions first;
      first.output_dir = start_dir.string();
      first.threads = o.threads;
      first.stop_at_s = start_s;
      first.progress = true;
      run_until(scene, registry, first);
      std::ofstream(start_dir / "start_s") << start_s << "\n";
    }
    fs::remove_all(window_dir);
    fs::copy(start_dir, window_dir, fs::copy_options::recursive);

    scincus::RunOptions window;
    window.output_dir = window_dir.string();
    window.threads = o.threads;
    window.resume = true;
    window.stop_at_s = start_s + o.window_s;
    window.progress = false;
    run_until(scene, registry, window);
    const nlohmann::json s = nlohmann::json::parse(read_text(window_dir / "summary.json"));
    // A resumed run counts rebuilds from the original start, as one run would.
    // The start's summary must be of the run stopped at the window's start
    // (a folder copied from a longer run holds that run's count: not known).
    const nlohmann::json start_summary = nlohmann::json::parse(read_text(start_dir / "summary.json"));
    const bool start_count_known = std::fabs(number(start_summary, "sim_time_s") - start_s) < 1e-9;
    const double rebuilds = start_count_known ? number(s, "dem_neighbor_rebuilds") -
                                                    number(start_summary, "dem_neighbor_rebuilds")
                                              : NAN;

    const double setup = number(s, "setup_wall_s");
    const double stepping = number(s, "gait_wall_s") + number(s, "contacts_wall_s") + number(s, "multibody_wall_s") +
                            number(s, "sensors_wall_s");
    const double sim_s = number(s, "sim_time_s") - start_s;
    const long long particles = static_cast<long long>(number(s, "particles"));
    const double dt = scene.world.real("dt_s");
    const double steps = std::round(sim_s / dt);
    const double rate = stepping > 0 ? particles * steps / stepping : 0;
    const double projected_s = setup + stepping / std::max(sim_s, 1e-300) * duration_s;
    struct Phase {
      const char* name;
      const char* key;
    };
    const Phase phases[] = {{"gait", "gait_wall_s"},
                            {"contacts (all)", "contacts_wall_s"},
                            {"  DEM pair forces", "dem_pair_forces_wall_s"},
                            {"  DEM body contacts", "dem_body_contacts_wall_s"},
                            {"  DEM neighbour rebuild", "dem_neighbor_rebuild_wall_s"},
                            {"  DEM integration", "dem_integration_wall_s"},
                            {"multibody (Bullet)", "multibody_wall_s"},
                            {"sensors", "sensors_wall_s"}};
    std::printf("%s: %lld particles, window %g s from t = %g s (%.0f steps), %d threads\n", o.scene.c_str(), particles,
                sim_s, start_s, steps, o.threads);
    if (start_count_known)
      std::printf("  stepping %.2f s wall: %.4g particle-steps/s; neighbour rebuilds %g (one per %.0f steps)\n",
                  stepping, rate, rebuilds, steps / std::max(1.0, rebuilds));
    else
      std::printf("  stepping %.2f s wall: %.4g particle-steps/s; neighbour rebuilds not known (%s/summary.json is "
                  "not of a run stopped at t = %g s)\n",
                  stepping, rate, start_dir.string().c_str(), start_s);
    double dem_sum = 0;
    for (const Phase& p : phases) {
      const double v = number(s, p.key);
      if (p.name[0] == ' ') dem_sum += v;
      std::printf("  %-24s %8.2f s  %5.1f%%\n", p.name, v, stepping > 0 ? 100 * v / stepping : 0.0);
    }
    const double dem_other = number(s, "contacts_wall_s") - dem_sum;
    std::printf("  %-24s %8.2f s  %5.1f%%\n", "  contacts, rest", dem_other, stepping > 0 ? 100 * dem_other / stepping : 0.0);
    std::printf("  bed from cache and setup %.1f s; projected whole run (%g s simulated): %.0f s = %.1f min\n", setup,
                duration_s, projected_s, projected_s / 60);
    std::printf("{\"scene\": \"%s\", \"particles\": %lld, \"threads\": %d, \"start_s\": %g, \"window_s\": %g, "
                "\"steps\": %.0f, \"stepping_wall_s\": %.6g, \"particle_steps_per_s\": %.6g, \"rebuilds\": %s",
                o.scene.c_str(), particles, o.threads, start_s, sim_s, steps, stepping, rate,
                start_count_known ? std::to_string(static_cast<long long>(rebuilds)).c_str() : "null");
    for (const Phase& p : phases) std::printf(", \"%s\": %.6g", p.key, number(s, p.key));
    std::printf(", \"setup_wall_s\": %.6g, \"projected_run_s\": %.6g}\n", setup, projected_s);
    return 0;
  } catch (const scincus::InputError& e) {
    std::fprintf(stderr, "full_swim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "full_swim: %s\n", e.what());
    return 1;
  }
}
