#include "traveling_wave.h"

SCINCUS_PLUGIN_LIBRARY(traveling_wave) {
  using namespace scincus;
  PluginInfo info{
      kind::kGait, "traveling_wave", "1.0",
      "open-loop travelling wave head to tail, beta0 calibrated from A/lambda (docs/model.md §4)",
      {
          real_param("frequency_hz", 0.5, "Hz", "oscillation frequency f (study: 0.25 to 1)").above(0).range(0, 50),
          real_param("A_over_lambda", 0.2, "1", "target amplitude-to-wavelength ratio of the body shape").range(0, 1),
          real_param("amplitude_rad", 0.0, "rad", "beta0 given directly; 0 calibrates it from A_over_lambda")
              .range(0, 3.2),
          real_param("wavelengths", 1.0, "1", "xi: wavelengths along the body").above(0).range(0, 10),
          real_param("ramp_cycles", 1.0, "1", "cycles over which the amplitude ramps in").range(0, 100),
          real_param("start_s", 0.0, "s", "joints held straight until this time (a bed relaxes first)").range(0, 1e6),
          choice_param("amplitude_measure", "sine_fit", {"sine_fit", "excursion"},
                       "A in the calibration: sine_fit = the least-squares sine of one wavelength across the "
                       "head-tail axis; excursion = half the body's largest lateral range across it"),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
        gait::TravelingWaveParams w;
        w.frequency_hz = p.real("frequency_hz");
        w.A_over_lambda = p.real("A_over_lambda");
        w.amplitude_rad = p.real("amplitude_rad");
        w.wavelengths = p.real("wavelengths");
        w.ramp_cycles = p.real("ramp_cycles");
        w.start_s = p.real("start_s");
        w.amplitude_measure =
            p.choice("amplitude_measure") == "excursion" ? AmplitudeMeasure::Excursion : AmplitudeMeasure::SineFit;
        return std::make_unique<gait::TravelingWave>(w, p);
      }};
  info.outputs = {
      summary_key("gait_amplitude_rad", "rad", "beta0 used (given, or calibrated from A_over_lambda)"),
      summary_key("gait_frequency_hz", "Hz", "oscillation frequency f"),
  };
  registry.add(std::move(info));
}
