// The `rft_prediction` sensor: the quasi-static RFT prediction (speed, wave
// efficiency) for the scene's robot and travelling-wave gait, written to the
// summary beside whatever the scene's contacts give.
#include <scincus/locomotion/wave_shape.h>
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "contact/rft/medium_param.h"
#include "contact/rft/quasi_static.h"

namespace scincus::rft {
namespace {

class RftPrediction : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit RftPrediction(const ParamSet& p) : p_(p) {}
  void setup(World& world) override;
  void sample(World&) override {}
  void finish(World& world) override;

 private:
  ParamSet p_;
  QsResult result_;
  bool done_ = false;
  double wall_s_ = 0.0;
  int segments_ = 0;
  double amplitude_ = 0.0;
  bool cap_law_ = false;
};

std::vector<ParamDecl> prediction_param_decls() {
  return {
      string_param("medium", "media/study_beads_rft.yaml", "RFT medium file with an in-plane (`plane`) law").path(PathUse::Read),
      int_param("segments", 0,
                "segments of the predicted body (0: the robot's; more than the robot's, e.g. 240: the smooth "
                "limit, beta0 then calibrated for it from the gait's A/lambda)")
          .range(0, 100000),
      int_param("elements_per_segment", 8, "elements per segment (bodies of 48+ segments: a quarter, at least 1)")
          .range(1, 1000),
      int_param("steps_per_cycle", 32, "RK4 steps over the cycle").range(4, 100000),
      bool_param("end_caps", true, "the half discs (width/2) at the head and tail are elements too"),
      real_param("tolerance", 1e-9, "1", "Newton tolerance on the scaled net force and torque").above(0),
  };
}

void RftPrediction::setup(World& world) {
  const Medium medium = load_medium_param(p_, "medium");
  if (!medium.has_plane) throw p_.error("medium", "medium '" + medium.path + "' has no `plane` law");
  const RobotInfo& robot = robot_info(world);
  const GaitInfo& gait = gait_info(world);
  if (robot.segments.empty()) throw p_.error("type", "rft_prediction needs a robot");
  if (!gait.present || !(gait.frequency_hz > 0))
    throw p_.error("type", "rft_prediction needs a travelling-wave gait (frequency, wavelengths, amplitude)");
  ChainBody body;
  body.segments = static_cast<int>(robot.segments.size());
  body.length_m = robot.length_m;
  body.width_m = robot.width_m;
  body.end_caps = p_.boolean("end_caps");
  body.elements_per_segment = static_cast<int>(p_.integer("elements_per_segment"));
  WaveGait wave;
  wave.amplitude_rad = gait.amplitude_rad;
  const int n = static_cast<int>(p_.integer("segments"));
  if (n > 0 && n != body.segments) {
    // Another body than the robot (the smooth limit): the same A/lambda.
    if (!(gait.A_over_lambda > 0))
      throw p_.error("segments", "predicting another segment count needs a gait calibrated from A_over_lambda");
    try {
      wave.amplitude_rad = calibrate_amplitude_rad(
          gait.A_over_lambda, n, gait.wavelengths_on_body,
          gait.A_is_excursion ? AmplitudeMeasure::Excursion : AmplitudeMeasure::SineFit);
    } catch (const std::domain_error& e) {
      throw p_.error("segments", e.what());
    }
    body.segments = n;
  }
  if (body.segments >= 48) body.elements_per_segment = std::max(1, body.elements_per_segment / 4);
  wave.wavelengths = gait.wavelengths_on_body;
  wave.frequency_hz = gait.frequency_hz;
  QsOptions o;
  o.steps_per_cycle = static_cast<int>(p_.integer("steps_per_cycle"));
  o.tolerance = p_.real("tolerance");
  auto t0 = std::chrono::steady_clock::now();
  try {
    result_ = QuasiStaticSwimmer(body, wave, medium.plane, o, medium.has_caps ? medium.caps : CapLaw{}).solve_cycle();
  } catch (const std::exception& e) {
    throw p_.error("medium", e.what());
  }
  wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  segments_ = body.segments;
  cap_law_ = medium.has_caps && body.end_caps;
  amplitude_ = wave.amplitude_rad;
  done_ = true;
}

void RftPrediction::finish(World& world) {
  if (!done_) return;
  Summary& s = world.summary();
  s.set("rft_forward_speed_m_s", result_.forward_speed_m_s);
  s.set("rft_wavelength_m", result_.wavelength_m);
  s.set("rft_wave_speed_m_s", result_.wave_speed_m_s);
  s.set("rft_wave_efficiency", result_.wave_efficiency);
  s.set("rft_body_lengths_per_cycle", result_.body_lengths_per_cycle);
  s.set("rft_A_over_lambda", result_.A_over_lambda);
  s.set("rft_max_relative_force", result_.max_relative_force);
  s.set("rft_max_relative_torque", result_.max_relative_torque);
  s.set("rft_converged", result_.converged);
  s.set("rft_solve_wall_s", wall_s_);
  s.set("rft_segments", static_cast<long long>(segments_));
  s.set("rft_amplitude_rad", amplitude_);
  s.set("rft_cap_law", cap_law_);
}

}  // namespace
}  // namespace scincus::rft

SCINCUS_PLUGIN_LIBRARY(rft_prediction) {
  using namespace scincus;
  PluginInfo info{
      kind::kSensor, "rft_prediction", "1.0",
      "quasi-static RFT prediction (speed, wave efficiency) for the scene's robot and travelling-wave gait",
      rft::prediction_param_decls(),
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<rft::RftPrediction>(p); }};
  info.outputs = {
      summary_key("rft_forward_speed_m_s", "m/s", "RFT-predicted forward speed over a cycle"),
      summary_key("rft_wavelength_m", "m", "RFT prediction: the body wave's wavelength"),
      summary_key("rft_wave_speed_m_s", "m/s", "RFT prediction: wave speed f * wavelength"),
      summary_key("rft_wave_efficiency", "1", "RFT prediction: forward speed / wave speed"),
      summary_key("rft_body_lengths_per_cycle", "1", "RFT prediction: forward speed / (f * body length)"),
      summary_key("rft_A_over_lambda", "1", "RFT prediction: amplitude-to-wavelength ratio of the body shape"),
      summary_key("rft_max_relative_force", "1",
                  "largest |net force| / drag scale over the cycle's instants (the solve's residual)"),
      summary_key("rft_max_relative_torque", "1",
                  "largest |net torque| / (drag scale * L) over the cycle's instants (the residual)"),
      summary_key("rft_converged", "", "whether the Newton solve met the tolerance at every step"),
      summary_key("rft_solve_wall_s", "s", "wall-clock time of the quasi-static solve"),
      summary_key("rft_segments", "", "segments of the predicted body (the robot's, or `segments`)"),
      summary_key("rft_amplitude_rad", "rad", "beta0 of the prediction (the gait's, or calibrated for `segments`)"),
      summary_key("rft_cap_law", "", "whether the head's and tail's free caps had the medium's `caps` law"),
  };
  registry.add(std::move(info));
}
