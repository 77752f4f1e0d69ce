// The swim summary of model.md §5: forward speed over whole cycles after the
// start-up cycle, the body wave's wavelength, wave speed, wave efficiency and
// body lengths per cycle.
#include <scincus/scincus.h>

#include <algorithm>
#include <cmath>

namespace scincus::sensors {

class SwimSummary : public SensorPlugin {
 public:
  explicit SwimSummary(const ParamSet& p) : clock_(p.real("rate_hz")) {}

  void setup(World& world) override {
    series_ = world.open_series(instance_name, {"t_s", "com_x_m", "com_y_m", "com_z_m", "wavelength_m",
                                                "A_over_lambda", "lift_N"});
    x0_ = robot_center_of_mass(world).x();
    sample(world);
  }

  void sample(World& world) override {
    if (!clock_.due(world.time_s())) return;
    const RobotInfo& robot = world.robot();
    if (robot.segments.empty()) return;
    Vec3 com = robot_center_of_mass(world);
    WaveShape shape = measure_wave_shape(robot_centerline(world), world.gait().wavelengths_on_body);
    double lift = 0.0;  // vertical force the contacts put on the body
    for (BodyHandle b : robot.segments) lift += world.body_applied_force(b).z();
    Sample s{world.time_s(), com.x(), shape.wavelength_m, lift};
    samples_.push_back(s);
    series_.append({s.t_s, com.x(), com.y(), com.z(), shape.wavelength_m, shape.A_over_lambda(), lift});
  }

  void finish(World& world) override {
    Summary& out = world.summary();
    const RobotInfo& robot = world.robot();
    if (samples_.empty() || robot.segments.empty()) return;
    out.set("net_displacement_body_lengths", (robot_center_of_mass(world).x() - x0_) / robot.length_m);
    const GaitInfo& gait = world.gait();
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
    if (window.cycles >= 1) {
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
    const double f = gait.frequency_hz;
    const double vw = f * lambda;
    out.set("measured_cycles", static_cast<long long>(window.cycles));
    out.set("forward_speed_m_s", vx);
    out.set("wavelength_m", lambda);
    out.set("wave_speed_m_s", vw);
    out.set("wave_efficiency", vx / vw);
    out.set("body_lengths_per_cycle", vx / (f * robot.length_m));
    out.set("mean_lift_N", lift);
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    out.vector(samples_);
    out.value(x0_);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    in.vector(samples_);
    in.value(x0_);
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

  SampleClock clock_;
  Series series_;
  std::vector<Sample> samples_;
  double x0_ = 0.0;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(swim_summary) {
  using namespace scincus;
  registry.add(PluginInfo{kind::kSensor, "swim_summary", "1.0",
                          "forward speed, wavelength, wave speed, wave efficiency, body lengths per cycle",
                          {real_param("rate_hz", 200.0, "Hz", "sampling rate (0: every step)").range(0, 1e7)},
                          [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                            return std::make_unique<sensors::SwimSummary>(p);
                          }});
}
