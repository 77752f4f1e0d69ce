// Coupling with a multibody step coarser than the DEM step: the bodies move
// kinematically through the DEM sub-steps and get the forces averaged over
// them. The impact sphere on a small bed (before the bed's own chaos sets in)
// shows the result converging, to first order, as the ratio shrinks to 1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace {

using scincus::test::json_number;
using scincus::test::read_text;
using scincus::test::run_scincus;

double peak_acceleration_g(const std::string& cache, int ratio) {
  const std::string dir = scincus::test::make_temp_dir("substeps");
  auto r = run_scincus("run " + scincus::test::source_path("scenes/impact_sphere.yaml") + " --quiet --out " + dir +
                       " --set impact_speed_m_s=1.4 --set bed_length_pd=14 --set bed_width_pd=14 --set fill_pd=8"
                       " --set duration_s=0.006 --set contacts.dem.settle_min_s=0.1 --set contacts.dem.cache_dir=" +
                       cache + " --set contacts.dem.substeps=" + std::to_string(ratio) +
                       " --set world.dt_s=" + std::to_string(5.0e-6 * ratio));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return json_number(read_text(dir + "/summary.json"), "peak_acceleration_g");
}

TEST(SubstepCoupling, ImpactConvergesAsTheMultibodyStepApproachesTheDemStep) {
  const std::string cache = scincus::test::make_temp_dir("substeps_cache");
  const double a1 = peak_acceleration_g(cache, 1);
  const double a2 = peak_acceleration_g(cache, 2), a4 = peak_acceleration_g(cache, 4),
               a8 = peak_acceleration_g(cache, 8);
  ASSERT_GT(a1, 1.0);
  const double e2 = std::fabs(a2 - a1), e4 = std::fabs(a4 - a1), e8 = std::fabs(a8 - a1);
  // Measured: 3.572, 3.565, 3.550, 3.518 g (errors 0.007, 0.022, 0.054 g,
  // i.e. 0.0075 g per unit of ratio - 1). Forces from one sub-step only, or
  // summed instead of averaged, miss these by orders of magnitude.
  EXPECT_GT(e2, 0.0);
  EXPECT_LT(e2, e4);
  EXPECT_LT(e4, e8);
  EXPECT_LT(e8, 0.05 * a1);
  // First order: the error per unit of (ratio - 1) stays within a factor 1.5.
  const double k2 = e2 / 1, k4 = e4 / 3, k8 = e8 / 7;
  EXPECT_LT(std::max({k2, k4, k8}), 1.5 * std::min({k2, k4, k8})) << k2 << " " << k4 << " " << k8;
}

}  // namespace
