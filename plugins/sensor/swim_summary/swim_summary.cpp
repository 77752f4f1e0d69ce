// The swim summary of docs/model.md §5: forward speed over whole cycles after the
// start-up cycle, the body wave's wavelength, wave speed, wave efficiency and
// body lengths per cycle; the same per measured cycle with their standard
// error (the spread a reader needs to compare two runs); and the robot's
// closest approach to the container's walls (a wall near the body changes
// the medium's response, so a result measured there is not the open bed's).
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace scincus::sensors {

class SwimSummary : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit SwimSummary(const ParamSet& p) : clock_(p.real("rate_hz")) {}

  void setup(World& world) override {
    series_ = world.open_series(instance_name, {"t_s", "com_x_m", "com_y_m", "com_z_m", "wavelength_m",
                                                "A_over_lambda", "lift_N", "A_over_lambda_excursion"});
    x0_ = robot_center_of_mass(world).x();
    walls_ = world.find_service<ContainerWalls>();
    sample(world);
  }

  void sample(World& world) override {
    const RobotInfo& robot = robot_info(world);
    if (robot.segments.empty()) return;
    if (walls_) track_clearance(world);
    if (!clock_.due(world.time_s())) return;
    Vec3 com = robot_center_of_mass(world);
    WaveShape shape = measure_wave_shape(robot_centerline(world), gait_info(world).wavelengths_on_body);
    double lift = 0.0;  // vertical force the contacts put on the body
    for (BodyHandle b : robot.segments) lift += world.body_applied_force(b).z();
    Sample s{world.time_s(), com.x(), shape.wavelength_m, lift};
    samples_.push_back(s);
    series_.append({s.t_s, com.x(), com.y(), com.z(), shape.wavelength_m, shape.A_over_lambda(), lift,
                    shape.A_over_lambda(AmplitudeMeasure::Excursion)});
  }

  void finish(World& world) override {
    Summary& out = world.summary();
    const RobotInfo& robot = robot_info(world);
    if (samples_.empty() || robot.segments.empty()) return;
    out.set("net_displacement_body_lengths", (robot_center_of_mass(world).x() - x0_) / robot.length_m);
    const GaitInfo& gait = gait_info(world);
    // A window ending after the last sample reads the body where the run stopped.
    const double t_end = world.time_s(), x_end = robot_center_of_mass(world).x();
    auto x_at_or_end = [&](double t) {
      const Sample& last = samples_.back();
      if (t <= last.t_s || !(t_end > last.t_s)) return x_at(t);
      const double w = std::min(1.0, (t - last.t_s) / (t_end - last.t_s));
      return last.x_m + w * (x_end - last.x_m);
    };
    CycleWindow window = measurement_window(gait, world.time_s(), world.dt_s());
    double vx = NAN, lambda = NAN, lift = NAN;
    std::vector<double> v_cycle, eta_cycle;
    const double f = gait.frequency_hz;
    if (window.cycles >= 1) {
      const double period = (window.end_s - window.start_s) / window.cycles;
      for (int k = 0; k < window.cycles; ++k) {
        const double a = window.start_s + k * period, b = a + period;
        const double v = (x_at_or_end(b) - x_at(a)) / period;
        double sum = 0;
        int n = 0;
        for (const auto& smp : samples_) {
          // A sample on a boundary belongs to both cycles, as it does to the window.
          if (smp.t_s < a - 1e-12 || smp.t_s > b + 1e-12) continue;
          sum += smp.wavelength_m;
          ++n;
        }
        v_cycle.push_back(v);
        eta_cycle.push_back(n > 0 ? v / (f * sum / n) : NAN);
      }
      vx = (x_at_or_end(window.end_s) - x_at(window.start_s)) / (window.end_s - window.start_s);
      double sum_l = 0, sum_f = 0;
      int n = 0;
      for (const auto& s : samples_) {
        if (!window.contains(s.t_s)) continue;
        sum_l += s.wavelength_m;
        sum_f += s.lift_N;
        ++n;
      }
      if (n > 0) {
        lambda = sum_l / n;
        lift = sum_f / n;
      }
    } else {
      out.set("swim_summary_note", "the run is shorter than the start-up cycle plus one whole cycle");
    }
    const double vw = f * lambda;
    out.set("measured_cycles", static_cast<long long>(window.cycles));
    out.set("forward_speed_m_s", vx);
    out.set("wavelength_m", lambda);
    out.set("wave_speed_m_s", vw);
    out.set("wave_efficiency", vx / vw);
    out.set("body_lengths_per_cycle", vx / (f * robot.length_m));
    out.set("mean_lift_N", lift);
    out.set("forward_speed_per_cycle_m_s", v_cycle);
    out.set("wave_efficiency_per_cycle", eta_cycle);
    out.set("forward_speed_se_m_s", mean_and_standard_error(v_cycle).se);
    out.set("wave_efficiency_se", mean_and_standard_error(eta_cycle).se);
    if (walls_) report_clearance(world, out);
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    out.vector(samples_);
    out.value(x0_);
    out.value(clearance_);
    out.value(clearance_t_s_);
    out.value<std::int32_t>(clearance_segment_);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    in.vector(samples_);
    in.value(x0_);
    in.value(clearance_);
    in.value(clearance_t_s_);
    clearance_segment_ = in.value<std::int32_t>();
  }

 private:
  struct Sample {
    double t_s, x_m, wavelength_m, lift_N;
  };
  // Linear interpolation of the centre of mass x at time t.
  double x_at(double t) const {
    if (t <= samples_.front().t_s) return samples_.front().x_m;
    for (size_t i = 1; i < samples_.size(); ++i) {
      if (samples_[i].t_s >= t) {
        const Sample &a = samples_[i - 1], &b = samples_[i];
        double w = (t - a.t_s) / (b.t_s - a.t_s);
        return a.x_m + w * (b.x_m - a.x_m);
      }
    }
    return samples_.back().x_m;
  }

  // Every step of the measured cycles (of the whole run when it has none):
  // the smallest gap between any segment, in its exact shape, and each wall.
  void track_clearance(const World& world) {
    CycleWindow window = measurement_window(gait_info(world), world.settings().duration_s, world.dt_s());
    if (window.cycles > 0 && !window.contains(world.time_s())) return;
    const RobotInfo& robot = robot_info(world);
    for (size_t i = 0; i < robot.segments.size(); ++i) {
      const BodyHandle b = robot.segments[i];
      const WallClearance w = wall_clearance(*walls_, world.body_desc(b).shape, world.body_pose(b));
      for (int k = 0; k < WallClearance::kWalls; ++k) {
        if (w.gap_m[k] < clearance_.gap_m[k]) {
          if (w.gap_m[k] < clearance_.min_m()) {
            clearance_t_s_ = world.time_s();
            clearance_segment_ = static_cast<std::int32_t>(i);
          }
          clearance_.gap_m[k] = w.gap_m[k];
        }
      }
    }
  }

  void report_clearance(const World& world, Summary& out) const {
    const double gap = clearance_.min_m(), pd = walls_->mean_diameter_m;
    if (!std::isfinite(gap)) return;  // no wall is on, or nothing was sampled
    std::vector<double> by_wall(clearance_.gap_m, clearance_.gap_m + WallClearance::kWalls);
    out.set("min_wall_clearance_m", gap);
    out.set("min_wall_clearance_pd", gap / pd);
    out.set("min_wall_clearance_wall", WallClearance::name(clearance_.closest()));
    out.set("min_wall_clearance_by_wall_m", by_wall);
    if (gap < kWarnPd * pd) {
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "the robot came within %.3g m (%.2g bead diameters) of the container's %s wall "
                    "(segment %d at t = %.4g s): under %g bead diameters the wall shapes the medium's response "
                    "(enlarge contacts.dem.container or move the robot)",
                    gap, gap / pd, WallClearance::name(clearance_.closest()), clearance_segment_ + 1, clearance_t_s_,
                    kWarnPd);
      world.log(World::LogLevel::Warning, "swim_summary", msg);
      out.add_warning(std::string("swim_summary: ") + msg);
    }
  }

  static constexpr double kWarnPd = 5.0;  // a wall closer than 5 bead diameters shapes the result: reported
  SampleClock clock_;
  Series series_;
  std::vector<Sample> samples_;
  double x0_ = 0.0;
  const ContainerWalls* walls_ = nullptr;  // the DEM bed's walls; null without a bed
  WallClearance clearance_;
  double clearance_t_s_ = NAN;
  std::int32_t clearance_segment_ = -1;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(swim_summary) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "swim_summary", "1.0",
                  "forward speed, wavelength, wave speed, wave efficiency, body lengths per cycle",
                  {real_param("rate_hz", 200.0, "Hz", "sampling rate (0: every step)").range(0, 1e7)},
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::SwimSummary>(p);
                  }};
  info.outputs = {
      series_column("t_s", "s", "simulated time"),
      series_column("com_x_m", "m", "robot's centre of mass x"),
      series_column("com_y_m", "m", "centre of mass y"),
      series_column("com_z_m", "m", "centre of mass z"),
      series_column("wavelength_m", "m", "body wave's wavelength: head-to-tail extent / wavelengths on the body"),
      series_column("A_over_lambda", "1", "least-squares sine's amplitude over the wavelength"),
      series_column("lift_N", "N", "vertical force the contacts put on the body"),
      series_column("A_over_lambda_excursion", "1", "half the body's lateral range across its axis, over lambda"),
      summary_key("net_displacement_body_lengths", "1", "centre-of-mass x travel over the whole run, in body lengths"),
      summary_key("swim_summary_note", "", "why the values are null: the run is shorter than start-up plus one cycle"),
      summary_key("measured_cycles", "", "whole cycles in the measurement window (0: the values are null)"),
      summary_key("forward_speed_m_s", "m/s", "centre-of-mass displacement along +x over the window / its duration"),
      summary_key("wavelength_m", "m", "the body wave's wavelength, averaged over the window"),
      summary_key("wave_speed_m_s", "m/s", "f * wavelength"),
      summary_key("wave_efficiency", "1", "forward speed / wave speed"),
      summary_key("body_lengths_per_cycle", "1", "forward speed / (f * body length)"),
      summary_key("mean_lift_N", "N", "mean vertical force the contact plugins put on the body"),
      summary_key("forward_speed_per_cycle_m_s", "m/s", "per measured cycle, in order: the speed over that cycle"),
      summary_key("wave_efficiency_per_cycle", "1",
                  "per measured cycle, in order: its speed / (f * its mean wavelength)"),
      summary_key("forward_speed_se_m_s", "m/s",
                  "standard error of the per-cycle speeds (null with fewer than 2 cycles)"),
      summary_key("wave_efficiency_se", "1", "standard error of the per-cycle wave efficiencies (null: < 2 cycles)"),
      summary_key("min_wall_clearance_m", "m",
                  "with a DEM bed: closest approach of any segment to any wall that is on"),
      summary_key("min_wall_clearance_pd", "1", "with a DEM bed: the same in mean bead diameters"),
      summary_key("min_wall_clearance_wall", "", "with a DEM bed: which wall (x_min, x_max, y_min, y_max, floor)"),
      summary_key("min_wall_clearance_by_wall_m", "m",
                  "with a DEM bed: closest approach to each wall, x_min, x_max, y_min, y_max, floor (null: off)"),
  };
  registry.add(std::move(info));
}
