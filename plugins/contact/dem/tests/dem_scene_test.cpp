// The dem plugin through the scincus command line: collision scenes against
// an independent RK4 integration, the time-step check, the bed cache
// (reuse, and a corrupted file rebuilt), a settled bed's packing fraction.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "dem_test_util.h"

namespace {

std::string temp_dir(const std::string& tag) {
  std::string d = std::string(SCINCUS_BINARY_DIR) + "/test-tmp/dem-" + tag + "-" + std::to_string(getpid());
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

struct CliRun {
  int rc;
  std::string out;      // stdout + stderr
  std::string summary;  // summary.json text
};

CliRun run(const std::string& scene, const std::string& args, const std::string& dir, const std::string& cache) {
  const std::string log = dir + "/log.txt";
  const std::string cmd = "SCINCUS_CACHE_DIR='" + cache + "' '" + SCINCUS_EXE + "' run '" + scene + "' " + args +
                          " --out '" + dir + "/out' --quiet > '" + log + "' 2>&1";
  const int st = std::system(cmd.c_str());
  CliRun r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream l(log), s(dir + "/out/summary.json");
  std::stringstream a, b;
  a << l.rdbuf();
  b << s.rdbuf();
  r.out = a.str();
  r.summary = b.str();
  return r;
}

double number(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\"");
  if (p == std::string::npos) return NAN;
  const auto c = json.find(':', p);
  return std::strtod(json.c_str() + c + 1, nullptr);
}

// A string value of summary.json ("" when absent).
std::string text(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\"");
  if (p == std::string::npos) return "";
  const auto s0 = json.find('"', json.find(':', p) + 1) + 1;
  return json.substr(s0, json.find('"', s0) - s0);
}

std::string scene(const char* name) { return std::string(SCINCUS_SOURCE_DIR) + "/scenes/" + name; }

demtest::Rk4Result reference(double meff, double v) {
  const double k = 2e5, G = 5;
  auto F = [&](double x, double xd) { return k * std::pow(x, 1.5) + G * xd * std::sqrt(x); };
  scincus::dem::HertzCoulomb::Params p;
  const double tc = scincus::dem::HertzCoulomb::contact_duration(p, meff, 0, v);
  return demtest::rk4_head_on(F, meff, v, tc / 200000);
}

}  // namespace

TEST(DemScenes, CollisionPairAgainstRk4AtSeveralSpeeds) {
  const std::string dir = temp_dir("pair");
  const double m1 = demtest::mass(0.00581 / 2), m2 = demtest::mass(0.00593 / 2), meff = m1 * m2 / (m1 + m2);
  for (double v : {0.2, 1.0, 3.0}) {
    char set[64];
    std::snprintf(set, sizeof set, "--set speed_m_s=%g", v);
    const CliRun r = run(scene("collision_pair.yaml"), set, dir, dir + "/cache");
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto ref = reference(meff, v);
    EXPECT_NEAR(number(r.summary, "restitution_coefficient"), ref.restitution, 0.005 * ref.restitution) << v;
    EXPECT_NEAR(number(r.summary, "contact_duration_s"), ref.duration_s, 0.005 * ref.duration_s) << v;
  }
}

TEST(DemScenes, LinearSpringLawThroughTheCollisionScene) {
  // The other built-in law, chosen in a scene as a user would: the head-on
  // pair against the analytic damped linear oscillator,
  // e = exp(-zeta pi / sqrt(1 - zeta^2)), t_c = pi / (omega sqrt(1 - zeta^2)).
  const std::string dir = temp_dir("linear");
  std::ifstream in(scene("collision_pair.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string hertz = "law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: 0.08, mu_bp: 0.27}";
  const auto at = yaml.find(hertz);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, hertz.size(), "law: {type: linear_spring, k_n: 2000, gamma_n: 0.034}");
  const std::string file = dir + "/linear.yaml";
  std::ofstream(file) << yaml;
  const CliRun r = run(file, "--set speed_m_s=0.5", dir, dir + "/cache");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.summary.find("linear_spring"), std::string::npos) << r.summary;
  const double m1 = demtest::mass(0.00581 / 2), m2 = demtest::mass(0.00593 / 2), meff = m1 * m2 / (m1 + m2);
  const double zeta = 0.034 / (2 * std::sqrt(meff * 2000)), omega = std::sqrt(2000 / meff);
  EXPECT_NEAR(number(r.summary, "restitution_coefficient"), std::exp(-zeta * M_PI / std::sqrt(1 - zeta * zeta)), 0.005);
  EXPECT_NEAR(number(r.summary, "contact_duration_s"), M_PI / (omega * std::sqrt(1 - zeta * zeta)),
              0.005 * M_PI / omega);
}

TEST(DemScenes, CollisionWallAgainstRk4AtSeveralSpeeds) {
  const std::string dir = temp_dir("wall");
  const double m = demtest::mass(0.00581 / 2);
  for (double v : {0.2, 1.0, 3.0}) {
    char set[64];
    std::snprintf(set, sizeof set, "--set speed_m_s=%g", v);
    const CliRun r = run(scene("collision_wall.yaml"), set, dir, dir + "/cache");
    ASSERT_EQ(r.rc, 0) << r.out;
    const auto ref = reference(m, v);
    EXPECT_NEAR(number(r.summary, "restitution_coefficient"), ref.restitution, 0.005 * ref.restitution) << v;
    EXPECT_NEAR(number(r.summary, "contact_duration_s"), ref.duration_s, 0.005 * ref.duration_s) << v;
  }
}

TEST(DemScenes, TooCoarseTimeStepIsRefusedWithTheLargestSafeStep) {
  const std::string dir = temp_dir("dt");
  // 3 m/s head-on: t_c = 3.86e-4 s for the small pair (5.81/5.93 mm), /32 = 1.2e-5 s
  const CliRun r = run(scene("collision_pair.yaml"), "--set speed_m_s=3 --set world.dt_s=2e-5", dir, dir + "/cache");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("world.dt_s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest safe step"), std::string::npos) << r.out;
  // the message's step is 1/32 of the undamped contact duration of the
  // smallest pair (the plugin's bound uses the smallest radius twice: two
  // 5.81 mm spheres), checked against an RK4 integration of m x'' = -k x^1.5
  // rather than the law's own closed form
  const auto p = r.out.find("largest safe step is ");
  ASSERT_NE(p, std::string::npos);
  const double safe = std::strtod(r.out.c_str() + p + 21, nullptr);
  const scincus::dem::HertzCoulomb::Params law;
  const double mm = demtest::mass(0.00581 / 2) / 2;
  const double tc = demtest::rk4_head_on([&](double x, double) { return law.k * std::pow(x, 1.5); }, mm, 3.0, 1e-8)
                        .duration_s;
  EXPECT_NEAR(safe, tc / 32, 2e-3 * safe);
  // the same scene at a fine enough step runs
  EXPECT_EQ(run(scene("collision_pair.yaml"), "--set speed_m_s=3 --set world.dt_s=5e-6", dir, dir + "/cache").rc, 0);
}

namespace {
// A poured bed: W x W PD, H PD deep.
std::string bed_scene(int w, int h) {
  return "name: small_bed\nworld:\n  dt_s: 1.0e-5\n  duration_s: 0.001\ncontacts:\n  dem:\n    container: [" +
         std::to_string(w) + ", " + std::to_string(w) + ", 0]\n    fill_depth: " + std::to_string(h) +
         "\n    settle_min_s: 0.15\n";
}
}  // namespace

TEST(DemScenes, PouredBedIsRandomlyPacked) {
  // Random packings of rigid spheres lie between ~0.55 (loose) and ~0.64
  // (close); this law is soft (k is deliberately low, docs/model.md §1) and
  // nearly frictionless (mu_pp = 0.08), so beds settle close to random close
  // packing with overlaps of a few 1e-5 m: the LAMMPS bed of the LAMMPS/LIGGGHTS
  // benchmark decks on the same law (bed1x.data) measures 0.641-0.645 with this
  // estimator. Upper bound 0.66: an ordered (crystalline: 0.68-0.74) bed
  // fails, as does an unsettled pour (the lattice holds 0.42).
  const std::string dir = temp_dir("phi"), cache = dir + "/cache";
  const std::string file = dir + "/bed.yaml";
  std::ofstream(file) << bed_scene(12, 6);
  const CliRun a = run(file, "", dir, cache);
  ASSERT_EQ(a.rc, 0) << a.out;
  const double phi = number(a.summary, "packing_fraction");
  EXPECT_GT(phi, 0.55) << a.summary;
  EXPECT_LT(phi, 0.66) << a.summary;
  EXPECT_GT(number(a.summary, "particles"), 600);
  // levelled at the fill height: no particle centre above it, and the top
  // layer within a diameter below it (the relaxation after levelling lets the
  // bed sink by its overlaps only, ~1e-4 m)
  const double fill = 6 * 0.00587, top = number(a.summary, "bed_highest_centre_z_m");
  EXPECT_NEAR(number(a.summary, "bed_surface_z_m"), fill, 1e-12);
  EXPECT_LE(top, fill) << a.summary;
  EXPECT_GT(top, fill - 0.00587) << a.summary;
}

TEST(DemScenes, BedIsCachedAndRebuiltWhenCorrupted) {
  const std::string dir = temp_dir("bed"), cache = dir + "/cache";
  const std::string file = dir + "/small_bed.yaml";
  std::ofstream(file) << bed_scene(8, 5);
  const CliRun a = run(file, "", dir, cache);
  ASSERT_EQ(a.rc, 0) << a.out;
  EXPECT_NE(a.summary.find("\"bed_from_cache\": false"), std::string::npos) << a.summary;
  const double n = number(a.summary, "particles");
  EXPECT_GT(n, 150);
  // second run: from the cache, same particles
  const CliRun b = run(file, "", dir, cache);
  ASSERT_EQ(b.rc, 0) << b.out;
  EXPECT_NE(b.summary.find("\"bed_from_cache\": true"), std::string::npos) << b.summary;
  EXPECT_EQ(number(b.summary, "particles"), n);
  // a changed bed parameter is another bed
  const CliRun c = run(file, "--set contacts.dem.seed=2", dir, cache);
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_NE(c.summary.find("\"bed_from_cache\": false"), std::string::npos);
  // corrupt the first bed's file (flip one byte in the middle): it is rebuilt, not trusted
  const std::string path = text(b.summary, "bed_cache_file");
  ASSERT_FALSE(path.empty()) << b.summary;
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    ASSERT_TRUE(f.good()) << path;
    f.seekg(0, std::ios::end);
    const auto size = static_cast<long>(f.tellg());
    f.seekp(size / 2);
    char ch;
    f.seekg(size / 2);
    f.get(ch);
    f.seekp(size / 2);
    f.put(static_cast<char>(ch ^ 0x5a));
  }
  const CliRun d = run(file, "", dir, cache);
  ASSERT_EQ(d.rc, 0) << d.out;
  EXPECT_NE(d.out.find("checksum"), std::string::npos) << d.out;
  EXPECT_NE(d.summary.find("\"bed_from_cache\": false"), std::string::npos) << d.summary;
  EXPECT_EQ(number(d.summary, "particles"), n);  // deterministic preparation: the same bed again
  const CliRun e = run(file, "", dir, cache);
  EXPECT_NE(e.summary.find("\"bed_from_cache\": true"), std::string::npos) << e.summary;
}

TEST(DemScenes, BodyFrictionKeysTheBedOnlyWhenTheWallsUseIt) {
  // A bed is poured without bodies: with particle-friction walls mu_bp cannot
  // change it (the same packing to the last digit without the cache), so a
  // mu_bp sweep reuses one bed; with `wall_friction: body` it is another bed.
  const std::string dir = temp_dir("mubp"), cache = dir + "/cache";
  const std::string file = dir + "/bed.yaml";
  std::ofstream(file) << bed_scene(8, 5) << "    law: {type: hertz_coulomb, mu_pp: 0.08, mu_bp: 0.27}\n";
  const CliRun a = run(file, "--set contacts.dem.cache=false", dir, cache);
  const CliRun b = run(file, "--set contacts.dem.cache=false --set contacts.dem.law.mu_bp=0.6", dir, cache);
  ASSERT_EQ(a.rc, 0) << a.out;
  ASSERT_EQ(b.rc, 0) << b.out;
  EXPECT_EQ(number(a.summary, "packing_fraction"), number(b.summary, "packing_fraction"));
  EXPECT_EQ(number(a.summary, "particles"), number(b.summary, "particles"));

  auto from_cache = [&](const std::string& args) {
    const CliRun r = run(file, args, dir, cache);
    EXPECT_EQ(r.rc, 0) << r.out;
    return r.summary.find("\"bed_from_cache\": true") != std::string::npos;
  };
  EXPECT_FALSE(from_cache(""));
  EXPECT_TRUE(from_cache("--set contacts.dem.law.mu_bp=0.6"));
  EXPECT_FALSE(from_cache("--set contacts.dem.law.mu_pp=0.3"));  // mu_pp shapes the pour
  EXPECT_FALSE(from_cache("--set contacts.dem.wall_friction=body"));
  EXPECT_FALSE(from_cache("--set contacts.dem.wall_friction=body --set contacts.dem.law.mu_bp=0.6"));
  EXPECT_TRUE(from_cache("--set contacts.dem.wall_friction=body --set contacts.dem.law.mu_bp=0.6"));
}

TEST(DemScenes, ABedFileIsHandedFromOneLawToAnother) {
  // One poured bed stepped under two laws: `bed_file` takes the viscous
  // law's bed for a history run (its own pour packs differently), and
  // refuses a file poured for another bed, naming the field that differs.
  const std::string dir = temp_dir("bedfile"), cache = dir + "/cache";
  const std::string file = dir + "/bed.yaml";
  std::ofstream(file) << bed_scene(8, 5);
  const CliRun a = run(file, "", dir, cache);
  ASSERT_EQ(a.rc, 0) << a.out;
  const std::string bed = text(a.summary, "bed_cache_file");
  ASSERT_FALSE(bed.empty()) << a.summary;

  const std::string history = "--set contacts.dem.law.tangential=history";
  const CliRun own = run(file, history + " --set contacts.dem.cache=false", dir, cache);
  ASSERT_EQ(own.rc, 0) << own.out;
  ASSERT_NE(number(own.summary, "packing_fraction"), number(a.summary, "packing_fraction"))
      << "the two laws pour the same bed: this test would not tell a handed bed from a poured one";

  const CliRun b = run(file, history + " --set contacts.dem.bed_file=" + bed, dir, cache);
  ASSERT_EQ(b.rc, 0) << b.out;
  EXPECT_EQ(text(b.summary, "bed"), "file") << b.summary;
  EXPECT_EQ(number(b.summary, "packing_fraction"), number(a.summary, "packing_fraction"));
  EXPECT_EQ(number(b.summary, "particles"), number(a.summary, "particles"));
  // the viscous law poured it; the run steps it with history
  EXPECT_NE(text(b.summary, "bed_file_law").find("gamma_t_coef="), std::string::npos) << b.summary;
  EXPECT_NE(b.summary.find("tangential=history"), std::string::npos) << b.summary;

  const CliRun other = run(file, "--set contacts.dem.seed=2 --set contacts.dem.bed_file=" + bed, dir, cache);
  EXPECT_NE(other.rc, 0);
  EXPECT_NE(other.out.find("bed_file"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("seed: the file's 1, this run's 2"), std::string::npos) << other.out;

  const CliRun missing = run(file, "--set contacts.dem.bed_file=" + dir + "/no_such_bed.bin", dir, cache);
  EXPECT_NE(missing.rc, 0);
  EXPECT_NE(missing.out.find("no_such_bed.bin"), std::string::npos) << missing.out;
}
