// contact/lammps_bed: the same scene on the dem engine and on LAMMPS (1 and
// 2 MPI processes) gives the same body forces, and what LAMMPS cannot
// express is refused. Runs the `scincus` program as a user would; skipped
// when the plugin was not built (no liblammps-dev).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_util.h"

using namespace scincus::test;

namespace {

const std::string kScene = source_path("plugins/contact/lammps_bed/tests/drag_small.yaml");

bool plugin_built() { return file_exists(std::string(SCINCUS_BINARY_DIR) + "/plugins/scincus_lammps_bed.so"); }

// Open MPI refuses root without these (CI runs as root).
std::string mpirun(int processes) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun -np " +
         std::to_string(processes) + " ";
}

struct Drag {
  std::vector<double> along_N, lift_N;
  double mean_along_N = NAN;
  std::string summary;
};

Drag run_drag(const std::string& dir, const std::string& name, const std::string& launcher, const std::string& type) {
  const std::string out = dir + "/" + name;
  // slip_velocity full_radius: the slip as LAMMPS computes it, so that both
  // engines run the same law (README: The two engines agree)
  const CommandResult r = run_command(launcher + "'" + SCINCUS_EXE + "' run '" + kScene +
                                      "' --threads 1 --set contacts.bed.slip_velocity=full_radius --set contacts.bed.type=" +
                                      type + " --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  Drag d;
  auto series = read_csv_by_name(out + "/series/drag_force.csv");
  d.along_N = series["drag_along_N"];
  d.lift_N = series["lift_N"];
  d.summary = read_text(out + "/summary.json");
  d.mean_along_N = json_number(d.summary, "drag_along_N");
  return d;
}

class LammpsBed : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!plugin_built()) GTEST_SKIP() << "contact/lammps_bed was not built (liblammps-dev and libopenmpi-dev missing)";
    if (dir_.empty()) dir_ = make_temp_dir("lammps_bed");
  }
  // The three runs, made once per process for the tests that compare them
  // (the dem run first: it pours the bed and caches it for the others).
  static void TearDownTestSuite() {
    if (!dir_.empty()) run_command("rm -rf '" + dir_ + "'");
  }
  static void run_all() {
    if (dem_) return;
    dem_ = new Drag(run_drag(dir_, "dem", "", "dem"));
    one_ = new Drag(run_drag(dir_, "lammps1", "", "lammps_bed"));
    two_ = new Drag(run_drag(dir_, "lammps2", mpirun(2), "lammps_bed"));
  }
  static std::string dir_;
  static Drag *dem_, *one_, *two_;
};
std::string LammpsBed::dir_;
Drag *LammpsBed::dem_ = nullptr, *LammpsBed::one_ = nullptr, *LammpsBed::two_ = nullptr;

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

TEST_F(LammpsBed, RunsOnLammpsAndSaysSo) {
  run_all();
  EXPECT_NE(one_->summary.find("\"dem_engine\": \"lammps"), std::string::npos) << one_->summary;
  EXPECT_NE(two_->summary.find("2 MPI process"), std::string::npos) << two_->summary;
  EXPECT_EQ(dem_->summary.find("\"dem_engine\""), std::string::npos);
  EXPECT_EQ(json_number(one_->summary, "particles"), json_number(dem_->summary, "particles"));
}

// One and two processes sum the same forces in another order: equal to
// round-off, which the bed's contacts amplify only slowly over 2,000 steps.
TEST_F(LammpsBed, OneAndTwoProcessesAgreeToRoundOff) {
  run_all();
  ASSERT_EQ(one_->along_N.size(), two_->along_N.size());
  ASSERT_GT(one_->along_N.size(), 1000u);
  const double scale = max_abs(one_->along_N);
  ASSERT_GT(scale, 0.5);  // the rod is loaded
  for (std::size_t i = 0; i < one_->along_N.size(); ++i) {
    ASSERT_NEAR(two_->along_N[i], one_->along_N[i], 1e-7 * scale) << "step " << i;
    ASSERT_NEAR(two_->lift_N[i], one_->lift_N[i], 1e-7 * scale) << "step " << i;
  }
  EXPECT_NEAR(two_->mean_along_N, one_->mean_along_N, 1e-9 * std::fabs(one_->mean_along_N));
}

// LAMMPS against the dem engine: the same law (slip_velocity full_radius),
// bed, body geometry and integrator; only the arithmetic differs (LAMMPS's
// F_n = sqrt(R delta) (K delta - m Gam v_n) against k delta^1.5 + G_n v_n
// delta^0.5, the sums in another order), and the bed amplifies it. Measured
// (5,533 beads): 9e-10 relative at the rod's first contact (step 3), 2e-7
// by step 80, 7e-4 at most over the 2,000 steps wherever the drag exceeds
// 0.05 N. Bounds: 1e-5 over the first 80 steps, 1% over the run, 1e-3 on
// the mean; the contact_point slip (the dem default) is already 1.7% off,
// a wrong k, G_n or mu mapping, a missing wall, body torque or gravity step
// much more.
TEST_F(LammpsBed, LammpsAgreesWithTheDemEngine) {
  run_all();
  ASSERT_EQ(one_->along_N.size(), dem_->along_N.size());
  const double scale = max_abs(dem_->along_N);
  int compared = 0;
  for (std::size_t i = 0; i < dem_->along_N.size(); ++i) {
    const double f = dem_->along_N[i];
    if (i < 80) {
      ASSERT_NEAR(one_->along_N[i], f, 1e-5 * std::fabs(f) + 1e-12) << "step " << i;
    }
    if (std::fabs(f) < 0.05) continue;
    ++compared;
    ASSERT_NEAR(one_->along_N[i], f, 0.01 * std::fabs(f) + 1e-4 * scale) << "step " << i;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_NEAR(one_->mean_along_N, dem_->mean_along_N, 1e-3 * std::fabs(dem_->mean_along_N));
}

// A short swim (swim_small.yaml: 1.5 cycles at 2 Hz on 8,182 beads) on
// both engines: the centre of mass from the gait's start to the end. The bed
// is chaotic, so the two runs part slowly: measured, both forward (heading
// -1.3 and -0.7 deg), 0.0519 and 0.0551 m/s (6% apart). Bounds: both within
// 10 deg of +x and 6 deg of each other, speeds within 20%; a robot without
// the bed's forces (or their torques) does not move forward at all.
TEST_F(LammpsBed, SameSwimDirectionAndSpeedOnBothEngines) {
  const std::string scene = source_path("plugins/contact/lammps_bed/tests/swim_small.yaml");
  struct Travel {
    double speed_m_s = 0, heading_deg = 0;
  };
  auto swim = [&](const std::string& type) {
    const std::string out = dir_ + "/swim_" + type;
    const CommandResult r = run_command("'" + std::string(SCINCUS_EXE) + "' run '" + scene +
                                        "' --threads 1 -q --set contacts.bed.type=" + type + " --out '" + out + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    auto com = read_csv_by_name(out + "/series/com_tracker.csv");
    const auto& t = com["t_s"];
    Travel tr;
    std::size_t start = 0;
    while (start < t.size() && t[start] < 0.03 - 1e-9) ++start;  // the gait's start (relax_s)
    if (t.empty() || start >= t.size()) return tr;
    const std::size_t end = t.size() - 1;
    const double dx = com["x_m"][end] - com["x_m"][start], dy = com["y_m"][end] - com["y_m"][start];
    tr.speed_m_s = std::hypot(dx, dy) / (t[end] - t[start]);
    tr.heading_deg = std::atan2(dy, dx) * 180 / M_PI;
    return tr;
  };
  const Travel dem = swim("dem"), lammps = swim("lammps_bed");
  std::printf("dem: %.4f m/s at %.2f deg; lammps_bed: %.4f m/s at %.2f deg\n", dem.speed_m_s, dem.heading_deg,
              lammps.speed_m_s, lammps.heading_deg);
  EXPECT_GT(dem.speed_m_s, 0.02);
  EXPECT_LT(std::fabs(dem.heading_deg), 10.0);
  EXPECT_LT(std::fabs(lammps.heading_deg), 10.0);
  EXPECT_LT(std::fabs(lammps.heading_deg - dem.heading_deg), 6.0);
  EXPECT_NEAR(lammps.speed_m_s, dem.speed_m_s, 0.2 * dem.speed_m_s);
}

// What LAMMPS cannot express is refused before any step, naming the key.
TEST_F(LammpsBed, RefusesWhatItCannotExpress) {
  const std::string base = "'" + std::string(SCINCUS_EXE) + "' run '" + kScene + "' --threads 1 --out '" + dir_ +
                           "/refused' --set contacts.bed.type=lammps_bed ";
  CommandResult r = run_command(base + "--set contacts.bed.law.tangential=history");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("contacts.bed.law"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("history"), std::string::npos) << r.output;
  r = run_command(base + "--set contacts.bed.law.type=linear_spring");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("linear_spring"), std::string::npos) << r.output;
  r = run_command(base + "--set contacts.bed.sleep_speed_m_s=0.005");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sleep_speed_m_s"), std::string::npos) << r.output;
  r = run_command(base + "--checkpoint-every 0.001");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bed"), std::string::npos) << r.output;
}

// Under mpirun a scene whose bed runs in one process is refused: each
// process would run the whole scene again.
TEST_F(LammpsBed, MpirunWithoutAMultiProcessPluginIsRefused) {
  const CommandResult r = run_command(mpirun(2) + "'" + SCINCUS_EXE + "' run '" + kScene + "' --threads 1 --out '" +
                                      dir_ + "/mpi_dem' --set contacts.bed.type=dem");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("MPI processes were started"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lammps_bed"), std::string::npos) << r.output;
}

// A local sweep's ntasks starts each run under `mpirun -np N`: the run spans
// both processes (its summary says so) and gives the one-process drag to
// round-off.
TEST_F(LammpsBed, LocalSweepRunsEachRunOverTwoProcesses) {
  write_text(dir_ + "/ntasks.lua", R"LUA(
local s = scincus.load(scincus.args[1])
s:set("contacts.bed.type", "lammps_bed")
s:set("contacts.bed.slip_velocity", "full_radius")
s:set("travel_m", 0.0005)
local a = scincus.sweep(s, {{speed_m_s = 0.1}}, {out = "sweep_two", ntasks = 2, threads = 1, quiet = true})
local b = scincus.sweep(s, {{speed_m_s = 0.1}}, {out = "sweep_one", threads = 1, quiet = true})
print("ENGINES", a[1].summary.dem_engine, "|", b[1].summary.dem_engine)
print("DRAG", string.format("%.17g %.17g", a[1].summary.drag_along_N, b[1].summary.drag_along_N))
local ok, why = pcall(scincus.sweep, s, {{speed_m_s = 0.1}}, {ntasks = 0})
print("ZERO", ok, why)
)LUA");
  const CommandResult r =
      run_command("cd '" + dir_ + "' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                  "OMPI_MCA_rmaps_base_oversubscribe=1 '" + SCINCUS_EXE + "' script ntasks.lua '" + kScene + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 MPI process(es)\t|\tlammps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 MPI process(es)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("option 'ntasks': a count of MPI processes per run from 1 to 65536 expected, got 0"),
            std::string::npos)
      << r.output;
  double two = 0, one = 0;
  ASSERT_TRUE(two_numbers_after(r.output, "DRAG\t", two, one)) << r.output;
  EXPECT_GT(std::fabs(one), 0.1);
  EXPECT_NEAR(two, one, 1e-9 * std::fabs(one));
}

}  // namespace
