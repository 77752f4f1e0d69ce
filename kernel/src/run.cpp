// The run: plugins created from a resolved scene, the fixed-step loop, the
// outputs written as the run goes.
#include <omp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "checkpoint.h"
#include "scincus/error.h"
#include "scincus/files.h"
#include "scincus/scene.h"
#include "scincus/version.h"
#include "scincus/world.h"

namespace scincus {

namespace {
StepObserver g_observer;
std::atomic<int> g_stop_requests{0};

// Written then renamed, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw SimulationError("cannot write " + tmp + ": " + std::strerror(errno));
  size_t n = std::fwrite(text.data(), 1, text.size(), f);
  bool ok = n == text.size() && std::fflush(f) == 0;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw SimulationError("cannot write " + path + ": " + std::strerror(errno));
}

// The checkpoint interval a run was started with, kept beside its
// checkpoint (DIR/checkpoint_every_s) so that a resumed run keeps writing
// checkpoints as often unless told otherwise: a resumed run that is stopped
// again then loses no more than the first part would have. 0: none kept.
double kept_checkpoint_interval_s(const std::string& dir) {
  std::FILE* f = std::fopen((dir + "/checkpoint_every_s").c_str(), "r");
  if (!f) return 0.0;
  double every_s = 0.0;
  const bool read = std::fscanf(f, "%lf", &every_s) == 1;
  std::fclose(f);
  if (!read || !std::isfinite(every_s) || every_s <= 0)
    throw InputError(dir + "/checkpoint_every_s: not a positive number of seconds (damaged?)");
  return every_s;
}

WorldSettings settings_from(const ParamSet& w) {
  WorldSettings s;
  s.dt_s = w.real("dt_s");
  s.duration_s = w.real("duration_s");
  s.gravity_m_s2 = w.vec3("gravity_m_s2");
  s.solver_iterations = static_cast<int>(w.integer("solver_iterations"));
  s.domain_min_m = w.vec3("domain_min_m");
  s.domain_max_m = w.vec3("domain_max_m");
  return s;
}

// The run's progress: simulated time, percent, ETA and particle-steps/s, in
// place on a terminal and as a heartbeat line in a log (scincus/log.h). The
// ETA and the rate count from where this process started (a resumed run's
// checkpoint), not from t = 0.
class RunProgress {
 public:
  RunProgress(double duration_s, double start_t_s, long long start_particle_steps)
      : duration_s_(duration_s), start_t_s_(start_t_s), start_particle_steps_(start_particle_steps) {}
  void update(double t_s, long long particle_steps, bool final = false) {
    line_.update(
        [&] {
          const double wall_s = line_.elapsed_s();
          const double frac = duration_s_ > 0 ? t_s / duration_s_ : 1.0;
          const double done_s = t_s - start_t_s_, left_s = duration_s_ - t_s;
          const double eta_s = done_s > 0 ? wall_s * left_s / done_s : NAN;
          particle_steps -= start_particle_steps_;
          char text[192];
          int n = std::snprintf(text, sizeof text, "t = %.4g / %.4g s  %5.1f%%  ETA %s", t_s, duration_s_,
                                100 * frac, format_duration_s(eta_s).c_str());
          if (particle_steps > 0 && wall_s > 0 && n > 0 && n < static_cast<int>(sizeof text))
            std::snprintf(text + n, sizeof text - n, "  %.3g particle-steps/s", particle_steps / wall_s);
          return std::string(text);
        },
        final);
  }

 private:
  double duration_s_, start_t_s_;
  long long start_particle_steps_;
  ProgressLine line_{"scincus"};
};

struct PluginSlot {
  std::unique_ptr<PluginBase> plugin;
  std::string label;  // "contact plugin 'dem' (hertz...)"
};

std::string label_for(const char* kind, const ParamSet& set) {
  std::string instance = set.path;
  auto dot = instance.rfind('.');
  if (dot != std::string::npos) instance = instance.substr(dot + 1);
  std::string s = std::string(kind) + " plugin '" + instance + "'";
  if (set.type_name != instance) s += " (" + set.type_name + ")";
  return s;
}
}  // namespace

void set_step_observer(StepObserver observer) { g_observer = std::move(observer); }
void request_stop() { g_stop_requests.fetch_add(1); }
int stop_requests() { return g_stop_requests.load(); }

RunResult run_scene(const ResolvedScene& scene, const Registry& registry, const RunOptions& options) {
  auto wall_start = std::chrono::steady_clock::now();
  if (!options.output_dir.empty()) {
    make_directories(options.output_dir);
    make_directories(options.output_dir + "/series");
    if (!options.resume) write_file_atomically(options.output_dir + "/scene.resolved.yaml", scene.resolved_yaml);
  }
  double checkpoint_every_s = options.checkpoint_every_s;
  if (!options.output_dir.empty()) {
    if (options.resume && checkpoint_every_s <= 0) checkpoint_every_s = kept_checkpoint_interval_s(options.output_dir);
    if (checkpoint_every_s > 0) {
      char text[64];
      std::snprintf(text, sizeof text, "%.17g\n", checkpoint_every_s);
      write_file_atomically(options.output_dir + "/checkpoint_every_s", text);
    } else if (!options.resume) {
      // a fresh run without checkpoints in a folder an earlier run used: its
      // interval is not this run's (a resume would take it up)
      std::remove((options.output_dir + "/checkpoint_every_s").c_str());
    }
  }
  WorldSettings settings = settings_from(scene.world);
  World world(settings, options.output_dir);
  world.set_quiet(options.quiet);
  const std::string checkpoint_path = options.output_dir.empty() ? "" : options.output_dir + "/checkpoint.bin";
  std::string resume_payload;
  if (options.resume) {
    if (checkpoint_path.empty()) throw InputError("--resume needs the run's output directory");
    resume_payload = read_checkpoint_file(checkpoint_path);
    world.set_resuming(true);
  }
  if (options.threads > 0) world.set_threads(options.threads);
  world.set_scene_name(scene.name);
  Summary& summary = world.summary();
  summary.set("scincus_version", kVersionString);
  summary.set("scene", scene.name);
  summary.set("status", "running");
  summary.set("sim_time_s", 0.0);
  summary.set("steps", 0LL);
  summary.set("wall_s", 0.0);

  auto make = [&](const char* kind_name, const std::shared_ptr<ParamSet>& set) {
    PluginSlot slot;
    slot.label = label_for(kind_name, *set);
    slot.plugin = registry.create(kind_name, *set);
    auto dot = set->path.rfind('.');
    slot.plugin->instance_name = dot == std::string::npos ? set->path : set->path.substr(dot + 1);
    return slot;
  };
  std::vector<PluginSlot> robot, gait, contacts, sensors;
  if (scene.robot) robot.push_back(make(kind::kRobot, scene.robot));
  if (scene.gait) gait.push_back(make(kind::kGait, scene.gait));
  for (const auto& c : scene.contacts) contacts.push_back(make(kind::kContact, c));
  for (const auto& s : scene.sensors) sensors.push_back(make(kind::kSensor, s));
  std::vector<PluginSlot*> all;
  for (auto* group : {&robot, &gait, &contacts, &sensors})
    for (auto& slot : *group) all.push_back(&slot);

  // DIR/status holds the summary's status alone ("ok", "failed",
  // "interrupted"; "running" until the end): what a batch script reads.
  auto write_summary = [&] {
    if (options.output_dir.empty()) return;
    write_file_atomically(options.output_dir + "/summary.json", summary.to_json());
    if (const auto* status_entry = summary.find("status"))
      if (const auto* text = std::get_if<std::string>(status_entry))
        write_file_atomically(options.output_dir + "/status", *text + "\n");
  };

  // Where the time goes, for users and bench/full_swim: setup (a bed's
  // preparation), then per phase of the steps (the clock read around each).
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  double setup_wall_s = 0, gait_wall_s = 0, contacts_wall_s = 0, multibody_wall_s = 0, sensors_wall_s = 0;
  const auto setup_start = Clock::now();

  // Setup errors are bad input (exit 2); nothing has run yet.
  for (auto* slot : all) {
    summary.set_writer(&slot->label);
    try {
      slot->plugin->setup(world);
    } catch (const InputError&) {
      throw;
    } catch (const RunInterrupted& e) {
      // Stopped before the first step: nothing to checkpoint, but the run
      // directory says what happened.
      summary.set_writer(nullptr);
      const std::string failure = slot->label + ": " + e.what();
      summary.set("status", "interrupted");
      summary.set("error", failure);
      summary.set("wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
      write_summary();
      throw SimulationError(failure);
    } catch (const std::exception& e) {
      throw InputError(slot->label + " could not set up: " + e.what());
    }
  }
  summary.set_writer(nullptr);
  // Set before a resumed run restores the plugins' keys, so the key keeps its place.
  long long particles = 0;
  for (auto& c : contacts) particles += dynamic_cast<ContactPlugin&>(*c.plugin).particle_count();
  if (particles > 0) summary.set("particles", particles);
  setup_wall_s = seconds_since(setup_start);

  std::string not_checkpointable;
  for (auto* slot : all)
    if (!slot->plugin->supports_checkpoint()) not_checkpointable = slot->label;
  if (!not_checkpointable.empty() && (checkpoint_every_s > 0 || options.resume))
    throw InputError(not_checkpointable +
                     " does not support checkpoints (its plugin does not declare supports_checkpoint() with "
                     "save_state/load_state): run without --checkpoint-every / --resume");
  auto save_checkpoint = [&] {
    if (checkpoint_path.empty() || !not_checkpointable.empty()) return;
    StateWriter out;
    out.string(scene.resolved_yaml);
    world.save_state(out);
    out.value<std::uint64_t>(all.size());
    for (auto* slot : all) {
      StateWriter part;
      slot->plugin->save_state(part);
      out.string(slot->label);
      out.string(part.buffer());
    }
    write_checkpoint_file(checkpoint_path, out.buffer());
  };
  if (options.resume) {
    StateReader in(resume_payload.data(), resume_payload.size(), checkpoint_path);
    std::string yaml;
    in.string(yaml);
    if (yaml != scene.resolved_yaml)
      throw InputError(checkpoint_path + ": the checkpoint was written by another scene than " + scene.source_path);
    world.load_state(in);
    auto count = in.value<std::uint64_t>();
    if (count != all.size()) throw InputError(checkpoint_path + ": the checkpoint's plugins do not match the scene");
    for (auto* slot : all) {
      std::string label, blob;
      in.string(label);
      in.string(blob);
      if (label != slot->label)
        throw InputError(checkpoint_path + ": checkpoint holds " + label + " where the scene has " + slot->label);
      StateReader part(blob.data(), blob.size(), checkpoint_path + " (" + label + ")");
      summary.set_writer(&slot->label);
      slot->plugin->load_state(part);
      summary.set_writer(nullptr);
      if (!part.at_end()) throw InputError(checkpoint_path + ": " + label + " left part of its state unread");
    }
  }

  GaitPlugin* gait_plugin = gait.empty() ? nullptr : dynamic_cast<GaitPlugin*>(gait[0].plugin.get());
  std::vector<ContactPlugin*> contact_plugins;
  for (auto& c : contacts) contact_plugins.push_back(dynamic_cast<ContactPlugin*>(c.plugin.get()));
  std::vector<SensorPlugin*> sensor_plugins;
  for (auto& s : sensors) sensor_plugins.push_back(dynamic_cast<SensorPlugin*>(s.plugin.get()));

  for (size_t i = 0; i < contact_plugins.size(); ++i) {
    double limit = contact_plugins[i]->max_stable_dt_s(world);
    if (settings.dt_s > limit) {
      char msg[256];
      std::snprintf(msg, sizeof msg, "time step %.4g s is too coarse for %s: the largest safe step is %.4g s",
                    settings.dt_s, contacts[i].label.c_str(), limit);
      throw InputError(scene.world.location_of("dt_s"), "world.dt_s", msg);
    }
  }

  const long long steps = static_cast<long long>(std::llround(settings.duration_s / settings.dt_s));
  const long long first_step = world.step_index();  // a resumed run's throughput counts its own steps
  std::unique_ptr<RunProgress> progress;
  if (options.progress && !options.quiet)
    progress = std::make_unique<RunProgress>(settings.duration_s, world.time_s(), particles * first_step);
  const std::vector<JointHandle>& actuated = world.actuated_joints();
  std::vector<double> angles(actuated.size(), 0.0);
  std::string failure;
  const char* status = "ok";
  const PluginSlot* acting = nullptr;

  try {
    const long long checkpoint_every_steps =
        checkpoint_every_s > 0
            ? std::max(1LL, static_cast<long long>(std::llround(checkpoint_every_s / settings.dt_s)))
            : 0;
    for (long long step = world.step_index(); step < steps; ++step) {
      const bool stop_here = options.stop_at_s > 0 && world.time_s() >= options.stop_at_s - 0.5 * settings.dt_s;
      if (stop_requests() > 0 || stop_here) {
        status = "interrupted";
        save_checkpoint();
        failure = std::string(stop_here ? "stopped as asked" : "interrupted by a signal") + " at t = " +
                  std::to_string(world.time_s()) + " s";
        if (!checkpoint_path.empty() && not_checkpointable.empty())
          failure += "; checkpoint written: resume with `scincus run --resume " + options.output_dir + "`";
        else if (!not_checkpointable.empty())
          failure += "; no checkpoint (" + not_checkpointable + " does not support checkpoints)";
        break;
      }
      if (checkpoint_every_steps > 0 && step > 0 && step % checkpoint_every_steps == 0) save_checkpoint();
      auto phase_start = Clock::now();
      if (gait_plugin) {
        acting = &gait[0];
        summary.set_writer(&acting->label);
        angles.assign(actuated.size(), 0.0);
        gait_plugin->joint_angles_rad(world.time_s() + settings.dt_s, angles);
        for (size_t j = 0; j < actuated.size(); ++j) {
          if (!std::isfinite(angles[j]))
            throw SimulationError(gait[0].label + " returned a non-finite angle for joint " + std::to_string(j + 1));
          world.set_joint_target(actuated[j], angles[j]);
        }
      }
      gait_wall_s += seconds_since(phase_start);
      phase_start = Clock::now();
      for (size_t i = 0; i < contact_plugins.size(); ++i) {
        acting = &contacts[i];
        summary.set_writer(&acting->label);
        contact_plugins[i]->apply_forces(world);
        if (!world.pending_forces_finite())
          throw SimulationError(contacts[i].label + " applied a non-finite force or torque");
      }
      acting = nullptr;
      summary.set_writer(nullptr);
      contacts_wall_s += seconds_since(phase_start);
      phase_start = Clock::now();
      world.step_bodies();
      world.check_bodies();
      multibody_wall_s += seconds_since(phase_start);
      phase_start = Clock::now();
      for (size_t i = 0; i < sensor_plugins.size(); ++i) {
        acting = &sensors[i];
        summary.set_writer(&acting->label);
        sensor_plugins[i]->sample(world);
      }
      sensors_wall_s += seconds_since(phase_start);
      acting = nullptr;
      summary.set_writer(nullptr);
      if (progress) progress->update(world.time_s(), particles * world.step_index());
      if (g_observer) g_observer(world.time_s(), settings.duration_s);
    }
  } catch (const std::exception& e) {
    summary.set_writer(nullptr);
    status = "failed";
    char where[96];
    std::snprintf(where, sizeof where, " after step %lld (t = %.6g s)", world.step_index(), world.time_s());
    failure = std::string(acting ? acting->label + ": " : "") + e.what() + where;
  }
  if (progress) progress->update(world.time_s(), particles * world.step_index(), true);
  progress.reset();

  // Every plugin finishes, also after a failure, so what was computed is kept.
  for (auto* slot : all) {
    summary.set_writer(&slot->label);
    try {
      slot->plugin->finish(world);
    } catch (const std::exception& e) {
      if (failure.empty()) {
        status = "failed";
        failure = slot->label + " failed to finish: " + e.what();
      }
    }
  }
  summary.set_writer(nullptr);
  double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.set("status", status);
  summary.set("sim_time_s", world.time_s());
  summary.set("steps", world.step_index());
  summary.set("wall_s", wall_s);
  summary.set("setup_wall_s", setup_wall_s);
  summary.set("gait_wall_s", gait_wall_s);
  summary.set("contacts_wall_s", contacts_wall_s);
  summary.set("multibody_wall_s", multibody_wall_s);
  summary.set("sensors_wall_s", sensors_wall_s);
  if (particles > 0 && wall_s > 0)
    summary.set("particle_steps_per_s", static_cast<double>(particles) * (world.step_index() - first_step) / wall_s);
  if (!failure.empty()) summary.set("error", failure);
  write_summary();
  if (!failure.empty()) throw SimulationError(failure);

  RunResult result;
  result.summary = summary;
  result.output_dir = options.output_dir;
  return result;
}

}  // namespace scincus
