// Head and tail markers (the masts on the first and last segment, docs/model.md §5).
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

namespace scincus::sensors {

class Markers : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit Markers(const ParamSet& p) : clock_(p.real("rate_hz")) {}
  void setup(World& world) override {
    series_ = world.open_series(instance_name, {"t_s", "head_x_m", "head_y_m", "head_z_m", "tail_x_m",
                                                "tail_y_m", "tail_z_m"});
    sample(world);
  }
  void sample(World& world) override {
    if (!clock_.due(world.time_s())) return;
    const RobotInfo& robot = robot_info(world);
    if (robot.segments.empty()) return;
    // Masts stand at the free ends of the head and the tail, on the top face.
    const double half = 0.5 * robot.segment_length_m, top = 0.5 * robot.height_m;
    Vec3 head = world.body_pose(robot.segments.front()).to_world(Vec3(half, 0, top));
    Vec3 tail = world.body_pose(robot.segments.back()).to_world(Vec3(-half, 0, top));
    series_.append({world.time_s(), head.x(), head.y(), head.z(), tail.x(), tail.y(), tail.z()});
  }

  void save_state(StateWriter& out) const override { clock_.save_state(out); }
  void load_state(StateReader& in) override { clock_.load_state(in); }

 private:
  SampleClock clock_;
  Series series_;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(markers) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "markers", "1.0", "head and tail marker trajectories",
                  {real_param("rate_hz", 100.0, "Hz", "sampling rate (0: every step)").range(0, 1e7)},
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::Markers>(p);
                  }};
  info.outputs = {
      series_column("t_s", "s", "simulated time"),
      series_column("head_x_m", "m", "head marker x: the mast at the free end of the first segment, top face"),
      series_column("head_y_m", "m", "head marker y"),
      series_column("head_z_m", "m", "head marker z"),
      series_column("tail_x_m", "m", "tail marker x: the mast at the free end of the last segment, top face"),
      series_column("tail_y_m", "m", "tail marker y"),
      series_column("tail_z_m", "m", "tail marker z"),
  };
  registry.add(std::move(info));
}
