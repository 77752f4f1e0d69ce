#pragma once
// Open-loop travelling wave, head to tail (docs/model.md §4):
//   beta(i, t) = beta0 * xi * sin(2 pi xi i / N - 2 pi f t),  i = 1..N-1
// with the amplitude ramped in smoothly over the first `ramp_cycles`.
#include <scincus/locomotion/robot.h>
#include <scincus/locomotion/swim.h>
#include <scincus/scincus.h>

namespace scincus::gait {

struct TravelingWaveParams {
  double frequency_hz = 0.5;
  double A_over_lambda = 0.2;     // calibration target, used when amplitude_rad == 0
  double amplitude_rad = 0.0;     // beta0 given directly (0: calibrate)
  double wavelengths = 1.0;       // xi
  double ramp_cycles = 1.0;
  double start_s = 0.0;           // joints held straight until then (a bed relaxes around the body)
  AmplitudeMeasure amplitude_measure = AmplitudeMeasure::SineFit;  // what A means in the calibration
};

class TravelingWave : public GaitPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit TravelingWave(const TravelingWaveParams& params, ParamSet source)
      : params_(params), source_(std::move(source)) {}
  void setup(World& world) override;
  void joint_angles_rad(double t_s, std::vector<double>& angles_rad) override;
  void finish(World& world) override;
  double amplitude_rad() const { return beta0_; }

 private:
  TravelingWaveParams params_;
  ParamSet source_;
  int segments_ = 0;
  double beta0_ = 0.0;
};

}  // namespace scincus::gait
