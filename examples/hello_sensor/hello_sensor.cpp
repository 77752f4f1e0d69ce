// A minimal third-party sensor: the robot's head height against time, and its
// largest value in the summary.
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include <algorithm>

namespace {

class HeadHeight : public scincus::SensorPlugin {
 public:
  explicit HeadHeight(const scincus::ParamSet& p) : clock_(p.real("rate_hz")) {}
  void setup(scincus::World& world) override { series_ = world.open_series(instance_name, {"t_s", "head_z_m"}); }
  void sample(scincus::World& world) override {
    const scincus::RobotInfo& robot = scincus::robot_info(world);
    if (robot.segments.empty() || !clock_.due(world.time_s())) return;
    double z = world.body_pose(robot.segments.front()).position_m.z();
    highest_m_ = std::max(highest_m_, z);
    series_.append({world.time_s(), z});
  }
  void finish(scincus::World& world) override { world.summary().set("highest_head_m", highest_m_); }

  // Checkpoints: a sensor with state says it supports them and saves all of
  // it, or a resumed run would forget the highest point reached before.
  bool supports_checkpoint() const override { return true; }
  void save_state(scincus::StateWriter& out) const override {
    clock_.save_state(out);
    out.value(highest_m_);
  }
  void load_state(scincus::StateReader& in) override {
    clock_.load_state(in);
    in.value(highest_m_);
  }

 private:
  scincus::SampleClock clock_;
  scincus::Series series_;
  double highest_m_ = -1e300;
};

}  // namespace

SCINCUS_PLUGIN_LIBRARY(hello_sensor) {
  using namespace scincus;
  registry.add(PluginInfo{kind::kSensor, "head_height", "0.1", "example: head height against time",
                          {real_param("rate_hz", 50.0, "Hz", "sampling rate").range(0, 1e6)},
                          [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<HeadHeight>(p); }});
}
