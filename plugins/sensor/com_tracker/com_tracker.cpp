// The robot's centre of mass against time: series/<name>.csv.
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>

namespace scincus::sensors {

class ComTracker : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit ComTracker(const ParamSet& p) : clock_(p.real("rate_hz")) {}
  void setup(World& world) override {
    series_ = world.open_series(instance_name, {"t_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s"});
    sample(world);  // the initial state
  }
  void sample(World& world) override {
    if (!clock_.due(world.time_s())) return;
    const RobotInfo& robot = robot_info(world);
    Vec3 com = robot_center_of_mass(world);
    Vec3 v = Vec3::Zero();
    double mass = 0;
    for (BodyHandle b : robot.segments) {
      double m = world.body_desc(b).mass_kg;
      v += m * world.body_linear_velocity(b);
      mass += m;
    }
    if (mass > 0) v /= mass;
    series_.append({world.time_s(), com.x(), com.y(), com.z(), v.x(), v.y(), v.z()});
  }

  void save_state(StateWriter& out) const override { clock_.save_state(out); }
  void load_state(StateReader& in) override { clock_.load_state(in); }

 private:
  SampleClock clock_;
  Series series_;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(com_tracker) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "com_tracker", "1.0", "robot centre of mass position and velocity",
                  {real_param("rate_hz", 100.0, "Hz", "sampling rate (0: every step)").range(0, 1e7)},
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::ComTracker>(p);
                  }};
  info.outputs = {
      series_column("t_s", "s", "simulated time (a row at t = 0, then every 1/rate_hz)"),
      series_column("x_m", "m", "robot's mass-weighted centre of mass x"),
      series_column("y_m", "m", "centre of mass y"),
      series_column("z_m", "m", "centre of mass z"),
      series_column("vx_m_s", "m/s", "centre of mass velocity x (mass-weighted over the segments)"),
      series_column("vy_m_s", "m/s", "centre of mass velocity y"),
      series_column("vz_m_s", "m/s", "centre of mass velocity z"),
  };
  registry.add(std::move(info));
}
