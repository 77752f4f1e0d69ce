// The drag sensor's summary is the mean (and standard deviation) of its own
// series over the averaging window [average_from_s, end], whatever window is
// asked for: checked on the head segment of a robot swimming in an RFT
// medium, whose drag changes along the cycle and as the gait ramps in, so two
// windows give two different means.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_util.h"

namespace {

struct Window {
  double mean = 0, sd = 0;
  int n = 0;
};

Window window_of(const std::vector<double>& t, const std::vector<double>& v, double from_s) {
  Window w;
  double s = 0, ss = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from_s - 1e-12) continue;
    s += v[i], ss += v[i] * v[i];
    ++w.n;
  }
  w.mean = s / w.n;
  w.sd = std::sqrt(std::max(0.0, ss / w.n - w.mean * w.mean));
  return w;
}

TEST(DragForce, SummaryIsTheMeanOfItsSeriesOverTheWindow) {
  std::vector<double> means;
  for (double from_s : {0.0, 1.3}) {
    const std::string dir = scincus::test::make_temp_dir("drag_force");
    scincus::test::write_text(
        dir + "/scene.yaml",
        "world: {dt_s: 1.0e-3, duration_s: 2.0}\n"
        "robot: {type: segmented, segments: 7, motion: fixed_depth, center_m: [0, 0, 0.0739]}\n"
        "gait: {type: traveling_wave, frequency_hz: 1.0, A_over_lambda: 0.2}\n"
        "contacts:\n  rft: {medium: " + scincus::test::source_path("media/study_beads_rft.yaml") +
            ", law: plane, surface_z_m: 0.14088}\n"
        "sensors:\n  drag_force: {average_from_s: " + std::to_string(from_s) + "}\n");
    auto r = scincus::test::run_scincus("run " + dir + "/scene.yaml --quiet --out " + dir + "/run");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string run = dir + "/run";
    const std::string summary = scincus::test::read_text(run + "/summary.json");
    const auto cols = scincus::test::read_csv_by_name(run + "/series/drag_force.csv");
    for (const auto& [series, key] : std::vector<std::pair<std::string, std::string>>{
             {"drag_along_N", "drag_along_N"}, {"f_par_N_m", "drag_par_N_m"}, {"f_perp_N_m", "drag_perp_N_m"}}) {
      const Window w = window_of(cols.at("t_s"), cols.at(series), from_s);
      ASSERT_GT(w.n, 10);
      const double got = scincus::test::json_number(summary, key);
      EXPECT_NEAR(got, w.mean, 1e-9 * (1 + std::fabs(w.mean))) << key << " from " << from_s;
      const double sd = scincus::test::json_number(summary, key + "_sd");
      if (std::isfinite(sd)) {
        EXPECT_NEAR(sd, w.sd, 1e-6 * (1 + w.sd)) << key << "_sd from " << from_s;
      }
      if (series == "drag_along_N") means.push_back(got);
    }
  }
  ASSERT_EQ(means.size(), 2u);
  EXPECT_GT(std::fabs(means[1] - means[0]), 1e-3 * (std::fabs(means[0]) + std::fabs(means[1])))
      << "the two windows gave the same mean: the window is not what is averaged";
}

}  // namespace
