// The `dem` contact plugin: a granular bed of spheres (docs/model.md §1-2).
// The particle loop itself is Engine<Law> (include/scincus/dem/engine.h),
// built by the pair-law plugin named by `law`; this file holds the scene
// side: container, bed preparation and cache, bodies, dt check, outputs.
#include <omp.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>
#include <sstream>

#include "scincus/dem/bed.h"
#include "scincus/dem/body_shell.h"
#include "scincus/dem/dem_contact.h"
#include "scincus/dem/engine.h"  // geometry helpers (detail::shape_distance)
#include "scincus/dem/types.h"
#include "scincus/interop/lammps_dump.h"
#include "scincus/interop/vtk_series.h"

namespace scincus::contact {

using dem::BedSpec;
using dem::BedView;
using dem::BodyState;
using dem::EngineBase;
using dem::EngineConfig;
using dem::LawPlugin;
using dem::ParticleArrays;
using dem::PrepReport;

namespace {

BodyState body_state(const World& world, BodyHandle h) {
  const BodyDesc& d = world.body_desc(h);
  BodyState b;
  switch (d.shape.kind) {
    case ShapeKind::Sphere: b.shape = 0; break;
    case ShapeKind::Box: b.shape = 1; break;
    case ShapeKind::SegmentPrism: b.shape = 2; break;
  }
  b.radius = d.shape.radius_m;
  for (int k = 0; k < 3; ++k) b.half[k] = d.shape.half_extents_m[k];
  b.length = d.shape.length_m;
  b.width = d.shape.width_m;
  b.height = d.shape.height_m;
  const Pose pose = world.body_pose(h);
  for (int k = 0; k < 3; ++k) b.pos[k] = pose.position_m[k];
  b.q[0] = pose.orientation.w(); b.q[1] = pose.orientation.x();
  b.q[2] = pose.orientation.y(); b.q[3] = pose.orientation.z();
  const Vec3 v = world.body_linear_velocity(h), w = world.body_angular_velocity(h);
  for (int k = 0; k < 3; ++k) { b.v[k] = v[k]; b.w[k] = w[k]; }
  return b;
}

}  // namespace

class Dem : public ContactPlugin {
 public:
  bool supports_checkpoint() const override { return hooks_.checkpoints; }
  Dem(const ParamSet& p, DemEngineHooks hooks) : p_(p), hooks_(std::move(hooks)) {}

  void setup(World& world) override {
    const ParamSet& lawset = p_.plugin("law");
    law_holder_ = default_registry().create("dem_law", lawset);
    law_ = static_cast<LawPlugin*>(law_holder_.get());
    if (law_->abi() != LawPlugin::kAbi)
      throw p_.error("law", "law plugin '" + lawset.type_name + "' was built for another DEM engine ABI");

    // --- container ---
    const std::vector<double>& diam = p_.reals("diameters_m");
    const std::vector<double>& frac = p_.reals("fractions");
    if (diam.empty()) throw p_.error("diameters_m", "needs at least one diameter");
    if (frac.size() != diam.size())
      throw p_.error("fractions", "needs one number fraction per diameter (" + std::to_string(diam.size()) + ")");
    double fs = 0, dm = 0;
    for (std::size_t k = 0; k < diam.size(); ++k) {
      if (!(diam[k] > 0)) throw p_.error("diameters_m", "diameters must be positive");
      if (frac[k] < 0) throw p_.error("fractions", "fractions must be >= 0");
      fs += frac[k];
      dm += frac[k] * diam[k];
    }
    if (!(fs > 0)) throw p_.error("fractions", "fractions must not all be zero");
    pd_m_ = dm / fs;
    const double unit = p_.choice("units") == "pd" ? pd_m_ : 1.0;
    const Vec3 size = p_.vec3("container") * unit;
    const Vec3 origin = p_.vec3("origin_m");
    if (!(size.x() > 0 && size.y() > 0)) throw p_.error("container", "length and width must be positive");
    dem::Container c;
    for (int k = 0; k < 3; ++k) c.lo[k] = origin[k];
    c.hi[0] = origin.x() + size.x();
    c.hi[1] = origin.y() + size.y();
    c.lid = size.z() > 0;
    c.hi[2] = origin.z() + (c.lid ? size.z() : 1e3);
    const std::string& walls = p_.choice("walls");
    c.floor = walls != "none";
    c.side_x = c.side_y = walls == "box";
    if (walls != "box") c.lid = false;
    fill_m_ = p_.real("fill_depth") * unit;

    EngineConfig cfg;
    cfg.container = c;
    cfg_container_ = c;
    for (int k = 0; k < 3; ++k) {
      walls_.lo_m[k] = c.lo[k];
      walls_.hi_m[k] = c.hi[k];
    }
    walls_.floor = c.floor;
    walls_.side_x = c.side_x;
    walls_.side_y = c.side_y;
    walls_.mean_diameter_m = pd_m_;
    world.offer_service(&walls_, instance_name);
    // Before the (long) bed preparation.
    check_bodies_inside_container(world);
    check_planned_clearance(world);
    cfg.density = p_.real("density_kg_m3");
    cfg.skin = p_.real("skin_m");
    cfg.threads = world.threads();
    cfg.max_speed = p_.real("max_particle_speed_m_s");
    cfg.wall_friction_body = p_.choice("wall_friction") == "body";
    cfg.slip_at_full_radius = p_.choice("slip_velocity") == "full_radius";
    substeps_ = static_cast<int>(p_.integer("substeps"));
    cfg.dt = world.dt_s() / substeps_;
    const Vec3 g = world.gravity_m_s2();
    for (int k = 0; k < 3; ++k) cfg.gravity[k] = g[k];
    engine_config_ = cfg;
    engine_ = hooks_.make_engine ? hooks_.make_engine(world, cfg, lawset) : law_->make_engine(cfg);
    if (!hooks_.engine_name.empty()) world.summary().set("dem_engine", hooks_.engine_name);

    // --- particles ---
    const auto& list = p_.records("particles");
    Summary& sum = world.summary();
    summary_ = &sum;
    if (!list.empty()) {
      ParticleArrays a;
      for (const auto& r : list) {
        const Vec3 x = r->vec3("position_m"), v = r->vec3("velocity_m_s"), w = r->vec3("angular_velocity_rad_s");
        a.push(x.x(), x.y(), x.z(), 0.5 * r->real("diameter_m"), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
      }
      engine_->set_particles(a);
      sum.set("bed", "explicit");
    } else {
      if (!(fill_m_ > 0)) throw p_.error("fill_depth", "a poured bed needs a positive fill depth");
      if (c.lid && fill_m_ > size.z()) throw p_.error("fill_depth", "the fill depth exceeds the container height");
      if (!(g.z() < 0)) throw p_.error("law", "a poured bed needs gravity along -z (world.gravity_m_s2)");
      prepare(world, c, diam, frac, -g.z());
      surface_z_ = rep_.surface_z;
      poured_ = true;
      report_bed(sum);
      if (!cache_path_.empty()) sum.set("bed_cache_file", cache_path_);
      // the levelling, seen in the particles themselves (not the configured fill height)
      double top = -std::numeric_limits<double>::infinity();
      for (const double z : engine_->particles().z) top = std::max(top, z);
      sum.set("bed_highest_centre_z_m", top);
    }
    engine_->set_dt(cfg.dt);
    engine_->set_gravity(cfg.gravity);
    // Small beds run on fewer threads: a parallel region costs more than
    // the work below a few thousand particles (results stay deterministic
    // for a given scene and thread setting).
    const long long per_thread = p_.integer("particles_per_thread");
    const int threads = static_cast<int>(std::max(1LL, std::min<long long>(cfg.threads, engine_->count() / per_thread)));
    engine_->set_threads(threads);
    sum.set("dem_threads", static_cast<long long>(threads));

    // --- bodies: the particles they displace at the start ---
    collect_bodies(world);
    if (p_.boolean("remove_overlapping") && !bodies_.empty()) {
      // auto: a robot with a gait relaxes in the bed before it moves (it can
      // grow meanwhile); an intruder or a dragged rod moves from the start
      const std::string& insertion = p_.choice("insertion");
      const bool grow = insertion == "grow" || (insertion == "auto" && gait_info(world).present);
      if (grow) start_growing_bodies(world);
      else remove_overlapping(world);
    }
    apply_inset(0.0);
    engine_->set_bodies(bodies_);
    // After the preparation, which always runs every particle.
    dem::SleepConfig sleep;
    sleep.speed_m_s = p_.real("sleep_speed_m_s");
    sleep.body_distance_m = p_.real("sleep_distance_pd") * pd_m_;
    sleep.checks = static_cast<int>(p_.integer("sleep_checks"));
    try {
      engine_->set_sleep(sleep);
    } catch (const InputError& e) {
      throw p_.error("sleep_speed_m_s", e.what());
    }
    // a resumed run computes it from the same starting bed, so its summary keeps the key's place
    if (poured_ && !bodies_.empty()) report_shell(world, "shell_packing_fraction_start", shell_start_);

    // "particles" is the kernel's (the sum of every contact plugin's particle_count()).
    sum.set("dem_law", engine_->law_description());
    sum.set("dem_mean_diameter_m", pd_m_);
    update_view();
    world.offer_service(&view_, instance_name);
    body_loads_.loads = &engine_->body_loads();
    body_loads_.handles = &handles_;
    world.offer_service(&body_loads_, instance_name);
    snapshot_every_ = p_.real("snapshot_interval_s");
    const std::string& format = p_.choice("snapshot_format");
    snapshot_vtk_ = format != "lammps_dump";
    snapshot_dump_ = format != "vtk";
    if (snapshot_every_ > 0 && !world.resuming()) write_snapshot(world);
    // Checked here, on the starting state, so that a resumed run (whose
    // particles move faster mid-run) passes the same check as its start.
    stable_dt_s_ = stable_dt_s(world);
    stats_at_start_ = engine_->stats();  // the bed preparation's rebuilds and time are not the run's
  }

  double max_stable_dt_s(const World&) const override { return stable_dt_s_; }

  void save_state(StateWriter& out) const override {
    engine_->save_state(out);
    out.value(stats_at_start_.rebuilds);
    out.value(next_snapshot_);
    out.value<std::int32_t>(snapshot_index_);
    // The bed as the run first had it (a resumed run loads it from the cache).
    out.value(rep_.from_cache);
    out.value(rep_.wall_s);
    out.value(rep_.settle_time_s);
    out.value(inset0_m_);
    out.value(shell_reported_);
    out.value(shell_start_);
    out.value(shell_relaxed_);
  }

  void load_state(StateReader& in) override {
    engine_->load_state(in);
    in.value(stats_at_start_.rebuilds);
    in.value(next_snapshot_);
    snapshot_index_ = in.value<std::int32_t>();
    rep_.from_cache = in.value<bool>();
    in.value(rep_.wall_s);
    in.value(rep_.settle_time_s);
    in.value(inset0_m_);
    in.value(shell_reported_);
    in.value(shell_start_);
    in.value(shell_relaxed_);
    if (poured_) report_bed(*summary_);
    if (std::isfinite(shell_start_)) summary_->set("shell_packing_fraction_start", shell_start_);
    if (std::isfinite(shell_relaxed_)) summary_->set("shell_packing_fraction_relaxed", shell_relaxed_);
    update_view();
  }

  double stable_dt_s(const World& world) const {
    // Shortest contact: the two smallest particles, head-on at the largest
    // expected relative speed (the scene's, or what the initial state holds).
    const BedView v = engine_->view();
    double rmin = std::numeric_limits<double>::infinity(), vmax = 0;
    for (int i = 0; i < v.count; ++i) {
      rmin = std::min(rmin, v.radius_at(i));
      vmax = std::max(vmax, std::sqrt(v.vx_at(i) * v.vx_at(i) + v.vy_at(i) * v.vy_at(i) + v.vz_at(i) * v.vz_at(i)));
    }
    if (v.count == 0) return 1e300;
    double speed = std::max(p_.real("expected_speed_m_s"), 2 * vmax);
    for (int b = 0; b < world.body_count(); ++b)
      speed = std::max(speed, world.body_linear_velocity(world.body(b)).norm());
    const double m = dem::sphere_mass(v.density, rmin);
    const double tc = engine_->contact_duration_s(0.5 * m, 0.5 * rmin, speed);
    return tc / p_.real("steps_per_contact") * substeps_;
  }

  void apply_forces(World& world) override {
    // the bed around the bodies once it has relaxed, as the gait starts
    if (poured_ && !bodies_.empty() && !shell_reported_ && gait_info(world).present &&
        world.time_s() >= gait_info(world).start_s - 0.5 * world.dt_s()) {
      report_shell(world, "shell_packing_fraction_relaxed", shell_relaxed_);
      shell_reported_ = true;
    }
    collect_bodies(world);
    apply_inset(world.time_s());
    engine_->set_bodies(bodies_);
    // The state at t, before this step moves it: particles and the World's
    // bodies are then at the same instant.
    if (snapshot_due(world)) write_snapshot(world);
    engine_->run(substeps_);
    const auto& loads = engine_->body_loads();
    for (std::size_t k = 0; k < loads.size(); ++k) {
      if (loads[k].contacts == 0) continue;
      const BodyHandle h = handles_[k];
      world.add_central_force(h, Vec3(loads[k].force[0], loads[k].force[1], loads[k].force[2]));
      world.add_torque(h, Vec3(loads[k].torque[0], loads[k].torque[1], loads[k].torque[2]));
    }
    if (!hooks_.view_on_demand || world.service_sought<dem::BedView>()) update_view();
  }

  long long particle_count() const override { return engine_ ? engine_->count() : 0; }

  void finish(World& world) override {
    if (!engine_) return;
    const dem::EngineStats st = engine_->stats();
    Summary& s = world.summary();
    s.set("dem_neighbor_rebuilds", st.rebuilds - stats_at_start_.rebuilds);
    s.set("dem_pair_forces_wall_s", st.pair_forces_wall_s - stats_at_start_.pair_forces_wall_s);
    s.set("dem_body_contacts_wall_s", st.body_contacts_wall_s - stats_at_start_.body_contacts_wall_s);
    s.set("dem_neighbor_rebuild_wall_s", st.neighbor_rebuild_wall_s - stats_at_start_.neighbor_rebuild_wall_s);
    s.set("dem_integration_wall_s", st.integration_wall_s - stats_at_start_.integration_wall_s);
    if (p_.real("sleep_speed_m_s") > 0) {
      s.set("dem_asleep_fraction_end", engine_->count() ? static_cast<double>(st.asleep) / engine_->count() : 0.0);
      s.set("dem_asleep_fraction_mean", st.asleep_fraction_mean);
    }
    s.set("dem_pairs_per_particle", engine_->count() ? static_cast<double>(st.pairs) / engine_->count() : 0.0);
    s.set("dem_bytes_per_particle", engine_->count() ? static_cast<double>(st.bytes) / engine_->count() : 0.0);
    s.set("dem_kinetic_energy_J", st.kinetic_J);
    // The end state: a periodic frame due now (no step follows to write it),
    // or the final one asked for.
    if (snapshot_due(world) || (p_.boolean("snapshot_final") && !(last_snapshot_time_s_ == world.time_s())))
      write_snapshot(world);
    if (snapshot_index_ > 0 && (vtk_series_ || dump_)) {
      std::string where;
      if (vtk_series_) where += " " + vtk_series_->particles_pvd() + " (particles, ParaView)";
      if (vtk_series_ && !handles_.empty()) where += ", " + vtk_series_->bodies_pvd() + " (bodies)";
      if (dump_) where += std::string(vtk_series_ ? "," : "") + " " + dump_path_ + " (LAMMPS dump, OVITO)";
      world.log(World::LogLevel::Info, instance_name,
                "snapshots: " + std::to_string(snapshot_index_) + " frames in" + where);
    }
  }

 private:
  void prepare(World& world, const dem::Container& c, const std::vector<double>& diam,
               const std::vector<double>& frac, double gmag) {
    // Another engine gets the bed that the law's own engine pours: the same
    // bed, and the same cache, whichever engine then steps it.
    std::unique_ptr<EngineBase> own_pour;
    EngineBase* pour = engine_.get();
    if (hooks_.make_engine) {
      own_pour = law_->make_engine(engine_config_);
      pour = own_pour.get();
    }
    BedSpec s;
    s.container = c;
    s.fill_depth = fill_m_;
    s.diameters = diam;
    s.fractions = frac;
    s.density = p_.real("density_kg_m3");
    s.gravity = gmag;
    s.seed = p_.integer("seed");
    s.prep_dt = p_.real("prep_dt_s");
    s.skin = p_.real("skin_m");
    s.settle_ke_ratio = p_.real("settle_ke_ratio");
    s.settle_min_s = p_.real("settle_min_s");
    s.settle_max_s = p_.real("settle_max_s");
    s.relax_s = p_.real("relax_s");
    s.law = pour->bed_law_description();
    s.threads = world.threads();
    const std::string key = dem::bed_key(s);
    const bool cache = p_.boolean("cache");
    std::string dir = p_.string("cache_dir");
    if (dir.empty()) dir = dem::default_cache_dir();
    cache_path_ = cache ? dir + "/" + dem::cache_file_name(key) : "";
    ParticleArrays parts;
    std::string why;
    // The bed is handed to the engine after the hooks: another engine's
    // set_particles may be collective over the run's processes.
    {
      if (hooks_.before_prepare) hooks_.before_prepare();
      struct AfterPrepare {  // also when the preparation throws: no process waits forever
        const std::function<void()>& f;
        ~AfterPrepare() { if (f) f(); }
      } after{hooks_.after_prepare};
      const std::string bed_file = p_.string("bed_file");
      if (!bed_file.empty()) {
        std::string file_key;
        if (!dem::load_bed(bed_file, key, parts, rep_, &why, dem::BedKeyMatch::AnyLaw, &file_key))
          throw p_.error("bed_file", bed_file + ": " + why);
        bed_file_law_ = dem::bed_key_law(file_key);
        cache_path_ = bed_file;
        world.log(World::LogLevel::Info, instance_name,
                  "bed loaded from " + bed_file + " (" + std::to_string(rep_.particles) + " particles" +
                      (bed_file_law_ == s.law ? ", poured under this run's law)"
                                              : ", poured under another law: " + bed_file_law_ + ")"));
      } else if (cache && dem::load_bed(cache_path_, key, parts, rep_, &why)) {
        world.log(World::LogLevel::Info, instance_name,
                  "bed loaded from cache " + cache_path_ + " (" + std::to_string(rep_.particles) + " particles)");
      } else {
        if (cache && why != "no such file")
          world.log(World::LogLevel::Warning, instance_name,
                    "cache file " + cache_path_ + " not used (" + why + "): preparing the bed again");
        else if (world.resuming())
          // The checkpoint holds the particles, but the run's start (its bed,
          // the bodies' placing in it) is rebuilt from the scene first.
          world.log(World::LogLevel::Info, instance_name,
                    "resuming without the run's bed in the cache (" + (cache ? cache_path_ : "cache: false") +
                        "): pouring it again before the checkpoint is loaded; point SCINCUS_CACHE_DIR (or the "
                        "scene's cache_dir) at the cache the run started with to skip this");
        try {
          rep_ = dem::prepare_bed(
              *pour, s, [&](const std::string& line) { world.log(World::LogLevel::Info, instance_name, line); },
              [&] { return world.stop_requested(); });
        } catch (const dem::BedPreparationStopped& e) {
          throw RunInterrupted(std::string(e.what()) + "; nothing was cached, the next run prepares it again");
        }
        if (cache) {
          try {
            make_directories(dir);
          } catch (const InputError&) {
            // an unwritable cache folder costs the next run a pour, not this run
          }
          if (!dem::save_bed(cache_path_, key, pour->particles(), rep_))
            world.log(World::LogLevel::Warning, instance_name, "could not write the bed cache " + cache_path_);
        }
        if (pour == engine_.get()) return;  // poured in place
        parts = pour->particles();
      }
    }
    engine_->set_particles(parts);
  }

  void report_bed(Summary& sum) const {
    const bool from_file = !p_.string("bed_file").empty();
    sum.set("bed", from_file ? "file" : rep_.from_cache ? "cache" : "poured");
    if (from_file) sum.set("bed_file_law", bed_file_law_);
    sum.set("packing_fraction", rep_.packing_fraction);
    sum.set("bed_surface_z_m", rep_.surface_z);
    sum.set("bed_prep_wall_s", rep_.wall_s);
    sum.set("bed_settle_time_s", rep_.settle_time_s);
    sum.set("bed_from_cache", rep_.from_cache);
  }

  void collect_bodies(const World& world) {
    const int n = world.body_count();
    bodies_.resize(n);
    handles_.resize(n);
    for (int b = 0; b < n; ++b) {
      handles_[b] = world.body(b);
      bodies_[b] = body_state(world, handles_[b]);
    }
  }

  // A body placed through a wall or the floor (a buried robot too close to
  // the container's edge) would be crushed by the wall contacts: refused.
  void check_bodies_inside_container(const World& world) const {
    const dem::Container& c = cfg_container_;
    for (int b = 0; b < world.body_count(); ++b) {
      const BodyDesc& d = world.body_desc(world.body(b));
      const Pose pose = world.body_pose(world.body(b));
      Vec3 half = Vec3::Zero();
      switch (d.shape.kind) {
        case ShapeKind::Sphere: half = Vec3::Constant(d.shape.radius_m); break;
        case ShapeKind::Box: half = d.shape.half_extents_m; break;
        case ShapeKind::SegmentPrism:
          half = Vec3(0.5 * (d.shape.length_m + d.shape.width_m), 0.5 * d.shape.width_m, 0.5 * d.shape.height_m);
          break;
      }
      // Axis-aligned bounds of the rotated box around the shape.
      const Eigen::Matrix3d r = pose.orientation.toRotationMatrix().cwiseAbs();
      const Vec3 ext = r * half, lo = pose.position_m - ext, hi = pose.position_m + ext;
      auto fail = [&](const char* axis, double a, double b_, double wall_lo, double wall_hi) {
        char msg[320];
        std::snprintf(msg, sizeof msg,
                      "body '%s' reaches outside the container: %s from %.4g to %.4g m, the container's walls are "
                      "at %.4g and %.4g m (move the robot or enlarge the container)",
                      d.name.c_str(), axis, a, b_, wall_lo, wall_hi);
        throw p_.error("container", msg);
      };
      if (c.side_x && (lo.x() < c.lo[0] || hi.x() > c.hi[0])) fail("x", lo.x(), hi.x(), c.lo[0], c.hi[0]);
      if (c.side_y && (lo.y() < c.lo[1] || hi.y() > c.hi[1])) fail("y", lo.y(), hi.y(), c.lo[1], c.hi[1]);
      if (c.floor && lo.z() < c.lo[2]) fail("z", lo.z(), hi.z(), c.lo[2], c.hi[2]);
    }
  }

  // A wall a few bead diameters from the body shapes the medium's
  // response, so a result measured there is not the open bed's. Checked on
  // the plan, before the bed is prepared (dem/README.md, "Wall clearance"):
  // a body starting within kRefusePd of a wall is refused; a planned motion
  // (a swimming robot's travel at no slip, a kinematic body's drag) that would
  // bring a body within kWarnPd of a side wall is a warning on stderr and in
  // the summary's "warnings". The floor is not where the planned motion goes
  // (its distance is the start's): it is warned at kFloorWarnPd, where the
  // swim summary's measured clearance would warn after the run (the study's
  // own buried robot and rod sit 7.99 of its PD above the floor). The swim
  // summary measures what the run really did.
  static constexpr double kRefusePd = 1.0, kWarnPd = 8.0, kFloorWarnPd = 5.0;

  void check_planned_clearance(World& world) const {
    const double pd = pd_m_;
    const std::string key = p_.path + ".container";
    auto gap_text = [&](double gap) {
      char b[64];
      std::snprintf(b, sizeof b, "%.3g m (%.3g bead diameters)", gap, gap / pd);
      return std::string(b);
    };
    for (int b = 0; b < world.body_count(); ++b) {
      const BodyDesc& d = world.body_desc(world.body(b));
      const WallClearance w = wall_clearance(walls_, d.shape, world.body_pose(world.body(b)));
      if (w.min_m() < kRefusePd * pd)
        throw p_.error("container", "body '" + d.name + "' starts " + gap_text(w.min_m()) + " from the container's " +
                                        WallClearance::name(w.closest()) + " wall, closer than " +
                                        std::to_string(static_cast<int>(kRefusePd)) +
                                        " bead diameter: move the robot or enlarge the container");
    }
    std::vector<std::string> warnings;
    // `moving`: what the planned motion is (side walls); `body`: who starts
    // where it starts (the floor).
    auto warn = [&](const std::string& moving, const std::string& body, const double gap[WallClearance::kWalls]) {
      for (int k = 0; k < WallClearance::kWalls; ++k) {
        const bool floor = k == WallClearance::kFloor;
        const double limit_pd = floor ? kFloorWarnPd : kWarnPd;
        if (!(gap[k] < limit_pd * pd)) continue;
        const std::string limit = std::to_string(static_cast<int>(limit_pd)) + " bead diameters";
        std::string text;
        if (floor)
          text = body + " starts " + gap_text(gap[k]) + " above the floor, under " + limit +
                 " (a deeper bed or a shallower body)";
        else
          text = moving + (gap[k] >= 0 ? " would come within " + gap_text(gap[k]) + " of the "
                                       : " would reach " + gap_text(-gap[k]) + " past the ") +
                 WallClearance::name(k) + " wall, under " + limit +
                 " (enlarge the container, move the body or plan a shorter run)";
        warnings.push_back(key + ": " + text);
      }
    };
    const double duration_s = world.settings().duration_s;
    char what[400];
    // Kinematic bodies move at their set velocity for the whole run (rod drag):
    // the path is straight, so its ends bound the clearance.
    for (int b = 0; b < world.body_count(); ++b) {
      const BodyHandle h = world.body(b);
      const BodyDesc& d = world.body_desc(h);
      const Vec3 v = world.body_linear_velocity(h);
      if (!d.kinematic || !(v.norm() > 0)) continue;
      Pose end = world.body_pose(h);
      end.position_m += v * duration_s;
      const WallClearance a = wall_clearance(walls_, d.shape, world.body_pose(h)),
                          z = wall_clearance(walls_, d.shape, end);
      double gap[WallClearance::kWalls];
      for (int k = 0; k < WallClearance::kWalls; ++k) gap[k] = std::min(a.gap_m[k], z.gap_m[k]);
      std::snprintf(what, sizeof what, "body '%s', dragged %.3g m (%.3g m/s for %.3g s),", d.name.c_str(),
                    v.norm() * duration_s, v.norm(), duration_s);
      warn(what, "body '" + d.name + "'", gap);
    }
    // A robot with a gait: its travel at no slip (eta = 1, the wave speed
    // f * lambda for the whole time the gait runs: an upper bound at full
    // amplitude) along its head's direction, inside the band its outline
    // sweeps across that direction (docs/model.md §4 shape, predict_swim_envelope).
    const RobotInfo& robot = robot_info(world);
    const GaitInfo& gait = gait_info(world);
    if (gait.present && gait.frequency_hz > 0 && !robot.segments.empty() &&
        !world.body_desc(robot.segments.front()).kinematic) {
      const SwimEnvelope env = predict_swim_envelope(gait, static_cast<int>(robot.segments.size()),
                                                     robot.segment_length_m, robot.width_m);
      const double swim_s = std::max(0.0, duration_s - gait.start_s);
      const double travel = gait.frequency_hz * env.wavelength_m * swim_s;
      const Pose head = world.body_pose(robot.segments.front()), tail = world.body_pose(robot.segments.back());
      Vec3 dir = robot.segments.size() > 1 ? Vec3(head.position_m - tail.position_m) : Vec3(head.orientation * Vec3::UnitX());
      dir.z() = 0;
      dir = dir.norm() > 0 ? Vec3(dir.normalized()) : Vec3(Vec3::UnitX());
      const Vec3 across(-dir.y(), dir.x(), 0), com = robot_center_of_mass(world);
      double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
      for (double along : {-env.behind_m, travel + env.ahead_m})
        for (double side : {-env.lateral_m, env.lateral_m}) {
          const Vec3 q = com + along * dir + side * across;
          for (int k = 0; k < 2; ++k) {
            lo[k] = std::min(lo[k], q[k]);
            hi[k] = std::max(hi[k], q[k]);
          }
        }
      double gap[WallClearance::kWalls] = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
      if (walls_.side_x) {
        gap[WallClearance::kXMin] = lo[0] - walls_.lo_m[0];
        gap[WallClearance::kXMax] = walls_.hi_m[0] - hi[0];
      }
      if (walls_.side_y) {
        gap[WallClearance::kYMin] = lo[1] - walls_.lo_m[1];
        gap[WallClearance::kYMax] = walls_.hi_m[1] - hi[1];
      }
      // The straight start reaches further back than the swimming shape; the
      // height is the start's (a fixed-depth robot keeps it; one free to
      // heave may sink, which the run's own clearance measures).
      for (BodyHandle b : robot.segments) {
        const WallClearance w = wall_clearance(walls_, world.body_desc(b).shape, world.body_pose(b));
        for (int k = 0; k < WallClearance::kWalls; ++k) gap[k] = std::min(gap[k], w.gap_m[k]);
      }
      std::snprintf(what, sizeof what,
                    "at no slip (an upper bound: the wave speed f * lambda = %.3g m/s, lambda %.3g m, for the "
                    "gait's %.3g s) the robot travels %.3g m, its outline %.3g m to either side of its line; it",
                    gait.frequency_hz * env.wavelength_m, env.wavelength_m, swim_s, travel, env.lateral_m);
      warn(what, "the robot", gap);
    }
    for (const std::string& w : warnings) {
      world.log(World::LogLevel::Warning, instance_name, w);
      world.summary().add_warning(w);
    }
  }

  // `insertion: grow`: only the particles whose centre lies inside a body
  // are removed (about what the body displaces: its volume times the bed's
  // packing fraction); the bodies start shrunk by the deepest overlap left
  // (their surfaces offset inward) and grow back to their size over grow_s,
  // pushing the bed aside, so no void shell is left around them.
  void start_growing_bodies(World& world) {
    grow_s_ = p_.real("grow_s");
    const GaitInfo& gait = gait_info(world);
    if (gait.present && gait.start_s < grow_s_ - 1e-12) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "the bodies grow to their size over %.4g s but the gait starts at %.4g s: shorten grow_s or "
                    "start the gait later (the scene's relax_s)",
                    grow_s_, gait.start_s);
      throw p_.error("grow_s", msg);
    }
    const double deepest = remove_particles_in_bodies(world, /*every_overlap=*/false);
    for (const BodyState& b : bodies_) {
      const double thinnest = b.shape == 0 ? b.radius
                              : b.shape == 1 ? std::min({b.half[0], b.half[1], b.half[2]})
                                             : 0.5 * std::min(b.width, b.height);
      if (deepest >= thinnest)
        throw p_.error("insertion", "a body is thinner than the particles it overlaps: it cannot grow among "
                                    "them (use insertion: remove)");
    }
    inset0_m_ = deepest;
    world.summary().set("dem_body_inset_start_m", inset0_m_);
  }

  // The bodies' inward surface offset at time t (linear growth).
  void apply_inset(double t_s) {
    const double inset = grow_s_ > 0 ? inset0_m_ * std::max(0.0, 1.0 - t_s / grow_s_) : 0.0;
    for (BodyState& b : bodies_) b.inset = inset;
  }

  static double body_distance(const BodyState& b, double x, double y, double z) {
    double m[9];
    dem::detail::quat_to_matrix(b.q, m);
    const double rel[3] = {x - b.pos[0], y - b.pos[1], z - b.pos[2]};
    const double pl[3] = {m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2], m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2],
                          m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2]};
    double n[3];
    return dem::detail::shape_distance(b, pl, n);
  }

  // Solid fraction of the bed in a shell one mean diameter thick around the
  // bodies (at their full size), beside the bed's own packing fraction.
  void report_shell(World& world, const char* key, double& value) {
    const ParticleArrays p = engine_->particles();
    long long points = 0;
    double solid = 0;
    for (BodyState b : bodies_) {
      b.inset = 0;
      const dem::ShellPacking s = dem::body_shell_packing(b, p, cfg_container_, surface_z_, pd_m_, pd_m_ / 8);
      if (s.points == 0) continue;
      points += s.points;
      solid += s.solid_fraction * s.points;
    }
    value = points > 0 ? solid / points : NAN;
    world.summary().set(key, value);
  }

  void remove_overlapping(World& world) { remove_particles_in_bodies(world, /*every_overlap=*/true); }

  // Removes every particle that overlaps a body (every_overlap) or whose
  // centre lies inside one; returns the deepest overlap among those kept.
  double remove_particles_in_bodies(World& world, bool every_overlap) {
    ParticleArrays a = engine_->particles(), kept;
    int removed = 0;
    double deepest = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      double dmin = std::numeric_limits<double>::infinity();
      for (const BodyState& b : bodies_) dmin = std::min(dmin, body_distance(b, a.x[i], a.y[i], a.z[i]));
      if (dmin < (every_overlap ? a.radius[i] : 0.0)) { ++removed; continue; }
      deepest = std::max(deepest, a.radius[i] - dmin);
      kept.push(a.x[i], a.y[i], a.z[i], a.radius[i], a.vx[i], a.vy[i], a.vz[i], a.wx[i], a.wy[i], a.wz[i]);
    }
    if (removed > 0) engine_->set_particles(kept);
    world.summary().set("dem_particles_removed_for_bodies", static_cast<long long>(removed));
    return deepest;
  }

  void update_view() {
    view_ = engine_->view();
    view_.surface_z = surface_z_;
    view_.packing_fraction = rep_.packing_fraction;
  }

  bool snapshot_due(const World& world) const {
    return snapshot_every_ > 0 && world.time_s() >= next_snapshot_ - 0.5 * world.dt_s();
  }

  // One frame of the state now: particles (with their contact forces and
  // counts, computed for it) and the World's bodies, as VTK files and/or a
  // LAMMPS dump frame (interop/README.md).
  void write_snapshot(World& world) {
    const double t = world.time_s();
    if (snapshot_every_ > 0)  // the next multiple of the interval (t is the step nearest to this one)
      next_snapshot_ = (std::floor(t / snapshot_every_ + 0.5) + 1) * snapshot_every_;
    last_snapshot_time_s_ = t;
    if (world.output_dir().empty()) return;
    try {
      open_snapshot_writers(world);
      const interop::ParticleFrame frame = particle_frame(t);
      if (vtk_series_) vtk_series_->write(frame, body_geometry(world));
      if (dump_) {
        interop::DumpBox box;
        const dem::Container& c = cfg_container_;
        const bool wall_lo[3] = {c.side_x, c.side_y, c.floor}, wall_hi[3] = {c.side_x, c.side_y, c.lid};
        for (int k = 0; k < 3; ++k) {
          box.lo[k] = c.lo[k];
          box.hi[k] = c.hi[k];
          box.wall_lo[k] = wall_lo[k];
          box.wall_hi[k] = wall_hi[k];
        }
        dump_->write(frame, &box);
      }
    } catch (const std::runtime_error& e) {
      throw SimulationError(std::string("dem: snapshot: ") + e.what());
    }
    ++snapshot_index_;
  }

  // On the first frame written: a resumed run keeps the frames its
  // checkpoint had (snapshot_index_ of them) and writes over what followed.
  void open_snapshot_writers(World& world) {
    if (snapshot_vtk_ && !vtk_series_) {
      const std::string pvd = world.output_path("vtk/" + instance_name + ".pvd");
      vtk_series_ = std::make_unique<interop::VtkSeriesWriter>(pvd.substr(0, pvd.rfind('/')), instance_name);
      vtk_series_->resume(snapshot_index_);
    }
    if (snapshot_dump_ && !dump_) {
      dump_path_ = world.output_path("dump/" + instance_name + ".lammpstrj");
      dump_ = std::make_unique<interop::LammpsDumpWriter>();
      dump_->open(dump_path_, snapshot_index_);
    }
  }

  // Particles in id order when the ids are 0..n-1 (frames then line up
  // particle by particle), else in memory order.
  interop::ParticleFrame particle_frame(double t) const {
    const BedView v = engine_->view();
    const dem::ParticleContacts c = engine_->particle_contacts();
    const int n = v.count;
    interop::ParticleFrame f;
    f.time_s = t;
    for (auto* a : {&f.x, &f.y, &f.z, &f.radius, &f.vx, &f.vy, &f.vz, &f.wx, &f.wy, &f.wz, &f.fx, &f.fy, &f.fz})
      a->resize(n);
    f.id.resize(n);
    f.contact_count.resize(n);
    std::vector<char> seen(n, 0);
    bool permutation = true;
    for (int i = 0; i < n && permutation; ++i) {
      const std::int32_t k = v.id[i];
      permutation = k >= 0 && k < n && !seen[k];
      if (permutation) seen[k] = 1;
    }
    for (int i = 0; i < n; ++i) {
      const int k = permutation ? v.id[i] : i;
      f.x[k] = v.x_at(i); f.y[k] = v.y_at(i); f.z[k] = v.z_at(i); f.radius[k] = v.radius_at(i);
      f.vx[k] = v.vx_at(i); f.vy[k] = v.vy_at(i); f.vz[k] = v.vz_at(i);
      f.wx[k] = v.wx_at(i); f.wy[k] = v.wy_at(i); f.wz[k] = v.wz_at(i);
      f.fx[k] = c.fx[i]; f.fy[k] = c.fy[i]; f.fz[k] = c.fz[i];
      f.id[k] = v.id[i];
      f.contact_count[k] = c.count[i];
    }
    return f;
  }

  static std::vector<interop::BodyGeometry> body_geometry(const World& world) {
    std::vector<interop::BodyGeometry> out;
    for (int b = 0; b < world.body_count(); ++b) {
      const BodyDesc& d = world.body_desc(world.body(b));
      const Pose pose = world.body_pose(world.body(b));
      interop::BodyGeometry g;
      g.name = d.name;
      g.shape = static_cast<interop::BodyShape>(static_cast<int>(d.shape.kind));
      g.radius_m = d.shape.radius_m;
      for (int k = 0; k < 3; ++k) {
        g.half_extents_m[k] = d.shape.half_extents_m[k];
        g.position_m[k] = pose.position_m[k];
      }
      g.length_m = d.shape.length_m;
      g.width_m = d.shape.width_m;
      g.height_m = d.shape.height_m;
      g.orientation_wxyz[0] = pose.orientation.w();
      g.orientation_wxyz[1] = pose.orientation.x();
      g.orientation_wxyz[2] = pose.orientation.y();
      g.orientation_wxyz[3] = pose.orientation.z();
      out.push_back(g);
    }
    return out;
  }

  ParamSet p_;
  DemEngineHooks hooks_;
  dem::EngineConfig engine_config_;
  std::unique_ptr<PluginBase> law_holder_;
  LawPlugin* law_ = nullptr;
  std::unique_ptr<EngineBase> engine_;
  PrepReport rep_;
  BedView view_;
  std::vector<BodyState> bodies_;
  dem::Container cfg_container_;
  ContainerWalls walls_;  // a World service (the swim summary's clearance)
  std::vector<BodyHandle> handles_;
  std::string cache_path_;
  std::string bed_file_law_;  // bed_file: the law its bed was poured under
  double pd_m_ = 0.00587, fill_m_ = 0, surface_z_ = NAN;
  int substeps_ = 1;
  bool poured_ = false;
  dem::BodyLoadsView body_loads_;
  // insertion: grow (inset0_m_: the bodies' inward offset at t = 0)
  double inset0_m_ = 0, grow_s_ = 0;
  bool shell_reported_ = false;
  double shell_start_ = NAN, shell_relaxed_ = NAN;
  Summary* summary_ = nullptr;
  double stable_dt_s_ = 0;
  dem::EngineStats stats_at_start_;  // at the end of setup: the bed preparation's share
  // snapshots (snapshot_index_: frames written, next_snapshot_: when the next is due)
  double snapshot_every_ = 0, next_snapshot_ = 0, last_snapshot_time_s_ = NAN;
  int snapshot_index_ = 0;
  bool snapshot_vtk_ = true, snapshot_dump_ = false;
  std::unique_ptr<interop::VtkSeriesWriter> vtk_series_;
  std::unique_ptr<interop::LammpsDumpWriter> dump_;
  std::string dump_path_;
};

std::unique_ptr<PluginBase> make_dem_contact(const ParamSet& p, DemEngineHooks hooks) {
  return std::make_unique<Dem>(p, std::move(hooks));
}

std::vector<ParamDecl> dem_param_decls() {
  std::vector<ParamDecl> particle = {
      vec3_param("position_m", Vec3::Zero(), "m", "centre"),
      vec3_param("velocity_m_s", Vec3::Zero(), "m/s", "initial velocity"),
      vec3_param("angular_velocity_rad_s", Vec3::Zero(), "rad/s", "initial angular velocity"),
      real_param("diameter_m", 0.00587, "m", "diameter").above(0),
  };
  return {
      plugin_param("law", "dem_law", "hertz_coulomb", "pair law (a plugin of kind dem_law)"),
      choice_param("units", "pd", {"pd", "m"}, "unit of `container` and `fill_depth`: mean particle diameters or m"),
      vec3_param("container", Vec3(188, 62, 0), "pd|m",
                 "container length (x), width (y), height (z; 0: open top) from origin_m"),
      real_param("fill_depth", 24, "pd|m", "poured bed: surface height above the floor after levelling").at_least(0),
      vec3_param("origin_m", Vec3::Zero(), "m", "corner of the container: x and y minimum, floor height"),
      choice_param("walls", "box", {"box", "floor", "none"},
                   "container walls: floor and four sides (+ lid if height > 0), floor only, none"),
      choice_param("wall_friction", "particle", {"particle", "body"},
                   "friction of the container walls: the law's mu_pp or mu_bp"),
      choice_param("slip_velocity", "contact_point", {"contact_point", "full_radius"},
                   "the rolling part of a particle-particle or particle-wall slip: the contact point's velocity "
                   "(levers r - delta/2, as the torque) or the full radii (r_i w_i + r_j w_j: LAMMPS's pair "
                   "granular and fix wall/gran)"),
      real_list_param("diameters_m", {0.00581, 0.00593}, "m", "particle diameters of the size mix"),
      real_list_param("fractions", {0.5, 0.5}, "1", "number fraction of each diameter"),
      real_param("density_kg_m3", 1060, "kg m^-3", "particle density").above(0),
      record_list_param("particles", particle,
                        "explicit particles (validation cases); when given, no bed is poured"),
      int_param("seed", 1, "seed of the pour (lattice jitter, size shuffle, velocities)"),
      real_param("prep_dt_s", 1e-5, "s", "time step of the bed preparation").above(0),
      real_param("settle_ke_ratio", 1e-4, "1",
                 "settled when the mean kinetic energy per particle < ratio * m g d").above(0),
      real_param("settle_min_s", 0.3, "s", "shortest settling time").at_least(0),
      real_param("settle_max_s", 3.0, "s", "longest settling time").above(0),
      real_param("relax_s", 0.02, "s", "relaxation after levelling").at_least(0),
      bool_param("cache", true, "reuse a prepared bed from the bed cache (keyed by everything that determines it)"),
      string_param("cache_dir", "", "bed cache folder (empty: $SCINCUS_CACHE_DIR/beds or ~/.cache/scincus/beds)").path(PathUse::Write),
      string_param("bed_file", "",
                   "start from this bed file (another run's summary `bed_cache_file`) instead of the cache or a pour: "
                   "it must hold a bed of this container, fill, beads and preparation, poured under any law (one bed "
                   "for two laws); empty: the cache or a pour")
          .path(PathUse::Read),
      real_param("skin_m", 4e-4, "m", "Verlet list skin").above(0),
      int_param("substeps", 1, "DEM steps per world step (bodies move kinematically within)").range(1, 100000),
      real_param("expected_speed_m_s", 0.5, "m/s",
                 "largest relative speed expected at a contact (time-step check)").above(0),
      real_param("steps_per_contact", 32, "1", "time-step check: steps per shortest contact duration").above(1),
      real_param("max_particle_speed_m_s", 20, "m/s", "a faster particle stops the run (impossible energy)").above(0),
      int_param("particles_per_thread", 4000,
                "fewest particles per OpenMP thread: smaller beds run on fewer threads than asked (a parallel "
                "region costs more than the work below a few thousand particles)")
          .range(1, 1e9),
      real_param("sleep_speed_m_s", 0, "m/s",
                 "sleeping particles (an approximation; 0: off): slower than this for sleep_checks rebuilds in "
                 "a row and far from every body, a particle is held at rest and costs no force or integration "
                 "until a body or a faster neighbour wakes it (README: Sleeping particles)")
          .at_least(0),
      real_param("sleep_distance_pd", 6, "1",
                 "sleeping: no particle sleeps within this many mean diameters of a body's bounding sphere")
          .at_least(0),
      int_param("sleep_checks", 4, "sleeping: consecutive slow neighbour rebuilds before a particle sleeps")
          .range(1, 255),
      bool_param("remove_overlapping", true, "remove particles that overlap a body at the start"),
      choice_param("insertion", "auto", {"auto", "grow", "remove"},
                   "how bodies enter the bed at the start: grow = remove the particles whose centre is inside a "
                   "body, then grow the bodies to their size over grow_s (no void around them); remove = remove "
                   "every particle overlapping a body (leaves a void shell up to one diameter thick); auto = grow "
                   "when the scene has a gait (a robot relaxing before it swims), else remove"),
      real_param("grow_s", 0.025, "s", "insertion: grow: time over which the bodies grow to their size (before "
                                       "the gait starts)").above(0),
      real_param("snapshot_interval_s", 0, "s",
                 "a snapshot of particles and bodies every interval (0: never): vtk/<name>.pvd (ParaView) and/or "
                 "dump/<name>.lammpstrj (OVITO), see snapshot_format")
          .at_least(0),
      bool_param("snapshot_final", false, "a snapshot of the end state too"),
      choice_param("snapshot_format", "vtk", {"vtk", "lammps_dump", "both"},
                   "snapshots as VTK (binary .vtp per frame, particles and bodies, with a .pvd collection each) "
                   "and/or a LAMMPS text dump (one file, a frame appended per snapshot)"),
  };
}

std::vector<OutputDecl> dem_output_decls() {
  // "particles" and "warnings" (the clearance warnings go there) are the kernel's.
  return {
      summary_key("bed", "", "where the particles came from: explicit, poured, cache or file (bed_file)"),
      summary_key("packing_fraction", "1",
                  "poured bed: packing fraction of the bulk (2 PD in from walls and floor, below the surface)"),
      summary_key("bed_surface_z_m", "m", "poured bed: height of the levelled surface"),
      summary_key("bed_prep_wall_s", "s", "poured bed: wall-clock time of the preparation (the original's if cached)"),
      summary_key("bed_settle_time_s", "s", "poured bed: simulated settling time"),
      summary_key("bed_from_cache", "", "poured bed: whether it was loaded from the bed cache"),
      summary_key("bed_cache_file", "", "poured bed with cache: true (or bed_file): path of the bed file"),
      summary_key("bed_file_law", "", "bed_file: the law the file's bed was poured under"),
      summary_key("bed_highest_centre_z_m", "m", "poured bed: the highest particle centre (the levelling, as run)"),
      summary_key("dem_threads", "", "OpenMP threads the engine runs on (fewer for a small bed)"),
      summary_key("dem_particles_removed_for_bodies", "",
                  "with bodies and remove_overlapping: particles removed where the bodies start"),
      summary_key("dem_body_inset_start_m", "m", "insertion grow: the bodies' inward surface offset at t = 0"),
      summary_key("shell_packing_fraction_start", "1",
                  "poured bed with bodies: solid fraction in a 1 PD shell around the bodies at the start"),
      summary_key("shell_packing_fraction_relaxed", "1",
                  "poured bed with bodies and a gait: the same when the gait starts (the relaxed bed)"),
      summary_key("dem_law", "", "the pair law and its parameters"),
      summary_key("dem_mean_diameter_m", "m", "mean particle diameter (PD) of the size mix"),
      summary_key("dem_neighbor_rebuilds", "", "neighbour list rebuilds during the run (not the bed preparation's)"),
      summary_key("dem_pairs_per_particle", "", "entries of the half neighbour list per particle, at the end"),
      summary_key("dem_bytes_per_particle", "", "heap the engine's arrays hold, in bytes, per particle"),
      summary_key("dem_kinetic_energy_J", "J", "translational + rotational kinetic energy of the particles at the end"),
      summary_key("dem_pair_forces_wall_s", "s", "wall time of the run's particle-particle and wall forces"),
      summary_key("dem_body_contacts_wall_s", "s", "wall time of the run's particle-body contacts"),
      summary_key("dem_neighbor_rebuild_wall_s", "s", "wall time of the run's neighbour list rebuilds (with the sort)"),
      summary_key("dem_integration_wall_s", "s", "wall time of the run's particle integration"),
      summary_key("dem_asleep_fraction_end", "1", "with sleep_speed_m_s > 0: share of the particles asleep at the end"),
      summary_key("dem_asleep_fraction_mean", "1", "with sleep_speed_m_s > 0: mean share asleep over the rebuilds"),
      output_file("vtk/<instance>.pvd", "snapshot_format vtk or both: ParaView collection of the particle frames"),
      output_file("vtk/<instance>_<j>.vtp", "snapshot_format vtk or both: particles of frame j (from 000000)"),
      output_file("vtk/<instance>_bodies.pvd", "snapshot_format vtk or both, with bodies: collection of body frames"),
      output_file("vtk/<instance>_bodies_<j>.vtp", "snapshot_format vtk or both, with bodies: body surfaces, frame j"),
      output_file("dump/<instance>.lammpstrj", "snapshot_format lammps_dump or both: LAMMPS text dump, every frame"),
  };
}

}  // namespace scincus::contact
