// In a DEM bed the drag sensor splits a segment prism's drag into its
// straight part and its two end caps, the leading one and the trailing one:
// the parts add up to the whole at every angle, and dragged along its axis
// the cap that ploughs ahead takes far more than the one behind.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_util.h"

namespace {

using scincus::test::json_number;

TEST(DragForceCaps, StraightPartAndBothCapsAddUpToTheRod) {
  const std::string dir = scincus::test::make_temp_dir("drag_caps");
  for (int psi : {0, 45}) {
    // A small bed (30 x 22 x 12 PD): the split, not the drag's value, is
    // under test here.
    const std::string out = dir + "/psi" + std::to_string(psi);
    auto r = scincus::test::run_scincus(
        "run " + scincus::test::source_path("scenes/rod_drag_reduced.yaml") + " --quiet --threads 1 --out " + out +
        " --set length_pd=30 --set width_pd=22 --set fill_pd=12 --set top_depth_m=0.01 --set start_x_m=0.07"
        " --set travel_m=0.004 --set psi_deg=" + std::to_string(psi));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string s = scincus::test::read_text(out + "/summary.json");
    const double rod_m = json_number(s, "drag_length_m"), straight_m = json_number(s, "drag_straight_length_m");
    const double cap_m = json_number(s, "drag_cap_length_m");
    ASSERT_NEAR(rod_m, straight_m + 2 * cap_m, 1e-12);
    const double lead = json_number(s, "drag_par_leading_cap_N_m"), trail = json_number(s, "drag_par_trailing_cap_N_m");
    const double par = json_number(s, "drag_par_N_m") * rod_m;
    EXPECT_NEAR(json_number(s, "drag_par_straight_N_m") * straight_m + (lead + trail) * cap_m, par,
                1e-9 * (1 + std::fabs(par)))
        << "psi " << psi;
    const double perp = json_number(s, "drag_perp_N_m") * rod_m;
    EXPECT_NEAR(json_number(s, "drag_perp_straight_N_m") * straight_m + 2 * json_number(s, "drag_perp_cap_N_m") * cap_m,
                perp, 1e-9 * (1 + std::fabs(perp)))
        << "psi " << psi;
    if (psi == 0) {
      EXPECT_GT(lead * cap_m, 0.1) << "the leading cap ploughs: a drag against the motion";
      EXPECT_GT(lead, 3 * std::fabs(trail)) << "the trailing cap moves into the space the rod leaves";
    }
  }
}

}  // namespace
