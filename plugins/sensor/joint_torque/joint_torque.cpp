// Joint angles, targets and motor torques against time, and their summary:
// per joint the torque's Fourier component at the gait frequency over the
// measured cycles (a least-squares fit of mean + sine + cosine on every step's
// torque, HarmonicFit in scincus/locomotion/swim.h) and the RMS of what that fit leaves
// (the ripple), the largest torque, and the tracking error. The amplitude is
// not the half-range: one-step spikes of the contact forces would set that.
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>

#include <algorithm>
#include <cmath>

namespace scincus::sensors {

class JointTorque : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit JointTorque(const ParamSet& p) : clock_(p.real("rate_hz")) {}

  void setup(World& world) override {
    const size_t n = robot_info(world).joints.size();
    std::vector<std::string> cols{"t_s"};
    for (size_t j = 1; j <= n; ++j) {
      cols.push_back("angle_rad_" + std::to_string(j));
      cols.push_back("target_rad_" + std::to_string(j));
      cols.push_back("torque_N_m_" + std::to_string(j));
    }
    series_ = world.open_series(instance_name, cols);
    t_min_.assign(n, INFINITY);
    t_max_.assign(n, -INFINITY);
    fits_.assign(n, HarmonicFit{});
  }

  void sample(World& world) override {
    const auto& joints = robot_info(world).joints;
    const double t = world.time_s();
    // Tracking error is accumulated every step, not only at the sampling rate.
    for (JointHandle j : joints) {
      double err = world.joint_angle_rad(j) - world.joint_target_rad(j);
      sum_sq_err_ += err * err;
      max_err_ = std::max(max_err_, std::fabs(err));
      ++err_count_;
    }
    CycleWindow window = measurement_window(gait_info(world), world.settings().duration_s, world.dt_s());
    bool in_window = window.cycles > 0 ? window.contains(t) : true;
    const double f = gait_info(world).present ? gait_info(world).frequency_hz : 0.0;
    if (in_window) {
      // The phase is counted from the window's start: small arguments for sin/cos.
      const double phase = 2 * kPi * f * (t - window.start_s);
      for (size_t j = 0; j < joints.size(); ++j) {
        double tau = world.joint_torque_N_m(joints[j]);
        t_min_[j] = std::min(t_min_[j], tau);
        t_max_[j] = std::max(t_max_[j], tau);
        if (f > 0) fits_[j].add(phase, tau);
      }
    }
    if (!clock_.due(t)) return;
    std::vector<double> row{t};
    for (JointHandle j : joints) {
      row.push_back(world.joint_angle_rad(j));
      row.push_back(world.joint_target_rad(j));
      row.push_back(world.joint_torque_N_m(j));
    }
    series_.append(row);
  }

  void finish(World& world) override {
    Summary& s = world.summary();
    std::vector<double> amplitude, ripple, mean, half_range;
    double max_abs = 0.0;
    for (size_t j = 0; j < t_min_.size(); ++j) {
      bool seen = std::isfinite(t_min_[j]);
      half_range.push_back(seen ? 0.5 * (t_max_[j] - t_min_[j]) : NAN);
      if (seen) max_abs = std::max({max_abs, std::fabs(t_min_[j]), std::fabs(t_max_[j])});
      const HarmonicFit::Result fit = fits_[j].solve();  // NaN without a gait frequency
      amplitude.push_back(fit.amplitude);
      ripple.push_back(fit.residual_rms);
      mean.push_back(fit.mean);
    }
    s.set("max_joint_torque_N_m", max_abs);
    s.set("joint_torque_amplitude_N_m", amplitude);
    s.set("joint_torque_ripple_N_m", ripple);
    s.set("joint_torque_mean_N_m", mean);
    s.set("joint_torque_half_range_N_m", half_range);
    if (err_count_ > 0) {
      s.set("joint_tracking_rms_deg", std::sqrt(sum_sq_err_ / err_count_) * 180.0 / kPi);
      s.set("joint_tracking_max_deg", max_err_ * 180.0 / kPi);
    }
  }

  void save_state(StateWriter& out) const override {
    clock_.save_state(out);
    out.vector(t_min_);
    out.vector(t_max_);
    out.vector(fits_);
    out.value(sum_sq_err_);
    out.value(max_err_);
    out.value(err_count_);
  }
  void load_state(StateReader& in) override {
    clock_.load_state(in);
    in.vector(t_min_);
    in.vector(t_max_);
    in.vector(fits_);
    if (fits_.size() != t_min_.size()) throw InputError("joint_torque: checkpoint state has the wrong joint count");
    in.value(sum_sq_err_);
    in.value(max_err_);
    in.value(err_count_);
  }

 private:
  SampleClock clock_;
  Series series_;
  std::vector<double> t_min_, t_max_;
  std::vector<HarmonicFit> fits_;  // one per joint, over the measurement window
  double sum_sq_err_ = 0.0, max_err_ = 0.0;
  long long err_count_ = 0;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(joint_torque) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "joint_torque", "1.0",
                  "joint angles, targets and motor torques; torque fundamental, ripple and tracking error",
                  {real_param("rate_hz", 100.0, "Hz", "sampling rate of the series (0: every step)").range(0, 1e7)},
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::JointTorque>(p);
                  }};
  info.outputs = {
      series_column("t_s", "s", "simulated time"),
      series_column("angle_rad_<j>", "rad", "angle of joint j (1: nearest the head)"),
      series_column("target_rad_<j>", "rad", "target angle of joint j (the gait's)"),
      series_column("torque_N_m_<j>", "N m", "motor torque of joint j on the tail-side segment about the joint axis"),
      summary_key("max_joint_torque_N_m", "N m", "largest |torque| of any joint in the measurement window, raw"),
      summary_key("joint_torque_amplitude_N_m", "N m",
                  "per joint, head to tail: torque's fitted Fourier amplitude at f (null without a gait)"),
      summary_key("joint_torque_ripple_N_m", "N m",
                  "per joint, head to tail: RMS of the torque minus fitted mean and fundamental"),
      summary_key("joint_torque_mean_N_m", "N m", "per joint, head to tail: the fitted mean torque"),
      summary_key("joint_torque_half_range_N_m", "N m",
                  "per joint, head to tail: half the peak-to-peak torque in the measurement window"),
      summary_key("joint_tracking_rms_deg", "deg", "RMS of angle minus target, every step of the run, all joints"),
      summary_key("joint_tracking_max_deg", "deg", "largest |angle minus target|, every step of the run, all joints"),
  };
  registry.add(std::move(info));
}
