// The bed's force on each robot segment resolved in the segment's own frame,
// averaged over the measured cycles: what moves when the medium or the model
// changes (thrust along the body, resistance across it). Every step in the
// window is used (the forces are those the contact plugins applied in the
// step just taken).
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>

#include <cmath>

namespace scincus::sensors {

class SegmentForces : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit SegmentForces(const ParamSet& p) : clock_(p.real("rate_hz")) {}

  void setup(World& world) override {
    const size_t n = robot_info(world).segments.size();
    std::vector<std::string> cols{"t_s"};
    for (size_t s = 1; s <= n; ++s) {
      cols.push_back("along_N_" + std::to_string(s));
      cols.push_back("across_N_" + std::to_string(s));
    }
    // the kinematics the forces go with: a drag law can be tried on them
    for (size_t s = 1; s <= n; ++s) {
      cols.push_back("v_along_m_s_" + std::to_string(s));
      cols.push_back("v_across_m_s_" + std::to_string(s));
      cols.push_back("yaw_rate_rad_s_" + std::to_string(s));
    }
    series_ = world.open_series(instance_name, cols);
    sum_along_.assign(n, 0.0);
    sum_abs_across_.assign(n, 0.0);
    sum_along_speed_.assign(n, 0.0);
    sum_across_speed_.assign(n, 0.0);
  }

  void sample(World& world) override {
    const RobotInfo& robot = robot_info(world);
    const double t = world.time_s();
    const CycleWindow window = measurement_window(gait_info(world), world.settings().duration_s, world.dt_s());
    const bool in_window = window.cycles > 0 && window.contains(t);
    const bool due = clock_.due(t);
    if (!in_window && !due) return;
    // t, then (along, across) per segment, then (v_along, v_across, yaw rate) per segment
    const size_t n = robot.segments.size();
    row_.assign(1 + 5 * n, 0.0);
    row_[0] = t;
    for (size_t s = 0; s < n; ++s) {
      const BodyHandle b = robot.segments[s];
      const Pose pose = world.body_pose(b);
      // the segment's axis points to the head (+x of the body frame)
      Vec3 axis = pose.to_world(Vec3(1, 0, 0)) - pose.position_m;
      axis.z() = 0;
      axis.normalize();
      const Vec3 side(-axis.y(), axis.x(), 0);
      const Vec3 f = world.body_applied_force(b), v = world.body_linear_velocity(b);
      const double along = f.dot(axis), across = f.dot(side);
      row_[1 + 2 * s] = along;
      row_[2 + 2 * s] = across;
      double* kinematics = &row_[1 + 2 * n + 3 * s];
      kinematics[0] = v.dot(axis);
      kinematics[1] = v.dot(side);
      kinematics[2] = world.body_angular_velocity(b).z();
      if (in_window) {
        sum_along_[s] += along;
        sum_abs_across_[s] += std::fabs(across);
        sum_along_speed_[s] += std::fabs(v.dot(axis));
        sum_across_speed_[s] += std::fabs(v.dot(side));
      }
    }
    if (in_window) ++count_;
    if (due) series_.append(row_);
  }

  void finish(World& world) override {
    if (count_ == 0) return;
    Summary& out = world.summary();
    std::vector<double> along, across, v_along, v_across;
    double total_along = 0, total_across = 0;
    for (size_t s = 0; s < sum_along_.size(); ++s) {
      along.push_back(sum_along_[s] / count_);
      across.push_back(sum_abs_across_[s] / count_);
      v_along.push_back(sum_along_speed_[s] / count_);
      v_across.push_back(sum_across_speed_[s] / count_);
      total_along += along.back();
      total_across += across.back();
    }
    out.set("segment_force_along_N", along);
    out.set("segment_force_across_abs_N", across);
    out.set("segment_speed_along_abs_m_s", v_along);
    out.set("segment_speed_across_abs_m_s", v_across);
    out.set("robot_force_along_N", total_along);
    out.set("robot_force_across_abs_N", total_across);
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    for (const auto* v : {&sum_along_, &sum_abs_across_, &sum_along_speed_, &sum_across_speed_}) out.vector(*v);
    out.value(count_);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    for (auto* v : {&sum_along_, &sum_abs_across_, &sum_along_speed_, &sum_across_speed_}) in.vector(*v);
    in.value(count_);
    if (sum_along_.size() != sum_abs_across_.size())
      throw InputError("segment_forces: checkpoint state has the wrong segment count");
  }

 private:
  SampleClock clock_;
  Series series_;
  std::vector<double> sum_along_, sum_abs_across_, sum_along_speed_, sum_across_speed_;
  std::vector<double> row_;  // one series row, kept between samples (no allocation per step)
  long long count_ = 0;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(segment_forces) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "segment_forces", "1.0",
                  "the bed's force on each segment along and across its axis, averaged over the measured cycles",
                  {real_param("rate_hz", 100.0, "Hz", "sampling rate of the series (0: every step)").range(0, 1e7)},
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::SegmentForces>(p);
                  }};
  info.outputs = {
      series_column("t_s", "s", "simulated time"),
      series_column("along_N_<j>", "N", "force on segment j (1: head) along its axis, positive toward the head"),
      series_column("across_N_<j>", "N", "force on segment j across its axis (positive to its left)"),
      series_column("v_along_m_s_<j>", "m/s", "velocity of segment j's centre along its axis (toward the head)"),
      series_column("v_across_m_s_<j>", "m/s", "velocity of segment j's centre across its axis (to its left)"),
      series_column("yaw_rate_rad_s_<j>", "rad/s", "segment j's angular velocity about the vertical"),
      summary_key("segment_force_along_N", "N",
                  "per segment, head first: mean force along the axis over the measured cycles (thrust > 0)"),
      summary_key("segment_force_across_abs_N", "N", "per segment, head first: mean magnitude of the force across it"),
      summary_key("segment_speed_along_abs_m_s", "m/s",
                  "per segment, head first: mean speed of its centre along its axis"),
      summary_key("segment_speed_across_abs_m_s", "m/s",
                  "per segment, head first: mean speed of its centre across its axis"),
      summary_key("robot_force_along_N", "N", "sum over the segments of segment_force_along_N"),
      summary_key("robot_force_across_abs_N", "N", "sum over the segments of segment_force_across_abs_N"),
  };
  registry.add(std::move(info));
}
