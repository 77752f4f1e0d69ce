// The drag on a body moved through a medium (the rod of robot/rod): the force
// the contact plugins put on it, resolved along and across its velocity and
// along and across its own axis, averaged over a steady window.
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include <cmath>

#include "scincus/dem/types.h"

namespace scincus::sensors {

class DragForce : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit DragForce(const ParamSet& p) : p_(p), clock_(p.real("rate_hz")) {}

  void setup(World& world) override {
    const std::string& name = p_.string("body");
    if (name.empty()) {
      if (robot_info(world).segments.empty()) throw p_.error("body", "no robot in the scene: name the body");
      body_ = robot_info(world).segments[0];
    } else {
      body_ = world.find_body(name);
      if (!body_.valid()) throw p_.error("body", "no body named '" + name + "'");
    }
    const Shape& s = world.body_desc(body_).shape;
    length_m_ = p_.real("length_m");
    if (!(length_m_ > 0)) {
      // The RFT length of a lone body: the straight part plus both end caps.
      if (s.kind == ShapeKind::SegmentPrism) length_m_ = s.length_m + s.width_m;
      else if (s.kind == ShapeKind::Box) length_m_ = 2 * s.half_extents_m.x();
      else length_m_ = 2 * s.radius_m;
    }
    // A segment prism's straight part alone: the drag per unit length without
    // the end caps (from the DEM bed's split of the force, where present).
    loads_ = world.find_service<dem::BodyLoadsView>();
    straight_m_ = s.kind == ShapeKind::SegmentPrism ? s.length_m : 0.0;
    cap_m_ = s.kind == ShapeKind::SegmentPrism ? 0.5 * s.width_m : 0.0;
    const double duration = world.settings().duration_s;
    from_s_ = p_.real("average_from_s");
    if (from_s_ < 0) from_s_ = 0.5 * duration;
    if (from_s_ >= duration)
      throw p_.error("average_from_s", "the averaging window starts after the end of the run (" +
                                           std::to_string(duration) + " s)");
    series_ = world.open_series(instance_name, {"t_s", "drag_along_N", "drag_across_N", "lift_N", "f_par_N_m",
                                                "f_perp_N_m", "psi_deg", "x_m"});
  }

  void sample(World& world) override {
    if (!clock_.due(world.time_s())) return;
    // The forces of the step just taken (sensors run after the step).
    const Vec3 f = world.body_applied_force(body_);
    const Vec3 v = world.body_linear_velocity(body_);
    const Pose pose = world.body_pose(body_);
    Eigen::Vector2d vh(v.x(), v.y());
    const double speed = vh.norm();
    if (!(speed > 0) || world.step_index() == 0) return;
    const Eigen::Vector2d u = vh / speed, across(-u.y(), u.x());
    const Vec3 ax3 = pose.orientation * Vec3::UnitX();
    Eigen::Vector2d t(ax3.x(), ax3.y());
    t.normalize();
    const Eigen::Vector2d n(-t.y(), t.x());
    const Eigen::Vector2d f2(f.x(), f.y());
    // Drag along the velocity, positive when it opposes the motion; the
    // force across the velocity, positive toward z x v.
    const double along = -f2.dot(u), side = f2.dot(across);
    // In the rod's frame: the components opposing the velocity's components
    // along and across the axis (what the RFT law's F_par, F_perp are).
    const double vt = vh.dot(t), vn = vh.dot(n);
    const double par = -f2.dot(t) * (vt >= 0 ? 1.0 : -1.0) / length_m_;
    const double perp = -f2.dot(n) * (vn >= 0 ? 1.0 : -1.0) / length_m_;
    const double psi = std::atan2(std::abs(vn), std::abs(vt)) * 180.0 / kPi;
    series_.append({world.time_s(), along, side, f.z(), par, perp, psi, pose.position_m.x()});
    if (world.time_s() >= from_s_ - 1e-12) {
      n_ += 1;
      sum_[0] += along; sum_[1] += side; sum_[2] += f.z(); sum_[3] += par; sum_[4] += perp;
      sq_[0] += along * along; sq_[1] += side * side; sq_[3] += par * par; sq_[4] += perp * perp;
      psi_ = psi;
      if (const dem::BodyLoad* end = has_ends() ? loads_->find(body_) : nullptr) {
        const dem::BodyLoad& l = *end;
        const Eigen::Vector2d fs(f.x() - l.end_force[0], f.y() - l.end_force[1]);
        sum_ends_[0] += -fs.dot(t) * (vt >= 0 ? 1.0 : -1.0) / straight_m_;
        sum_ends_[1] += -fs.dot(n) * (vn >= 0 ? 1.0 : -1.0) / straight_m_;
        // Each cap per unit of its length (w/2); the front one (+x) leads
        // when the body moves toward +x along its axis.
        const Eigen::Vector2d front(l.front_end_force[0], l.front_end_force[1]);
        const Eigen::Vector2d back = Eigen::Vector2d(l.end_force[0], l.end_force[1]) - front;
        const Eigen::Vector2d& leading = vt >= 0 ? front : back;
        const Eigen::Vector2d& trailing = vt >= 0 ? back : front;
        const double sign_t = vt >= 0 ? 1.0 : -1.0, sign_n = vn >= 0 ? 1.0 : -1.0;
        sum_caps_[0] += -leading.dot(t) * sign_t / cap_m_;
        sum_caps_[1] += -trailing.dot(t) * sign_t / cap_m_;
        sum_caps_[2] += -0.5 * (front + back).dot(n) * sign_n / cap_m_;
      }
    }
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    out.value(n_);
    out.value(psi_);
    for (int k = 0; k < 5; ++k) { out.value(sum_[k]); out.value(sq_[k]); }
    out.value(sum_ends_[0]);
    out.value(sum_ends_[1]);
    for (double c : sum_caps_) out.value(c);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    in.value(n_);
    in.value(psi_);
    for (int k = 0; k < 5; ++k) { in.value(sum_[k]); in.value(sq_[k]); }
    in.value(sum_ends_[0]);
    in.value(sum_ends_[1]);
    for (double& c : sum_caps_) in.value(c);
  }

  void finish(World& world) override {
    Summary& s = world.summary();
    s.set("drag_samples", static_cast<long long>(n_));
    s.set("drag_window_s", world.time_s() - from_s_);
    s.set("drag_length_m", length_m_);
    if (n_ == 0) {
      s.set("drag_note", "no sample in the averaging window");
      return;
    }
    auto mean = [&](int k) { return sum_[k] / n_; };
    auto sd = [&](int k) { return std::sqrt(std::max(0.0, sq_[k] / n_ - mean(k) * mean(k))); };
    s.set("drag_psi_deg", psi_);
    s.set("drag_along_N", mean(0));
    s.set("drag_across_N", mean(1));
    s.set("drag_lift_N", mean(2));
    s.set("drag_par_N_m", mean(3));
    s.set("drag_perp_N_m", mean(4));
    if (has_ends()) {
      s.set("drag_straight_length_m", straight_m_);
      s.set("drag_par_straight_N_m", sum_ends_[0] / n_);
      s.set("drag_perp_straight_N_m", sum_ends_[1] / n_);
      s.set("drag_cap_length_m", cap_m_);
      s.set("drag_par_leading_cap_N_m", sum_caps_[0] / n_);
      s.set("drag_par_trailing_cap_N_m", sum_caps_[1] / n_);
      s.set("drag_perp_cap_N_m", sum_caps_[2] / n_);
    }
    // Fluctuations (standard deviation of the samples, not of the mean).
    s.set("drag_along_sd_N", sd(0));
    s.set("drag_across_sd_N", sd(1));
    s.set("drag_par_sd_N_m", sd(3));
    s.set("drag_perp_sd_N_m", sd(4));
  }

 private:
  ParamSet p_;
  SampleClock clock_;
  Series series_;
  BodyHandle body_;
  double length_m_ = 0.0, from_s_ = 0.0, psi_ = 0.0;
  long long n_ = 0;
  double sum_[5] = {0, 0, 0, 0, 0}, sq_[5] = {0, 0, 0, 0, 0};
  const dem::BodyLoadsView* loads_ = nullptr;
  double straight_m_ = 0.0;
  double sum_ends_[2] = {0, 0};  // par, perp of the straight part (N/m)
  double cap_m_ = 0.0;           // one end cap's RFT length, w/2
  double sum_caps_[3] = {0, 0, 0};  // par of the leading and the trailing cap, perp of either (N/m of one cap)
  bool has_ends() const { return loads_ && straight_m_ > 0 && cap_m_ > 0; }
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(drag_force) {
  using namespace scincus;
  PluginInfo info{
      kind::kSensor, "drag_force", "1.0",
      "drag on a dragged body (robot/rod): along/across its velocity and its axis, averaged over a steady window",
      {
          string_param("body", "", "body to measure (empty: the robot's first segment, i.e. the rod)"),
          real_param("average_from_s", -1.0, "s", "start of the averaging window (negative: half the run)"),
          real_param("length_m", 0.0, "m",
                     "length the per-unit-length forces refer to (0: the body's RFT length, straight part + width)")
              .at_least(0),
          real_param("rate_hz", 0.0, "Hz", "sampling rate (0: every step)").range(0, 1e7),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<sensors::DragForce>(p); }};
  info.outputs = {
      series_column("t_s", "s", "simulated time (from the first step on, while the body moves)"),
      series_column("drag_along_N", "N", "horizontal force along the velocity, positive opposing the motion"),
      series_column("drag_across_N", "N", "horizontal force across the velocity, positive toward z x v"),
      series_column("lift_N", "N", "vertical force"),
      series_column("f_par_N_m", "N/m", "force per unit length opposing the velocity's part along the axis"),
      series_column("f_perp_N_m", "N/m", "force per unit length opposing the velocity's part across the axis"),
      series_column("psi_deg", "deg", "angle between the velocity and the body's axis"),
      series_column("x_m", "m", "body's x position"),
      summary_key("drag_samples", "", "samples in the averaging window"),
      summary_key("drag_window_s", "s", "length of the averaging window (average_from_s to the end)"),
      summary_key("drag_length_m", "m", "length the per-unit-length forces refer to (default: the RFT length)"),
      summary_key("drag_note", "", "only when no sample fell in the averaging window: says so"),
      summary_key("drag_psi_deg", "deg", "angle between velocity and axis (the last sample's)"),
      summary_key("drag_along_N", "N", "mean drag along the velocity (positive: opposing the motion)"),
      summary_key("drag_across_N", "N", "mean force across the velocity (positive toward z x v)"),
      summary_key("drag_lift_N", "N", "mean vertical force"),
      summary_key("drag_par_N_m", "N/m", "mean F_par: force per unit length opposing the velocity along the axis"),
      summary_key("drag_perp_N_m", "N/m", "mean F_perp: force per unit length opposing the velocity across it"),
      summary_key("drag_straight_length_m", "m", "in a DEM bed, a segment prism: its straight length"),
      summary_key("drag_par_straight_N_m", "N/m",
                  "in a DEM bed, a segment prism: drag_par_N_m without the end caps, per straight length"),
      summary_key("drag_perp_straight_N_m", "N/m",
                  "in a DEM bed, a segment prism: drag_perp_N_m without the end caps, per straight length"),
      summary_key("drag_cap_length_m", "m", "in a DEM bed, a segment prism: one end cap's length, width/2"),
      summary_key("drag_par_leading_cap_N_m", "N/m",
                  "in a DEM bed, a segment prism: F_par on the cap that leads along the axis, per cap length"),
      summary_key("drag_par_trailing_cap_N_m", "N/m",
                  "in a DEM bed, a segment prism: F_par on the cap that trails, per cap length"),
      summary_key("drag_perp_cap_N_m", "N/m",
                  "in a DEM bed, a segment prism: F_perp on a cap (the mean of the two), per cap length"),
      summary_key("drag_along_sd_N", "N", "standard deviation of the drag_along_N samples (the fluctuation)"),
      summary_key("drag_across_sd_N", "N", "standard deviation of the drag_across_N samples"),
      summary_key("drag_par_sd_N_m", "N/m", "standard deviation of the F_par samples"),
      summary_key("drag_perp_sd_N_m", "N/m", "standard deviation of the F_perp samples"),
  };
  registry.add(std::move(info));
}
