// The end caps' own law: each cap takes the table's axial force for leading or
// trailing, the force across the axis either way; a chain whose caps get the
// plane law's own values swims as without a cap law; a head that ploughs
// harder slows the swimmer, as does a tail dragging as hard; bad `caps` tables are bad input naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rft_test_law.h"

#include "contact/rft/cap_law.h"
#include "contact/rft/medium.h"
#include "contact/rft/quasi_static.h"
#include <scincus/locomotion/wave_shape.h>
#include "test_util.h"

using namespace scincus;
using namespace scincus::rft;

namespace {
CapLaw two_angle_law() {
  CapLaw c;
  c.psi_deg = {0, 90};
  c.leading_f_par_N_m = {100, 0};
  c.trailing_f_par_N_m = {10, 0};
  c.f_perp_N_m = {0, 50};
  return c;
}

// The plane law's own F_par, F_perp at every degree, for both caps.
CapLaw cap_law_of(const PlaneLaw& law) {
  CapLaw c;
  for (int k = 0; k <= 90; ++k) {
    const double psi = k * kPi / 180.0;
    c.psi_deg.push_back(k);
    c.leading_f_par_N_m.push_back(law.f_par(psi));
    c.trailing_f_par_N_m.push_back(law.f_par(psi));
    c.f_perp_N_m.push_back(law.f_perp(psi));
  }
  return c;
}

double eta_of(const PlaneLaw& law, const CapLaw& caps, int segments = 7) {
  ChainBody body;
  body.segments = segments;
  WaveGait g;
  g.amplitude_rad = calibrate_amplitude_rad(0.2, segments, 1.0);
  g.frequency_hz = 1.0;
  const QsResult r = QuasiStaticSwimmer(body, g, law, {}, caps).solve_cycle();
  EXPECT_TRUE(r.converged);
  return r.wave_efficiency;
}
}  // namespace

TEST(CapLaw, LeadingAndTrailingCapsTakeTheirOwnAxialForce) {
  const CapLaw c = two_angle_law();
  const Eigen::Vector2d out(1, 0);
  // Moving out of the body through the cap: it leads.
  Eigen::Vector2d f = c.force(Eigen::Vector2d(0.1, 0), out, 0.0);
  EXPECT_NEAR(f.x(), -100.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Moving into the body: it trails, and its force still opposes the motion.
  f = c.force(Eigen::Vector2d(-0.1, 0), out, 0.0);
  EXPECT_NEAR(f.x(), 10.0, 1e-12);
  // At 45 deg: halfway in the table, each part against its velocity part.
  f = c.force(Eigen::Vector2d(0.1, -0.1), out, 0.0);
  EXPECT_NEAR(f.x(), -50.0, 1e-12);
  EXPECT_NEAR(f.y(), 25.0, 1e-12);
  // Broadside both caps get the same force, whichever end they are at.
  const Eigen::Vector2d a = c.force(Eigen::Vector2d(0, 0.1), out, 0.0);
  const Eigen::Vector2d b = c.force(Eigen::Vector2d(0, 0.1), -out, 0.0);
  EXPECT_NEAR(a.y(), -50.0, 1e-12);
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-12);
  // The plane law's ramp below the regularization speed.
  f = c.force(Eigen::Vector2d(0.001, 0), out, 0.004);
  EXPECT_NEAR(f.x(), -25.0, 1e-12);
  EXPECT_EQ(c.force(Eigen::Vector2d(0, 0), out, 0.0).norm(), 0.0);
  EXPECT_NEAR(c.max_force_N_m(), 100.0, 1e-12);
}

TEST(CapLaw, SplittingTheAxialForceKeepsTheTwoCapsTotal) {
  CapLaw c = two_angle_law();
  c.split_axial(0.5);
  EXPECT_NEAR(c.leading_f_par_N_m[0], 55.0, 1e-12);
  EXPECT_NEAR(c.trailing_f_par_N_m[0], 55.0, 1e-12);
  c.split_axial(1.0);
  EXPECT_NEAR(c.leading_f_par_N_m[0], 110.0, 1e-12);
  EXPECT_NEAR(c.trailing_f_par_N_m[0], 0.0, 1e-12);
  EXPECT_NEAR(c.f_perp_N_m[1], 50.0, 1e-12);
}

TEST(CapLaw, CapsWithThePlaneLawsOwnValuesSwimAsWithoutACapLaw) {
  const PlaneLaw law = rft::test::sample_granular_law();
  const double plain = eta_of(law, CapLaw{});
  // Linear between whole degrees against the law's curve: a few 1e-5 of eta.
  EXPECT_NEAR(eta_of(law, cap_law_of(law)), plain, 1e-4);
  EXPECT_GT(plain, 0.1);
}

TEST(CapLaw, AHeadThatPloughsHarderSlowsTheSwimmer) {
  // More drag along the axis on the leading cap (the head's front, as the
  // body swims forward) costs thrust: eta falls, the more the harder.
  const PlaneLaw law = rft::test::sample_granular_law();
  const double plain = eta_of(law, CapLaw{});
  double last = plain;
  for (double factor : {3.0, 10.0}) {
    CapLaw c = cap_law_of(law);
    for (double& f : c.leading_f_par_N_m) f *= factor;
    const double eta = eta_of(law, c);
    EXPECT_LT(eta, last - 0.005) << "leading cap x" << factor;
    last = eta;
  }
  // Swimming forward, the head's cap leads and the tail's trails: the same
  // extra axial drag on the trailing side (the tail) costs about as much (a
  // drag against the forward motion at either end).
  CapLaw trail = cap_law_of(law);
  for (double& f : trail.trailing_f_par_N_m) f *= 10.0;
  EXPECT_NEAR(eta_of(law, trail), last, 0.01 * last);
}

TEST(CapLaw, BadCapsTablesAreBadInputNamingTheKey) {
  using scincus::test::make_temp_dir;
  using scincus::test::write_text;
  const std::string dir = make_temp_dir("rft_caps");
  const std::string plane = "plane: {C_S_N_m: 1, C_F_N_m: 1, C_L_N_m: 0, gamma: 1}\n";
  auto error_of = [&](const std::string& name, const std::string& text) -> std::string {
    write_text(dir + "/" + name, text);
    try {
      load_medium(dir + "/" + name);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  write_text(dir + "/good.yaml", plane + "caps:\n  psi_deg: [0, 45, 90]\n  leading_f_par_N_m: [90, 50, 0]\n"
                                         "  trailing_f_par_N_m: [5, 3, 0]\n  f_perp_N_m: [0, 40, 80]\n");
  const Medium m = load_medium(dir + "/good.yaml");
  ASSERT_TRUE(m.has_caps);
  EXPECT_EQ(m.caps.psi_deg.size(), 3u);
  EXPECT_NEAR(m.caps.table_at(22.5 * kPi / 180.0).x(), 70.0, 1e-12);

  std::string e = error_of("noplane.yaml", "surface: {zeta: 1}\ncaps: {psi_deg: [0, 90], leading_f_par_N_m: [1, 0], "
                                           "trailing_f_par_N_m: [1, 0], f_perp_N_m: [0, 1]}\n");
  EXPECT_NE(e.find("caps"), std::string::npos) << e;
  EXPECT_NE(e.find("plane"), std::string::npos) << e;
  e = error_of("range.yaml", plane + "caps:\n  psi_deg: [0, 60]\n  leading_f_par_N_m: [1, 0]\n"
                                     "  trailing_f_par_N_m: [1, 0]\n  f_perp_N_m: [0, 1]\n");
  EXPECT_NE(e.find("range.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("caps.psi_deg"), std::string::npos) << e;
  e = error_of("length.yaml", plane + "caps:\n  psi_deg: [0, 90]\n  leading_f_par_N_m: [1]\n"
                                      "  trailing_f_par_N_m: [1, 0]\n  f_perp_N_m: [0, 1]\n");
  EXPECT_NE(e.find("same length"), std::string::npos) << e;
  e = error_of("typo.yaml", plane + "caps:\n  psi_deg: [0, 90]\n  leading_f_par: [1, 0]\n");
  EXPECT_NE(e.find("caps.leading_f_par"), std::string::npos) << e;
}

TEST(CapLaw, APloughingHeadTakesTheAxialDragItsCapMeets) {
  // Per-segment forces over the cycle (what sensor/segment_forces reports of
  // a DEM swim). With one law on every element the travelling wave's forces
  // are head-tail symmetric, segment j as segment N-1-j; a leading cap that
  // ploughs puts the extra axial drag on the head, not on the tail.
  const PlaneLaw law = rft::test::sample_granular_law();
  ChainBody body;
  WaveGait g;
  g.amplitude_rad = calibrate_amplitude_rad(0.2, body.segments, 1.0);
  const QsResult plain = QuasiStaticSwimmer(body, g, law).solve_cycle();
  const int n = body.segments;
  ASSERT_EQ(plain.segment_force_along_N.size(), static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    EXPECT_LT(plain.segment_force_along_N[j], 0.0) << j;  // drag along the body holds it back
    EXPECT_GT(plain.segment_force_across_abs_N[j], 0.0) << j;
    EXPECT_NEAR(plain.segment_force_along_N[j], plain.segment_force_along_N[n - 1 - j],
                1e-6 * std::fabs(plain.segment_force_along_N[j]))
        << j;
    EXPECT_NEAR(plain.segment_force_across_abs_N[j], plain.segment_force_across_abs_N[n - 1 - j],
                1e-6 * plain.segment_force_across_abs_N[j])
        << j;
  }
  CapLaw c = cap_law_of(law);
  for (double& f : c.leading_f_par_N_m) f *= 10.0;
  const QsResult plough = QuasiStaticSwimmer(body, g, law, {}, c).solve_cycle();
  EXPECT_LT(plough.segment_force_along_N[0], 1.5 * plain.segment_force_along_N[0]);
  EXPECT_NEAR(plough.segment_force_along_N[n - 1], plain.segment_force_along_N[n - 1],
              0.5 * std::fabs(plain.segment_force_along_N[n - 1]));
}
