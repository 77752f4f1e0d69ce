#include "rft_law.h"

#include <algorithm>
#include <cmath>

namespace scincus::rft {

namespace {
// Elements whose normal is within this angle of perpendicular to the motion
// fade in linearly (so a body sliding over its own bottom face does not switch
// its support on and off with the sign of a tiny vertical velocity).
constexpr double kTrailingRampRad = 5.0 * kPi / 180.0;
// 1 N/cm^3 in N/m^3.
constexpr double kNcm3 = 1e6;
}  // namespace

double PlaneLaw::f_par(double psi) const {
  return C_F_N_m * std::cos(psi) + C_L_N_m * (1.0 - std::sin(psi));
}

double PlaneLaw::f_perp(double psi) const {
  const double s = std::sin(psi);
  const double tb = gamma * s;  // tan(beta0)
  const double sin_beta0 = tb / std::sqrt(1.0 + tb * tb);
  return C_S_N_m * sin_beta0 + C_F_N_m * s;
}

AxisMotion axis_motion(const Eigen::Vector2d& v, const Eigen::Vector2d& axis) {
  AxisMotion m;
  m.t = axis.normalized();
  m.n = Eigen::Vector2d(-m.t.y(), m.t.x());
  m.speed = v.norm();
  if (!(m.speed > 0)) return m;
  m.c = v.dot(m.t) / m.speed;
  m.s = v.dot(m.n) / m.speed;
  m.psi = std::atan2(std::abs(m.s), std::abs(m.c));
  return m;
}

Eigen::Vector2d PlaneLaw::force(const Eigen::Vector2d& v, const Eigen::Vector2d& axis, double reg) const {
  const AxisMotion m = axis_motion(v, axis);
  if (!(m.speed > 0)) return Eigen::Vector2d::Zero();
  // Each component opposes the velocity's component along its direction; at
  // psi = 90 deg F_par = 0 and at psi = 0 F_perp = 0, so the signs never jump.
  const double fp = f_par(m.psi) * (m.c >= 0 ? 1.0 : -1.0);
  const double fn = f_perp(m.psi) * (m.s >= 0 ? 1.0 : -1.0);
  return -speed_ramp(m.speed, reg) * (fp * m.t + fn * m.n);
}

double PlaneLaw::max_force_N_m() const {
  double best = 0.0;
  for (int k = 0; k <= 90; ++k) {
    const double psi = k * kPi / 180.0;
    best = std::max(best, std::hypot(f_par(psi), f_perp(psi)));
  }
  return best;
}

Li2013Coefficients Li2013Coefficients::generic() {
  Li2013Coefficients c;
  // [m + 1][n]
  c.A[1][0] = 0.206;   // A00
  c.A[2][0] = 0.169;   // A10
  c.B[2][1] = 0.212;   // B11
  c.B[1][1] = 0.358;   // B01
  c.B[0][1] = 0.055;   // B-11
  c.C[2][1] = -0.124;  // C11
  c.C[1][1] = 0.253;   // C01
  c.C[0][1] = 0.007;   // C-11
  c.D[2][0] = 0.088;   // D10
  return c;
}

Eigen::Vector2d alpha_li2013(double beta, double gamma, const Li2013Coefficients& c) {
  double az = 0.0, ax = 0.0;
  for (int m = -1; m <= 1; ++m) {
    for (int n = 0; n <= 1; ++n) {
      // 2 pi (m beta / pi + n gamma / (2 pi))
      const double arg = 2.0 * m * beta + n * gamma;
      const double ca = std::cos(arg), sa = std::sin(arg);
      az += c.A[m + 1][n] * ca + c.B[m + 1][n] * sa;
      ax += c.C[m + 1][n] * ca + c.D[m + 1][n] * sa;
    }
  }
  return Eigen::Vector2d(ax, az);
}

Eigen::Vector2d li2013_plate_angles(const Eigen::Vector2d& normal, const Eigen::Vector2d& velocity) {
  // Velocity direction -(cos gamma, sin gamma).
  const double gamma = std::atan2(-velocity.y(), -velocity.x());
  // Plate angle: the normal is +-(sin beta, cos beta); both sides of a plate
  // have the same beta.
  const Eigen::Vector2d n = normal.normalized();
  double beta = std::asin(std::clamp(n.x(), -1.0, 1.0));
  if (n.y() < 0) beta = -beta;
  return Eigen::Vector2d(beta, gamma);
}

Eigen::Vector3d SurfaceLaw::force(const Eigen::Vector3d& normal, const Eigen::Vector3d& v, double depth_m,
                                  double area_m2, double reg) const {
  const double speed = v.norm();
  if (!(speed > 0) || !(depth_m > 0) || !(area_m2 > 0)) return Eigen::Vector3d::Zero();
  // Leading side: weight 1 for n.v/|v| >= sin(ramp), 0 below -sin(ramp),
  // linear between: a grazing face (n.v = 0) counts half, so the two faces of
  // a thin plate moving in its own plane add up to one plate, as Li et al.
  // measured it (beta = 0, gamma = 0).
  const double nv = normal.dot(v) / speed;
  const double lead = std::clamp(0.5 + 0.5 * nv / std::sin(kTrailingRampRad), 0.0, 1.0);
  if (!(lead > 0)) return Eigen::Vector3d::Zero();
  // The vertical plane of the motion; its x axis points against the
  // horizontal motion (so gamma stays in [-pi/2, pi/2]).
  Eigen::Vector3d u(v.x(), v.y(), 0.0);
  double uh = u.norm();
  if (uh <= 1e-12 * speed) {
    // Vertical motion: any vertical plane gives the same force for the normal's
    // in-plane part; take the one containing the normal.
    u = Eigen::Vector3d(normal.x(), normal.y(), 0.0);
    if (u.norm() <= 1e-12) u = Eigen::Vector3d::UnitX();
    uh = 0.0;
  }
  const Eigen::Vector3d x_axis = -u.normalized();
  const Eigen::Vector2d v_plane(v.dot(x_axis), v.z());
  const Eigen::Vector2d n_plane(normal.dot(x_axis), normal.z());
  const double projected = n_plane.norm();
  if (projected <= 1e-9) return Eigen::Vector3d::Zero();
  const Eigen::Vector2d angles = li2013_plate_angles(n_plane, v_plane);
  const Eigen::Vector2d alpha = zeta * kNcm3 * alpha_li2013(angles.x(), angles.y(), coefficients);
  const double scale = lead * speed_ramp(speed, reg) * depth_m * area_m2 * projected;
  return scale * (alpha.x() * x_axis + alpha.y() * Eigen::Vector3d::UnitZ());
}

}  // namespace scincus::rft
