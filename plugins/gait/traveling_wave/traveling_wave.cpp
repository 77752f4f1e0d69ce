#include "traveling_wave.h"

#include <scincus/locomotion/wave_shape.h>

#include <cmath>
#include <stdexcept>

namespace scincus::gait {

void TravelingWave::setup(World& world) {
  segments_ = static_cast<int>(robot_info(world).segments.size());
  if (segments_ < 2) throw source_.error("type", "the traveling_wave gait needs a robot with joints");
  if (params_.amplitude_rad > 0) {
    beta0_ = params_.amplitude_rad;
  } else {
    try {
      beta0_ = calibrate_amplitude_rad(params_.A_over_lambda, segments_, params_.wavelengths,
                                      params_.amplitude_measure);
    } catch (const std::domain_error& e) {
      throw source_.error("A_over_lambda", e.what());
    }
  }
  GaitInfo info;
  info.present = true;
  info.frequency_hz = params_.frequency_hz;
  info.wavelengths_on_body = params_.wavelengths;
  info.amplitude_rad = beta0_;
  info.A_over_lambda = params_.amplitude_rad > 0 ? 0.0 : params_.A_over_lambda;
  info.A_is_excursion = params_.amplitude_measure == AmplitudeMeasure::Excursion;
  info.ramp_cycles = params_.ramp_cycles;
  info.start_s = params_.start_s;
  publish_gait(world, info, instance_name);
}

void TravelingWave::joint_angles_rad(double t_abs_s, std::vector<double>& angles_rad) {
  const double t_s = t_abs_s - params_.start_s;  // the wave's own clock
  if (t_s <= 0) {
    angles_rad.assign(segments_ - 1, 0.0);
    return;
  }
  wave_angles_rad(beta0_, params_.wavelengths, segments_, 2 * kPi * params_.frequency_hz * t_s, angles_rad);
  // Smoothstep ramp: zero amplitude and zero slope at t = 0, so the joints see
  // no step change in target (a step gives a large spurious impulse).
  double s = params_.ramp_cycles > 0 ? t_s * params_.frequency_hz / params_.ramp_cycles : 1.0;
  double ramp = s >= 1.0 ? 1.0 : s <= 0.0 ? 0.0 : s * s * (3.0 - 2.0 * s);
  for (double& a : angles_rad) a *= ramp;
}

void TravelingWave::finish(World& world) {
  world.summary().set("gait_amplitude_rad", beta0_);
  world.summary().set("gait_frequency_hz", params_.frequency_hz);
}

}  // namespace scincus::gait
