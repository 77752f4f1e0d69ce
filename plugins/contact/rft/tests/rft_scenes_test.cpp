// The RFT plugins as a user runs them: the rod dragged through an RFT medium
// returns the medium's own law; the calibration script recovers the
// coefficients of synthetic drag; the dynamic (Bullet) robot in the RFT
// medium swims as fast as the quasi-static solver predicts; a medium's caps
// law acts on the free caps; bad medium files
// are bad input; `scincus rft-solve` works.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "contact/rft/medium.h"
#include "contact/rft/rft_law.h"
#include "test_util.h"

using namespace scincus;
using namespace scincus::test;

namespace {
rft::PlaneLaw synthetic() {  // media/synthetic_test.yaml
  rft::PlaneLaw l;
  l.C_S_N_m = 200.0;
  l.C_F_N_m = 40.0;
  l.C_L_N_m = 60.0;
  l.gamma = 2.5;
  return l;
}
std::string scene(const std::string& name) { return source_path("scenes/" + name); }

// The rod of rod_drag_rft.yaml dragged through `medium` (a source path) at
// psi: the run's summary.json text ("" and a test failure if it failed).
std::string drag_rod(const std::string& dir, const std::string& medium, double psi) {
  const std::string out = dir + "/psi" + std::to_string(static_cast<int>(psi));
  CommandResult r = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --out " + out +
                                " --set contacts.rft.medium=" + source_path(medium) +
                                " --set psi_deg=" + std::to_string(psi));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return r.exit_code == 0 ? read_text(out + "/summary.json") : std::string();
}
}  // namespace

TEST(RftRodDrag, RecoversTheMediumsOwnLaw) {
  const rft::PlaneLaw law = synthetic();
  const std::string dir = make_temp_dir("rft_rod");
  for (double psi : {0.0, 30.0, 60.0, 90.0}) {
    const std::string s = drag_rod(dir, "media/synthetic_test.yaml", psi);
    if (s.empty()) return;
    const double psi_rad = psi * kPi / 180.0;
    EXPECT_NEAR(json_number(s, "drag_psi_deg"), psi, 1e-6);
    EXPECT_NEAR(json_number(s, "drag_par_N_m"), law.f_par(psi_rad), 1e-6 * law.max_force_N_m()) << psi;
    EXPECT_NEAR(json_number(s, "drag_perp_N_m"), law.f_perp(psi_rad), 1e-6 * law.max_force_N_m()) << psi;
    // Along the velocity: F_par cos psi + F_perp sin psi, per length 0.48/7 + 0.028.
    const double l = 0.48 / 7 + 0.028;
    EXPECT_NEAR(json_number(s, "drag_along_N"),
                l * (law.f_par(psi_rad) * std::cos(psi_rad) + law.f_perp(psi_rad) * std::sin(psi_rad)), 1e-6);
    EXPECT_EQ(json_number(s, "rod_velocity_error_m_s"), 0.0);
    if (psi == 0.0) {
      EXPECT_NEAR(json_number(s, "drag_perp_N_m"), 0.0, 1e-9);  // along the axis: parallel only
    }
    if (psi == 90.0) {
      EXPECT_NEAR(json_number(s, "drag_par_N_m"), 0.0, 1e-9);  // broadside: perpendicular only
    }
  }
}

TEST(RftCalibrate, FitRecoversSyntheticCoefficients) {
  // The whole chain: rod scene -> drag sensor -> Lua fit -> medium file.
  const std::string out = make_temp_dir("rft_cal");
  CommandResult r = run_scincus("script " + source_path("scripts/rft_calibrate.lua") +
                                " --source rft --medium " + source_path("media/synthetic_test.yaml") +
                                " --values 0,20,45,70,90 --jobs 2 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string m = read_text(out + "/rft_medium.yaml");
  auto value = [&](const std::string& key) {
    auto pos = m.find(key + ":");
    return pos == std::string::npos ? NAN : std::atof(m.c_str() + pos + key.size() + 1);
  };
  EXPECT_NEAR(value("C_S_N_m"), 200.0, 1e-3);
  EXPECT_NEAR(value("C_F_N_m"), 40.0, 1e-3);
  EXPECT_NEAR(value("C_L_N_m"), 60.0, 1e-3);
  EXPECT_NEAR(value("gamma"), 2.5, 1e-4);
  EXPECT_NEAR(value("reference_depth_m"), 0.067, 1e-9);
  // The written file is a medium the plugin reads: the rod in it feels the same law.
  CommandResult again = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --out " + out + "/check" +
                                    " --set contacts.rft.medium=" + out + "/rft_medium.yaml --set psi_deg=45");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NEAR(json_number(read_text(out + "/check/summary.json"), "drag_perp_N_m"), synthetic().f_perp(kPi / 4), 1e-2);

  // --refit fits the same runs again without dragging: the same law; a run
  // dragged at another angle than --values names is refused, naming it.
  const std::string base = "script " + source_path("scripts/rft_calibrate.lua") + " --source rft --medium " +
                           source_path("media/synthetic_test.yaml") + " --quiet --refit " + out;
  CommandResult refit = run_scincus(base + " --values 0,20,45,70,90 --out " + out + "/refit");
  ASSERT_EQ(refit.exit_code, 0) << refit.output;
  EXPECT_EQ(read_text(out + "/refit/rft_medium.yaml").substr(m.find("format:")), m.substr(m.find("format:")));
  CommandResult wrong = run_scincus(base + " --values 0,45,70,90 --out " + out + "/wrong");
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.output.find("run_002 was dragged at psi 20 deg, --values says 45"), std::string::npos) << wrong.output;
}

TEST(RftSwim, DynamicAndQuasiStaticAgreeOnSpeed) {
  // The robot (Bullet, joints position-controlled) swimming through the RFT
  // medium: its inertia is ~1e-3 of the drag, so the measured wave
  // efficiency must be the quasi-static one, within the regularization's and
  // the joints' compliance.
  const std::string out = make_temp_dir("rft_swim");
  CommandResult r = run_scincus("run " + scene("subsurface_swim_rft.yaml") + " --quiet --out " + out +
                                " --set contacts.rft.medium=" + source_path("media/synthetic_test.yaml") +
                                " --set sensors.rft_prediction.medium=" + source_path("media/synthetic_test.yaml") +
                                " --set cycles=2 --set frequency_hz=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string s = read_text(out + "/summary.json");
  const double eta = json_number(s, "wave_efficiency"), eta_qs = json_number(s, "rft_wave_efficiency");
  ASSERT_TRUE(std::isfinite(eta) && std::isfinite(eta_qs)) << s;
  EXPECT_GT(eta_qs, 0.2);
  EXPECT_NEAR(eta, eta_qs, 0.05 * eta_qs) << s;
  // the speeds themselves: eta on both sides divides by a wavelength from the
  // same function, the forward speeds do not
  const double v = json_number(s, "forward_speed_m_s"), v_qs = json_number(s, "rft_forward_speed_m_s");
  EXPECT_GT(v_qs, 0.0) << s;
  EXPECT_NEAR(v, v_qs, 0.05 * v_qs) << s;
  EXPECT_LT(json_number(s, "rft_max_relative_force"), 1e-8);
}

TEST(RftSwim, CoarseTimeStepIsRefused) {
  // The explicit integration has a stability limit (the implicit one has none).
  CommandResult r = run_scincus("run " + scene("subsurface_swim_rft.yaml") + " --quiet --set dt_s=1e-3" +
                                " --set contacts.rft.integration=explicit" +
                                " --set contacts.rft.medium=" + source_path("media/synthetic_test.yaml") +
                                " --set sensors.rft_prediction.medium=" + source_path("media/synthetic_test.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("too coarse"), std::string::npos) << r.output;
}

TEST(RftRodDrag, FreeCapsTakeTheMediumsCapsLaw) {
  // The rod's two caps are free: with the medium's `caps` table the drag is
  // the straight part's law on the straight part plus the leading and the
  // trailing cap's own forces (away from psi 0 and 90, where the sign of the
  // velocity's part across or along the axis is moot).
  const rft::Medium m = rft::load_medium(source_path("media/study_beads_segment_rft.yaml"));
  ASSERT_TRUE(m.has_caps);
  const double straight_m = 0.48 / 7, cap_m = 0.014, rod_m = straight_m + 2 * cap_m;
  const std::string dir = make_temp_dir("rft_caps_rod");
  for (double psi : {15.0, 30.0, 60.0}) {
    const std::string s = drag_rod(dir, "media/study_beads_segment_rft.yaml", psi);
    if (s.empty()) return;
    const double psi_rad = psi * kPi / 180.0;
    const Eigen::Vector3d cap = m.caps.table_at(psi_rad);
    const double par = (m.plane.f_par(psi_rad) * straight_m + (cap.x() + cap.y()) * cap_m) / rod_m;
    const double perp = (m.plane.f_perp(psi_rad) * straight_m + 2 * cap.z() * cap_m) / rod_m;
    EXPECT_NEAR(json_number(s, "drag_par_N_m"), par, 1e-6 * m.plane.max_force_N_m()) << psi;
    EXPECT_NEAR(json_number(s, "drag_perp_N_m"), perp, 1e-6 * m.plane.max_force_N_m()) << psi;
    // and not the plane law alone: the caps' table is what the rod meets
    if (psi == 15.0) {
      EXPECT_GT(json_number(s, "drag_par_N_m"), 2 * m.plane.f_par(psi_rad));
    }
  }
}

TEST(RftMedium, BadFilesAreBadInput) {
  const std::string dir = make_temp_dir("rft_bad");
  write_text(dir + "/typo.yaml", "format: scincus-rft-medium-1\nplane:\n  C_S_N_m: 1\n  C_F_N_m: 1\n  gamma: 1\n");
  CommandResult r = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --set contacts.rft.medium=" + dir +
                                "/typo.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("C_L_N_m"), std::string::npos) << r.output;
  write_text(dir + "/extra.yaml", "plane: {C_S_N_m: 1, C_F_N_m: 1, C_L_N_m: 1, gamma: 1}\nplain: 3\n");
  r = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --set contacts.rft.medium=" + dir + "/extra.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plain"), std::string::npos) << r.output;
  r = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --set contacts.rft.medium=/nonexistent.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not found"), std::string::npos) << r.output;
  // A plane-only medium cannot serve the surface law.
  write_text(dir + "/plane.yaml", "plane: {C_S_N_m: 1, C_F_N_m: 1, C_L_N_m: 1, gamma: 1}\n");
  r = run_scincus("run " + scene("rod_drag_rft.yaml") + " --quiet --set contacts.rft.law=surface" +
                  " --set contacts.rft.depth_scaling=none --set contacts.rft.medium=" + dir + "/plane.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(RftSolve, CommandPrintsThePrediction) {
  CommandResult r = run_scincus("rft-solve --medium " + source_path("media/synthetic_test.yaml") + " --segments 7");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double eta = json_number(r.output, "wave_efficiency");
  EXPECT_GT(eta, 0.2);
  EXPECT_LT(eta, 1.0);
  EXPECT_NEAR(json_number(r.output, "A_over_lambda"), 0.2, 1e-6);
  CommandResult bad = run_scincus("rft-solve --medium " + source_path("media/synthetic_test.yaml") + " --segments x");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST(RftOnSwim, TheLawOnTheSwimsOwnMotionIsTheForceThePluginApplied) {
  // scripts/rft_on_swim.lua applies a medium's plane law to each interior
  // segment's recorded motion (sensor/segment_forces' kinematics columns).
  // On a swim in that medium, integrated explicitly (the applied force is
  // then the law's at the recorded velocity), it must give back what the
  // segments felt: the check of the tool that compares a DEM swim with a
  // rod drag's law.
  const std::string dir = make_temp_dir("rft_on_swim");
  const std::string medium = source_path("media/study_beads_segment_long_rft.yaml");
  write_text(dir + "/scene.yaml",
             "name: rft_on_swim\n"
             "world: {dt_s: 1.0e-5, duration_s: 1.0}\n"
             "robot: {type: segmented, segments: 7, motion: fixed_depth, center_m: [0, 0, 0.0739]}\n"
             "gait: {type: traveling_wave, frequency_hz: 2.0, A_over_lambda: 0.2}\n"
             "contacts:\n"
             "  rft: {medium: " + medium + ", law: plane, surface_z_m: 0.14088, integration: explicit}\n"
             "sensors:\n"
             "  swim_summary: {rate_hz: 1000}\n"
             "  segment_forces: {rate_hz: 1000}\n");
  const CommandResult r = run_scincus("run '" + dir + "/scene.yaml' --out '" + dir + "/run' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandResult c = run_scincus("script " + source_path("scripts/rft_on_swim.lua") + " '" + dir +
                                      "/run' --medium " + medium + " --memory-m 1e-5,0.05 --out '" + dir +
                                      "/check.json'");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const std::string j = read_text(dir + "/check.json");
  const std::size_t total = j.find("\"total\"");
  ASSERT_NE(total, std::string::npos) << j;
  const std::string t = j.substr(total);
  const double across = json_number(t, "across_abs_N"), law_across = json_number(t, "law_across_abs_N");
  const double along = json_number(t, "along_N"), law_along = json_number(t, "law_along_N");
  EXPECT_GT(across, 1.0) << t;   // the segments push sideways (N)
  EXPECT_LT(along, -1.0) << t;   // and are dragged back
  EXPECT_NEAR(law_across / across, 1.0, 2e-3) << t;
  EXPECT_NEAR(law_along / along, 1.0, 2e-3) << t;
  // no memory in the medium: the best match is at no lag, with gain 1
  const std::string seg = j.substr(j.find("\"segments\""));
  EXPECT_EQ(json_number(seg, "lag_s"), 0.0) << seg;
  EXPECT_NEAR(json_number(seg, "gain_at_lag"), 1.0, 5e-3) << seg;
  EXPECT_GT(json_number(seg, "correlation_at_lag"), 0.999) << seg;
  // the law with memory: relaxed over 10 um of travel it is the law itself;
  // over 5 cm (most of a segment's sweep) it lags and loses amplitude
  const std::string memory = j.substr(j.find("\"memory\""));
  const std::size_t second = memory.find('{', memory.find('}'));
  ASSERT_NE(second, std::string::npos) << memory;
  const std::string short_memory = memory.substr(0, second), long_memory = memory.substr(second);
  EXPECT_GT(json_number(short_memory, "correlation"), 0.999) << memory;
  EXPECT_NEAR(json_number(short_memory, "gain"), 1.0, 5e-3) << memory;
  EXPECT_LT(json_number(long_memory, "correlation"), 0.98) << memory;
  EXPECT_LT(json_number(long_memory, "law_across_abs_N"), 0.95 * json_number(long_memory, "across_abs_N"))
      << memory;
  // a run without the kinematics columns is refused, naming what is missing
  const CommandResult none = run_scincus("script " + source_path("scripts/rft_on_swim.lua") + " '" + dir +
                                         "' --medium " + medium);
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("summary.json"), std::string::npos) << none.output;
}
