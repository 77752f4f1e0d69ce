// The RFT force laws: the in-plane law of Maladen et al. (2009) and the 3D
// RFT of Li, Zhang & Goldman (2013).
#include <gtest/gtest.h>

#include <cmath>

#include "rft_test_law.h"

#include "contact/rft/rft_law.h"

using namespace scincus;
using namespace scincus::rft;

namespace {
PlaneLaw sample_law() { return test::sample_granular_law(); }
const double kDeg = kPi / 180.0;
}  // namespace

TEST(PlaneLaw, MovingAlongItsAxisFeelsOnlyAParallelForce) {
  const PlaneLaw law = sample_law();
  for (double heading : {0.0, 0.7, -2.1}) {
    const Eigen::Vector2d t(std::cos(heading), std::sin(heading));
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector2d f = law.force(sign * 0.3 * t, t, 0.0);
      const Eigen::Vector2d n(-t.y(), t.x());
      EXPECT_NEAR(f.dot(n), 0.0, 1e-12);
      // Opposes the motion with F_par(0) = C_F + C_L.
      EXPECT_NEAR(f.dot(t), -sign * (40.0 + 60.0), 1e-9);
    }
  }
}

TEST(PlaneLaw, BroadsideFeelsOnlyAPerpendicularForce) {
  const PlaneLaw law = sample_law();
  const Eigen::Vector2d t(std::cos(0.4), std::sin(0.4)), n(-t.y(), t.x());
  const Eigen::Vector2d f = law.force(0.2 * n, t, 0.0);
  EXPECT_NEAR(f.dot(t), 0.0, 1e-12);
  // F_perp(90) = C_S gamma / sqrt(1 + gamma^2) + C_F.
  EXPECT_NEAR(f.dot(n), -(200.0 * 2.5 / std::sqrt(1 + 2.5 * 2.5) + 40.0), 1e-9);
}

TEST(PlaneLaw, HandValuesAtThirtyDegrees) {
  const PlaneLaw law = sample_law();
  // psi = 30 deg: F_par = 40 cos 30 + 60 (1 - 1/2); tan beta0 = 1.25.
  EXPECT_NEAR(law.f_par(30 * kDeg), 40 * std::sqrt(3.0) / 2 + 30, 1e-12);
  EXPECT_NEAR(law.f_perp(30 * kDeg), 200 * 1.25 / std::sqrt(1 + 1.25 * 1.25) + 20, 1e-12);
}

TEST(PlaneLaw, RateIndependentOddAndRegularized) {
  const PlaneLaw law = sample_law();
  const Eigen::Vector2d t(1, 0);
  const Eigen::Vector2d v(0.03, -0.05);
  const Eigen::Vector2d f1 = law.force(v, t, 0.0), f2 = law.force(10 * v, t, 0.0);
  EXPECT_NEAR((f1 - f2).norm(), 0.0, 1e-12);                // speed does not matter
  EXPECT_NEAR((law.force(-v, t, 0.0) + f1).norm(), 0.0, 1e-12);  // odd in v
  EXPECT_NEAR((law.force(v, -t, 0.0) - f1).norm(), 0.0, 1e-12);  // the axis has no direction
  // Below the regularization speed the force ramps linearly.
  const double s = v.norm();
  EXPECT_NEAR((law.force(v, t, 2 * s) - 0.5 * f1).norm(), 0.0, 1e-12);
  EXPECT_EQ(law.force(Eigen::Vector2d::Zero(), t, 0.0).norm(), 0.0);
}

TEST(PlaneLaw, IsotropicWhenOnlyCF) {
  PlaneLaw law;
  law.C_F_N_m = 7.0;
  const Eigen::Vector2d t(1, 0);
  for (double psi : {0.0, 20.0, 45.0, 80.0, 90.0}) {
    const Eigen::Vector2d v(std::cos(psi * kDeg), std::sin(psi * kDeg));
    const Eigen::Vector2d f = law.force(v, t, 0.0);
    EXPECT_NEAR((f + 7.0 * v).norm(), 0.0, 1e-12) << psi;
  }
}

TEST(Li2013, GenericCoefficientsAsPublished) {
  const Li2013Coefficients c = Li2013Coefficients::generic();
  // [m + 1][n]
  EXPECT_EQ(c.A[1][0], 0.206);
  EXPECT_EQ(c.A[2][0], 0.169);
  EXPECT_EQ(c.B[2][1], 0.212);
  EXPECT_EQ(c.B[1][1], 0.358);
  EXPECT_EQ(c.B[0][1], 0.055);
  EXPECT_EQ(c.C[2][1], -0.124);
  EXPECT_EQ(c.C[1][1], 0.253);
  EXPECT_EQ(c.C[0][1], 0.007);
  EXPECT_EQ(c.D[2][0], 0.088);
}

TEST(Li2013, AlphaAgainstHandValues) {
  // alpha_z = A00 + A10 cos 2b + B11 sin(2b + g) + B01 sin g + B-11 sin(-2b + g)
  // alpha_x = C11 cos(2b + g) + C01 cos g + C-11 cos(-2b + g) + D10 sin 2b
  struct Point { double beta, gamma, ax, az; };
  const Point points[] = {
      // Horizontal plate intruded vertically: the normalisation alpha_z = 1.
      {0.0, kPi / 2, 0.0, 0.206 + 0.169 + 0.212 + 0.358 + 0.055},
      // Horizontal plate extracted.
      {0.0, -kPi / 2, 0.0, 0.206 + 0.169 - 0.212 - 0.358 - 0.055},
      // Horizontal plate dragged horizontally.
      {0.0, 0.0, -0.124 + 0.253 + 0.007, 0.206 + 0.169},
      // beta = 45 deg, horizontal motion: 0.206 + 0.212 - 0.055; 0.253 + 0.088.
      {kPi / 4, 0.0, 0.341, 0.363},
      // Vertical plate, horizontal motion: cos 2b = -1, sin(+-pi) = 0.
      {-kPi / 2, 0.0, 0.124 + 0.253 - 0.007, 0.206 - 0.169},
      // beta = -60 deg, gamma = 30 deg (worked by hand, see the comment above).
      {-kPi / 3, kPi / 6, 0.866025403784 * (0.253 - 0.007 - 0.088), 0.206 - 0.0845 - 0.212 + 0.179 + 0.0275},
  };
  for (const Point& p : points) {
    const Eigen::Vector2d a = alpha_li2013(p.beta, p.gamma);
    EXPECT_NEAR(a.x(), p.ax, 1e-9) << "beta " << p.beta << " gamma " << p.gamma;
    EXPECT_NEAR(a.y(), p.az, 1e-9) << "beta " << p.beta << " gamma " << p.gamma;
  }
}

TEST(Li2013, MirrorSymmetryAndPeriodicity) {
  // Mirroring the x axis maps (beta, gamma) to (-beta, pi - gamma): alpha_z
  // is unchanged, alpha_x changes sign. A plate is the same after a turn of
  // pi: period pi in beta.
  for (int i = -6; i <= 6; ++i) {
    for (int j = -12; j <= 12; ++j) {
      const double b = i * kPi / 12, g = j * kPi / 12;
      const Eigen::Vector2d a = alpha_li2013(b, g), m = alpha_li2013(-b, kPi - g), p = alpha_li2013(b + kPi, g);
      EXPECT_NEAR(m.y(), a.y(), 1e-12);
      EXPECT_NEAR(m.x(), -a.x(), 1e-12);
      EXPECT_NEAR((p - a).norm(), 0.0, 1e-12);
    }
  }
  // A vertical plate moving horizontally gets the same stress from either
  // side (beta = +-pi/2).
  EXPECT_NEAR((alpha_li2013(kPi / 2, 0.3) - alpha_li2013(-kPi / 2, 0.3)).norm(), 0.0, 1e-12);
}

TEST(Li2013, PlateAngles) {
  // Downward motion: gamma = pi/2; upward: -pi/2; toward -x: 0; toward +x: pi.
  EXPECT_NEAR(li2013_plate_angles(Eigen::Vector2d(0, -1), Eigen::Vector2d(0, -1)).y(), kPi / 2, 1e-12);
  EXPECT_NEAR(li2013_plate_angles(Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 1)).y(), -kPi / 2, 1e-12);
  EXPECT_NEAR(li2013_plate_angles(Eigen::Vector2d(-1, 0), Eigen::Vector2d(-1, 0)).y(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(li2013_plate_angles(Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0)).y()), kPi, 1e-12);
  // Both sides of a plate have the same beta.
  const Eigen::Vector2d n(std::sin(0.3), std::cos(0.3));
  EXPECT_NEAR(li2013_plate_angles(n, Eigen::Vector2d(-1, 0)).x(), 0.3, 1e-12);
  EXPECT_NEAR(li2013_plate_angles(-n, Eigen::Vector2d(-1, 0)).x(), 0.3, 1e-12);
}

TEST(SurfaceLaw, VerticalIntrusionAndExtractionOfAHorizontalPlate) {
  SurfaceLaw law;
  law.zeta = 0.5;
  const double depth = 0.02, area = 1e-4;
  // Bottom face moving down: alpha_z = zeta * 1 N/cm^3 = 0.5e6 N/m^3, upward.
  const Eigen::Vector3d down = law.force(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, -0.1), depth, area, 0.0);
  EXPECT_NEAR(down.z(), 0.5e6 * depth * area, 1e-9);
  EXPECT_NEAR(down.head<2>().norm(), 0.0, 1e-12);
  // Top face moving up: alpha_z = 0.375 - 0.625 = -0.25 (a downward pull).
  const Eigen::Vector3d up = law.force(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0.1), depth, area, 0.0);
  EXPECT_NEAR(up.z(), -0.25 * 0.5e6 * depth * area, 1e-9);
  // A trailing face feels nothing; above the surface nothing either.
  EXPECT_EQ(law.force(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, -0.1), depth, area, 0.0).norm(), 0.0);
  EXPECT_EQ(law.force(-Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, -0.1), -0.01, area, 0.0).norm(), 0.0);
}

TEST(SurfaceLaw, BroadsideFaceOpposesTheMotionAndMirrors) {
  SurfaceLaw law;
  const double depth = 0.05, area = 2e-4;
  // A vertical face leading a horizontal motion: alpha_x = 0.124 + 0.253 - 0.007
  // against the motion, alpha_z = 0.206 - 0.169 (a little lift).
  for (double heading : {0.0, 1.0, 2.5}) {
    const Eigen::Vector3d u(std::cos(heading), std::sin(heading), 0);
    const Eigen::Vector3d f = law.force(u, 0.1 * u, depth, area, 0.0);
    EXPECT_NEAR(f.dot(u), -0.370e6 * depth * area, 1e-6);
    EXPECT_NEAR(f.z(), 0.037e6 * depth * area, 1e-6);
    // Nothing sideways.
    EXPECT_NEAR((f - f.dot(u) * u - f.z() * Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);
  }
  // Mirror: a face tilted toward the motion, moving +x, mirrors the same face
  // tilted the other way moving -x.
  const Eigen::Vector3d n(std::sin(0.6), 0, -std::cos(0.6));
  const Eigen::Vector3d v(0.1, 0, -0.03);
  const Eigen::Vector3d f = law.force(n, v, depth, area, 0.0);
  const Eigen::Vector3d fm = law.force(Eigen::Vector3d(-n.x(), 0, n.z()), Eigen::Vector3d(-v.x(), 0, v.z()), depth, area, 0.0);
  EXPECT_NEAR(fm.x(), -f.x(), 1e-9);
  EXPECT_NEAR(fm.z(), f.z(), 1e-9);
  EXPECT_GT(f.z(), 0.0);  // the underside of a ski tip: lift
  EXPECT_LT(f.x(), 0.0);  // against the motion
}

TEST(SurfaceLaw, GrazingFacesCountHalfSoAThinPlateIsOnePlate) {
  SurfaceLaw law;
  const double depth = 0.03, area = 1e-4;
  const Eigen::Vector3d v(-0.1, 0, 0);  // toward -x: gamma = 0 in the fit's frame
  const Eigen::Vector3d both = law.force(Eigen::Vector3d::UnitZ(), v, depth, area, 0.0) +
                               law.force(-Eigen::Vector3d::UnitZ(), v, depth, area, 0.0);
  const Eigen::Vector2d a = alpha_li2013(0.0, 0.0);
  EXPECT_NEAR(both.x(), a.x() * 1e6 * depth * area, 1e-9);
  EXPECT_NEAR(both.z(), a.y() * 1e6 * depth * area, 1e-9);
}
