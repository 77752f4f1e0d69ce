// The accelerometer on the sphere intruder: a head-on hit of the study's
// intruder (6.35 cm, 385 g) on one free DEM particle, no gravity. The peak
// specific force must equal the peak of the law's force from an independent
// RK4 integration of the same contact (reduced mass of ball and particle),
// divided by the ball's mass and g.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

const char* kScene = R"(name: accel_hit
params:
  v: 1.0
world:
  dt_s: 1.0e-6
  duration_s: 0.0015
  gravity_m_s2: [0, 0, 0]
robot:
  type: sphere_intruder
  position_m: [0.05, 0.05, 0]
  surface_z_m: 0.05293
  impact_speed_m_s: ${v}
  gap_m: 1.0e-5
contacts:
  dem:
    units: m
    container: [0.1, 0.1, 0]
    walls: none
    particles:
      - {position_m: [0.05, 0.05, 0.05], diameter_m: 0.00587}
sensors:
  accelerometer: {rate_hz: 0}
)";

double number(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\"");
  if (p == std::string::npos) return NAN;
  return std::strtod(json.c_str() + json.find(':', p) + 1, nullptr);
}

// peak of F = k x^1.5 + G x' x^0.5 (clamped >= 0) for m x'' = -F from x' = v
double rk4_peak_force(double m, double v) {
  const double k = 2e5, G = 5, h = 1e-9;
  auto F = [&](double x, double xd) { return x > 0 ? std::max(0.0, k * x * std::sqrt(x) + G * xd * std::sqrt(x)) : 0.0; };
  double x = 0, xd = v, peak = 0;
  for (int s = 0; s < 10000000; ++s) {
    auto a = [&](double xx, double vv) { return -F(xx, vv) / m; };
    const double k1x = xd, k1v = a(x, xd);
    const double k2x = xd + 0.5 * h * k1v, k2v = a(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
    const double k3x = xd + 0.5 * h * k2v, k3v = a(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
    const double k4x = xd + h * k3v, k4v = a(x + h * k3x, xd + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    peak = std::max(peak, F(x, xd));
    if (x < 0) break;
  }
  return peak;
}

}  // namespace

TEST(Accelerometer, PeakSpecificForceOfAHeadOnHitMatchesRk4) {
  const std::string dir = std::string(SCINCUS_BINARY_DIR) + "/test-tmp/accel-" + std::to_string(getpid());
  std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str());
  std::ofstream(dir + "/scene.yaml") << kScene;
  // the last case: a world step of 4e-6 s with 4 DEM sub-steps (the body
  // moves kinematically inside the step; its force is the sub-step average)
  struct Case { double v; const char* extra; };
  for (const Case c : {Case{0.5, ""}, Case{2.0, ""}, Case{2.0, "--set world.dt_s=4e-6 --set contacts.dem.substeps=4"}}) {
    const double v = c.v;
    char cmd[2048];
    std::snprintf(cmd, sizeof cmd, "'%s' run '%s/scene.yaml' --set v=%g %s --out '%s/out' --quiet > '%s/log' 2>&1",
                  SCINCUS_EXE, dir.c_str(), v, c.extra, dir.c_str(), dir.c_str());
    const int st = std::system(cmd);
    std::ifstream lg(dir + "/log");
    std::stringstream log;
    log << lg.rdbuf();
    ASSERT_EQ(WEXITSTATUS(st), 0) << log.str();
    std::ifstream f(dir + "/out/summary.json");
    std::stringstream s;
    s << f.rdbuf();
    const std::string json = s.str();
    const double mb = 0.385, mp = 1060 * M_PI / 6 * std::pow(0.00587, 3);
    const double mu = mb * mp / (mb + mp);
    const double expect = rk4_peak_force(mu, v) / (mb * 9.81);
    EXPECT_NEAR(number(json, "peak_acceleration_g"), expect, 0.01 * expect) << c.extra << json;
    // no prepared bed: no surface, no penetration depth
    EXPECT_NE(json.find("\"penetration_depth_m\": null"), std::string::npos) << json;
    // the series: upward specific force while touching, zero before
    std::ifstream csv(dir + "/out/series/accelerometer.csv");
    std::string header, line;
    std::getline(csv, header);
    EXPECT_NE(header.find("az_g"), std::string::npos);
    double max_az = 0;
    while (std::getline(csv, line)) {
      double t, z, vz, ax, ay, az;
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &t, &z, &vz, &ax, &ay, &az) == 6) max_az = std::max(max_az, az);
    }
    EXPECT_NEAR(max_az, expect, 0.01 * expect) << c.extra;
  }
}
