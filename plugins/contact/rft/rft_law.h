#pragma once
// Granular resistive force theory (RFT): the force laws (docs/model.md §7).
//
// Two laws, both rate independent (granular drag depends on the direction of
// an element's motion, not on its speed):
//
// 1. The in-plane law for subsurface swimming (PlaneLaw): force per unit length
//    on a slender element moving in the horizontal plane, as functions of the
//    angle psi in [0, pi/2] between the element's velocity and its axis.
//    Fit form of Maladen, Ding, Li & Goldman, Science 325, 314 (2009),
//    supplementary text, for a rod dragged through glass beads:
//
//        F_perp(psi) = C_S sin(beta0) + C_F sin(psi),   tan(beta0) = gamma sin(psi)
//        F_par(psi)  = C_F cos(psi) + C_L (1 - sin(psi))
//
//    C_S, C_F, C_L in N/m (per unit length of the element), gamma
//    dimensionless. F_par opposes the velocity's component along the axis and
//    F_perp its component across it. At psi = 0 (motion along the axis) the
//    force is F_par(0) = C_F + C_L along the axis only; at psi = 90 deg
//    (broadside) F_perp(90) = C_S gamma / sqrt(1 + gamma^2) + C_F across only.
//    C_S = C_L = 0 is isotropic Coulomb-like drag of magnitude C_F.
//
// 2. The 3D RFT of Li, Zhang & Goldman, Science 339, 1408 (2013), for
//    intrusion at the surface: a small plate element of area dA at depth |z|
//    below the surface, with plate angle beta in [-pi/2, pi/2] and velocity
//    angle gamma in [-pi, pi], feels the stresses sigma_{x,z} = alpha_{x,z} |z|
//    on its leading surface, with the published discrete Fourier fits
//
//        alpha_z = sum_{m=-1..1} sum_{n=0..1} A_mn cos(2 pi (m beta/pi + n gamma/(2 pi)))
//                                           + B_mn sin(2 pi (m beta/pi + n gamma/(2 pi)))
//        alpha_x = sum_{m=-1..1} sum_{n=0..1} C_mn cos(...) + D_mn sin(...)
//
//    (the argument is 2 m beta + n gamma), generic coefficients (N/cm^3)
//    A00 = 0.206, A10 = 0.169, B11 = 0.212, B01 = 0.358, B-11 = 0.055,
//    C11 = -0.124, C01 = 0.253, C-11 = 0.007, D10 = 0.088, all others 0,
//    multiplied by the medium's scale factor zeta (alpha = zeta * alpha_generic;
//    the generic fit has alpha_z(0, pi/2) = 1, so zeta is the medium's vertical
//    penetration resistance per unit depth of a horizontal plate, in N/cm^3).
//
//    Angle conventions (those of the published fits; see alpha_li2013 and
//    li2013_plate_angles): in the vertical plane of the element's motion, with
//    x the horizontal axis of that plane and z up, the velocity direction is
//    v/|v| = -(cos gamma, sin gamma): gamma = pi/2 is downward intrusion,
//    gamma = -pi/2 extraction, gamma = 0 horizontal motion toward -x. beta is
//    the plate's angle in that plane (beta = 0 horizontal, +-pi/2 vertical),
//    positive when the plate's leading face, seen along the motion, faces
//    downward (the underside of a ski tip). The stress on the element is
//    (alpha_x, alpha_z) * |z| in (x, z). The fit is periodic in beta with
//    period pi and in gamma with period 2 pi, and mirror symmetric:
//    alpha_z(-beta, pi - gamma) = alpha_z(beta, gamma),
//    alpha_x(-beta, pi - gamma) = -alpha_x(beta, gamma).
#include <Eigen/Core>
#include <scincus/math.h>
#include <string>
#include <vector>

namespace scincus::rft {

/// A velocity in the plane against an element's axis: the unit axis t, its
/// normal n (z x t), the speed, the direction cosines c = v.t/|v| and
/// s = v.n/|v|, and psi = atan(|s| / |c|) in [0, pi/2]. (speed 0: c = s = 0.)
struct AxisMotion {
  Eigen::Vector2d t, n;
  double speed = 0.0, c = 0.0, s = 0.0, psi = 0.0;
};
AxisMotion axis_motion(const Eigen::Vector2d& velocity, const Eigen::Vector2d& axis);

/// In-plane law, Maladen et al. (2009) fit form. Per unit length (N/m).
struct PlaneLaw {
  double C_S_N_m = 0.0;
  double C_F_N_m = 0.0;
  double C_L_N_m = 0.0;
  double gamma = 1.0;
  /// Depth below the surface of the element's centre at which the
  /// coefficients hold (m); 0 when unknown. Used for depth scaling.
  double reference_depth_m = 0.0;

  /// Force magnitudes at psi in [0, pi/2] (N/m).
  double f_par(double psi_rad) const;
  double f_perp(double psi_rad) const;

  /// Force per unit length (N/m) on an element with unit axis `axis` moving
  /// with velocity `velocity` (both in the horizontal plane). Below
  /// `regularization_m_s` the force ramps linearly to zero with the speed
  /// (a rate-independent law is discontinuous at rest); 0: no ramp.
  Eigen::Vector2d force(const Eigen::Vector2d& velocity, const Eigen::Vector2d& axis,
                        double regularization_m_s) const;

  /// The largest force per unit length the law gives at any angle (N/m).
  double max_force_N_m() const;
};

/// The 3D RFT coefficients of Li, Zhang & Goldman (2013), N/cm^3. Index
/// [m + 1][n] for m in -1..1, n in 0..1.
struct Li2013Coefficients {
  double A[3][2] = {};
  double B[3][2] = {};
  double C[3][2] = {};
  double D[3][2] = {};
  static Li2013Coefficients generic();
};

/// alpha_x, alpha_z (N/cm^3, before the factor zeta) at plate angle beta and
/// velocity angle gamma (radians; the fit's own domain is beta in
/// [-pi/2, pi/2], gamma in [-pi, pi], other values are taken periodically).
Eigen::Vector2d alpha_li2013(double beta_rad, double gamma_rad,
                             const Li2013Coefficients& c = Li2013Coefficients::generic());

/// Plate and velocity angles of the published fit for a surface element with
/// outward unit normal `normal_xz` and velocity `velocity_xz`, both given in
/// a vertical plane (x horizontal, z up) of which the velocity is the
/// in-plane part. Returns (beta, gamma); gamma in [-pi/2, pi/2] when the
/// plane's x axis points against the horizontal motion, as here.
Eigen::Vector2d li2013_plate_angles(const Eigen::Vector2d& normal_xz, const Eigen::Vector2d& velocity_xz);

/// 3D RFT surface law: the generic (or given) Fourier fit scaled by zeta.
struct SurfaceLaw {
  double zeta = 1.0;  // scale factor of the medium (1: the generic medium)
  Li2013Coefficients coefficients = Li2013Coefficients::generic();

  /// Force (N) on a surface element of area `area_m2` with outward unit
  /// normal `normal` (3D, world, z up) moving with `velocity` at `depth_m`
  /// below the surface (<= 0: no force). Only the leading side feels the
  /// medium: weight 1 where n.v/|v| >= sin 5 deg, 0 where <= -sin 5 deg,
  /// linear between, so a grazing element (the bottom of a body sliding
  /// horizontally) counts half and the two faces of a thin plate moving in
  /// its plane make one plate, as measured. The element's stress is taken in the
  /// vertical plane of its velocity with the normal projected on that plane
  /// (area scaled by the projection's length). Below `regularization_m_s` the
  /// force ramps linearly with the speed.
  Eigen::Vector3d force(const Eigen::Vector3d& normal, const Eigen::Vector3d& velocity, double depth_m,
                        double area_m2, double regularization_m_s) const;
};

/// The regularization ramp: min(1, speed / v_reg) (1 when v_reg <= 0).
inline double speed_ramp(double speed_m_s, double regularization_m_s) {
  if (!(regularization_m_s > 0)) return speed_m_s > 0 ? 1.0 : 0.0;
  return speed_m_s >= regularization_m_s ? 1.0 : speed_m_s / regularization_m_s;
}

}  // namespace scincus::rft
