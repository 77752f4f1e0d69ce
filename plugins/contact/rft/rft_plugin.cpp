#include "rft_plugin.h"

#include <scincus/locomotion/robot.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace scincus::rft {

namespace {
int pieces(double extent, double max_piece) {
  return std::max(1, static_cast<int>(std::ceil(extent / max_piece - 1e-9)));
}
}  // namespace

double shape_height_m(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::Sphere: return 2 * s.radius_m;
    case ShapeKind::Box: return 2 * s.half_extents_m.z();
    case ShapeKind::SegmentPrism: return s.height_m;
  }
  return 0.0;
}

std::vector<BodyElement> plane_elements(const Shape& s, double el, bool cap_front, bool cap_back) {
  std::vector<BodyElement> out;
  double straight = 0.0, cap = 0.0;
  if (s.kind == ShapeKind::SegmentPrism) {
    straight = s.length_m;
    cap = 0.5 * s.width_m;
  } else if (s.kind == ShapeKind::Box) {
    straight = 2 * s.half_extents_m.x();
  } else {
    return out;  // a sphere has no axis
  }
  auto add = [&](double x0, double x1, int n, int cap_side) {
    for (int i = 0; i < n; ++i) {
      BodyElement e;
      e.position_m = Vec3(x0 + (x1 - x0) * (i + 0.5) / n, 0, 0);
      e.axis = Vec3::UnitX();
      e.size = (x1 - x0) / n;
      e.cap_side = cap_side;
      out.push_back(e);
    }
  };
  if (straight > 0) add(-0.5 * straight, 0.5 * straight, pieces(straight, el), 0);
  if (cap > 0 && cap_front) add(0.5 * straight, 0.5 * straight + cap, pieces(cap, el), 1);
  if (cap > 0 && cap_back) add(-0.5 * straight - cap, -0.5 * straight, pieces(cap, el), -1);
  return out;
}

std::vector<BodyElement> surface_elements(const Shape& s, double el) {
  std::vector<BodyElement> out;
  auto patch = [&](const Vec3& p, const Vec3& n, double a) {
    BodyElement e;
    e.position_m = p;
    e.normal = n;
    e.size = a;
    out.push_back(e);
  };
  // A rectangle centred at c, spanned by half vectors a and b, normal n.
  auto rect = [&](const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& n) {
    const int na = pieces(2 * a.norm(), el), nb = pieces(2 * b.norm(), el);
    const double area = 4 * a.norm() * b.norm() / (na * nb);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j)
        patch(c + a * (2.0 * (i + 0.5) / na - 1) + b * (2.0 * (j + 0.5) / nb - 1), n, area);
  };
  switch (s.kind) {
    case ShapeKind::Box: {
      const Vec3 h = s.half_extents_m;
      for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        for (double sign : {-1.0, 1.0}) {
          Vec3 n = Vec3::Zero(), a = Vec3::Zero(), b = Vec3::Zero();
          n[k] = sign;
          a[k1] = h[k1];
          b[k2] = h[k2];
          rect(n * h[k], a, b, n);
        }
      }
      break;
    }
    case ShapeKind::Sphere: {
      const double r = s.radius_m;
      const int nt = pieces(kPi * r, el);
      for (int i = 0; i < nt; ++i) {
        const double t0 = kPi * i / nt, t1 = kPi * (i + 1) / nt, tm = 0.5 * (t0 + t1);
        const int np = pieces(2 * kPi * r * std::sin(tm), el);
        const double area = r * r * (std::cos(t0) - std::cos(t1)) * 2 * kPi / np;
        for (int j = 0; j < np; ++j) {
          const double ph = 2 * kPi * (j + 0.5) / np;
          const Vec3 n(std::sin(tm) * std::cos(ph), std::sin(tm) * std::sin(ph), std::cos(tm));
          patch(r * n, n, area);
        }
      }
      break;
    }
    case ShapeKind::SegmentPrism: {
      const double L = s.length_m, r = 0.5 * s.width_m, hz = 0.5 * s.height_m;
      // Straight part: top, bottom, two sides.
      if (L > 0) {
        rect(Vec3(0, 0, hz), Vec3(0.5 * L, 0, 0), Vec3(0, r, 0), Vec3::UnitZ());
        rect(Vec3(0, 0, -hz), Vec3(0.5 * L, 0, 0), Vec3(0, r, 0), -Vec3::UnitZ());
        rect(Vec3(0, r, 0), Vec3(0.5 * L, 0, 0), Vec3(0, 0, hz), Vec3::UnitY());
        rect(Vec3(0, -r, 0), Vec3(0.5 * L, 0, 0), Vec3(0, 0, hz), -Vec3::UnitY());
      }
      // The two half discs: curved walls and their top and bottom faces.
      const int nt = pieces(kPi * r, el), nzl = pieces(2 * hz, el), nr = pieces(r, el);
      for (double end : {-1.0, 1.0}) {
        const double x0 = end * 0.5 * L;
        for (int i = 0; i < nt; ++i) {
          const double th = -0.5 * kPi + kPi * (i + 0.5) / nt;
          const Vec3 n(end * std::cos(th), std::sin(th), 0.0);
          for (int k = 0; k < nzl; ++k)
            patch(Vec3(x0, 0, 0) + r * n + Vec3(0, 0, -hz + 2 * hz * (k + 0.5) / nzl), n, kPi * r / nt * 2 * hz / nzl);
          for (int j = 0; j < nr; ++j) {
            const double r0 = r * j / nr, r1 = r * (j + 1) / nr, rm = 0.5 * (r0 + r1);
            const double area = 0.5 * (r1 * r1 - r0 * r0) * kPi / nt;
            for (double up : {-1.0, 1.0}) patch(Vec3(x0, 0, up * hz) + rm * n, Vec3(0, 0, up), area);
          }
        }
      }
      break;
    }
  }
  return out;
}

std::vector<ParamDecl> contact_param_decls() {
  return {
      string_param("medium", "media/study_beads_rft.yaml",
                   "RFT medium file (coefficients of the in-plane and/or surface law; format: plugin README)")
          .path(PathUse::Read),
      choice_param("law", "plane", {"plane", "surface"},
                   "plane: in-plane law per unit length (subsurface, Maladen et al. 2009 form); surface: 3D RFT "
                   "of Li, Zhang & Goldman 2013 on surface elements"),
      real_param("surface_z_m", 0.0, "m", "height of the medium's free surface; only what is below it feels the medium"),
      choice_param("depth_scaling", "linear", {"linear", "none"},
                   "plane law: forces proportional to depth (lithostatic; needs the medium's reference depth) "
                   "or independent of it; both scale with the immersed fraction of the body's height"),
      real_param("regularization_m_s", 2e-3, "m/s",
                 "below this speed an element's force ramps linearly to zero (a rate-independent law is "
                 "discontinuous at rest); sets the largest stable time step")
          .above(0),
      real_param("element_length_m", 0.005, "m", "largest element (plane law: length; surface law: patch side)")
          .above(0),
      choice_param("bodies", "all", {"all", "robot"}, "which World bodies feel the medium"),
      real_param("zeta", -1.0, "N cm^-3", "surface law: scale factor zeta (negative: the medium file's)"),
      real_param("dt_safety", 0.5, "1", "fraction of the explicit stability limit allowed as time step").range(0.01, 1),
      choice_param("integration", "implicit", {"implicit", "explicit"},
                   "plane law: each body's in-plane force is integrated linearly implicitly in its own velocity "
                   "(stable at any step) or applied explicitly (dt below the stability limit)"),
  };
}

RftContact::RftContact(const ParamSet& p) : p_(p) {}

void RftContact::setup(World& world) {
  medium_ = load_medium_param(p_, "medium");
  surface_ = p_.choice("law") == "surface";
  if (surface_ && !medium_.has_surface) throw p_.error("law", "medium '" + medium_.path + "' has no `surface` law");
  if (!surface_ && !medium_.has_plane) throw p_.error("law", "medium '" + medium_.path + "' has no `plane` law");
  if (p_.real("zeta") >= 0) medium_.surface.zeta = p_.real("zeta");
  surface_z_m_ = p_.real("surface_z_m");
  regularization_m_s_ = p_.real("regularization_m_s");
  depth_linear_ = !surface_ && p_.choice("depth_scaling") == "linear";
  implicit_ = !surface_ && p_.choice("integration") == "implicit";
  if (depth_linear_ && !(medium_.plane.reference_depth_m > 0))
    throw p_.error("depth_scaling", "linear depth scaling needs `plane.reference_depth_m` in medium '" +
                                        medium_.path + "' (or depth_scaling: none)");
  const double el = p_.real("element_length_m");
  const RobotInfo& robot = robot_info(world);
  const bool robot_only = p_.choice("bodies") == "robot";
  for (int b = 0; b < world.body_count(); ++b) {
    const BodyHandle h = world.body(b);
    int index = -1;
    for (size_t k = 0; k < robot.segments.size(); ++k)
      if (robot.segments[k] == h) index = static_cast<int>(k);
    if (robot_only && index < 0) continue;
    const Shape& shape = world.body_desc(h).shape;
    BodyModel m;
    m.handle = h;
    m.height_m = shape_height_m(shape);
    if (surface_) {
      m.elements = surface_elements(shape, el);
    } else {
      // Segments of a chain: joints at the ends facing a neighbour (joints[i]
      // links segments[i] and segments[i+1]); the head's front and the
      // tail's back, and any lone body's ends, are free and carry a cap.
      const int n = static_cast<int>(robot.segments.size());
      const bool front = index <= 0 || static_cast<int>(robot.joints.size()) < index;
      const bool back = index < 0 || index == n - 1 || static_cast<int>(robot.joints.size()) <= index;
      m.elements = plane_elements(shape, el, front, back);
    }
    if (!m.elements.empty()) bodies_.push_back(std::move(m));
  }
  if (bodies_.empty())
    throw p_.error("bodies", surface_ ? "no body of the scene to apply the medium to"
                                      : "no body with an axis (segment prism or box) to apply the in-plane law to");
  world.summary().set("rft_medium", medium_.path);
  world.summary().set("rft_law", surface_                ? "surface (Li, Zhang & Goldman 2013)"
                                 : medium_.has_caps ? "plane (Maladen et al. 2009 form), free caps: the medium's caps law"
                                                    : "plane (Maladen et al. 2009 form)");
}

double RftContact::max_stable_dt_s(const World& world) const {
  // Explicit forces from a law whose regularized slope is F/v_reg: a body of
  // mass m (moment I) stays stable while dt < m v_reg / F (I v_reg / sum F r^2).
  double limit = 1e300;
  if (implicit_) return limit;  // linearly implicit: no explicit stability limit
  for (const auto& m : bodies_) {
    const BodyDesc& d = world.body_desc(m.handle);
    if (d.kinematic) continue;
    double force = 0.0, moment = 0.0;
    for (const auto& e : m.elements) {
      double f;
      if (surface_) {
        // The largest |alpha| of the generic fit is about 1.1 zeta (N/cm^3);
        // the depth a body reaches is taken as its own height.
        f = 1.1 * medium_.surface.zeta * 1e6 * std::max(m.height_m, 1e-3) * e.size;
      } else {
        double depth_factor = 1.0;
        if (depth_linear_) {
          const double zc = world.body_pose(m.handle).position_m.z();
          depth_factor = std::max(1.0, (surface_z_m_ - zc) / medium_.plane.reference_depth_m);
        }
        const bool own_cap_law = e.cap_side != 0 && medium_.has_caps;
        f = (own_cap_law ? medium_.caps.max_force_N_m() : medium_.plane.max_force_N_m()) * depth_factor * e.size;
      }
      force += f;
      moment += f * e.position_m.head<2>().squaredNorm();
    }
    if (force > 0) limit = std::min(limit, d.mass_kg * regularization_m_s_ / force);
    const Vec3 inertia = d.inertia_kg_m2.squaredNorm() > 0 ? d.inertia_kg_m2 : Vec3::Zero();
    double iz = inertia.z();
    if (!(iz > 0) && d.shape.kind == ShapeKind::SegmentPrism) {
      const double lx = d.shape.length_m + d.shape.width_m, ly = d.shape.width_m;
      iz = d.mass_kg / 12.0 * (lx * lx + ly * ly);
    } else if (!(iz > 0) && d.shape.kind == ShapeKind::Box) {
      const Vec3 e2 = 2 * d.shape.half_extents_m;
      iz = d.mass_kg / 12.0 * (e2.x() * e2.x() + e2.y() * e2.y());
    } else if (!(iz > 0)) {
      iz = 0.4 * d.mass_kg * d.shape.radius_m * d.shape.radius_m;
    }
    if (moment > 0) limit = std::min(limit, iz * regularization_m_s_ / moment);
  }
  return p_.real("dt_safety") * limit;
}

namespace {
double body_inertia_z(const BodyDesc& d) {
  if (d.inertia_kg_m2.squaredNorm() > 0) return d.inertia_kg_m2.z();
  // The kernel's: a segment prism as the box of its overall plan.
  if (d.shape.kind == ShapeKind::SegmentPrism) {
    const double lx = d.shape.length_m + d.shape.width_m, ly = d.shape.width_m;
    return d.mass_kg / 12.0 * (lx * lx + ly * ly);
  }
  if (d.shape.kind == ShapeKind::Box) {
    const Vec3 e = 2 * d.shape.half_extents_m;
    return d.mass_kg / 12.0 * (e.x() * e.x() + e.y() * e.y());
  }
  return 0.4 * d.mass_kg * d.shape.radius_m * d.shape.radius_m;
}
}  // namespace

void RftContact::body_wrench(const BodyModel& m, const Pose& pose, const Vec3& v0, const Vec3& w, Vec3& force,
                             Vec3& torque) const {
  const double reg = regularization_m_s_;
  force.setZero();
  torque.setZero();
  for (const auto& e : m.elements) {
    const Vec3 r = pose.orientation * e.position_m;
    const Vec3 x = pose.position_m + r;
    const Vec3 v = v0 + w.cross(r);
    Vec3 f = Vec3::Zero();
    if (surface_) {
      f = medium_.surface.force(pose.orientation * e.normal, v, surface_z_m_ - x.z(), e.size, reg);
    } else {
      // Immersed part of the body's height at this element (upright bodies).
      const double h = m.height_m;
      const double d_top = std::max(0.0, surface_z_m_ - (x.z() + 0.5 * h));
      const double d_bot = std::max(0.0, surface_z_m_ - (x.z() - 0.5 * h));
      if (!(d_bot > 0)) continue;
      double factor;
      if (h <= 0) factor = 1.0;
      else if (depth_linear_) factor = 0.5 * (d_bot * d_bot - d_top * d_top) / (h * medium_.plane.reference_depth_m);
      else factor = (d_bot - d_top) / h;
      const Vec3 axis = pose.orientation * e.axis;
      Eigen::Vector2d a2(axis.x(), axis.y());
      if (a2.norm() < 1e-9) continue;  // axis vertical: no in-plane law
      const Eigen::Vector2d vh(v.x(), v.y());
      const Eigen::Vector2d f2 = e.cap_side != 0 && medium_.has_caps ? medium_.caps.force(vh, e.cap_side * a2, reg)
                                                                    : medium_.plane.force(vh, a2, reg);
      f = factor * e.size * Vec3(f2.x(), f2.y(), 0.0);
    }
    force += f;
    torque += r.cross(f);
  }
}

void RftContact::apply_forces(World& world) {
  const double dt = world.dt_s();
  for (const auto& m : bodies_) {
    const Pose pose = world.body_pose(m.handle);
    const Vec3 v0 = world.body_linear_velocity(m.handle), w = world.body_angular_velocity(m.handle);
    Vec3 force, torque;
    body_wrench(m, pose, v0, w, force, torque);
    const BodyDesc& d = world.body_desc(m.handle);
    if (implicit_ && !d.kinematic) {
      // Linearly implicit Euler in the body's own in-plane velocity q = (vx,
      // vy, wz): (M - dt dW/dq) dq = dt W, so the force applied is
      // W_eff = (I - dt (dW/dq) M^-1)^-1 W; the Jacobian by central
      // differences of the element sums. The joints add mass the body does
      // not see here, which only damps the correction further.
      const double mass = d.mass_kg, iz = body_inertia_z(d);
      const Eigen::Vector3d W(force.x(), force.y(), torque.z());
      Eigen::Matrix3d J;
      const double hv = 1e-3 * std::max(regularization_m_s_, v0.head<2>().norm());
      const double lever = std::max(1e-3, std::sqrt(iz / mass));
      for (int k = 0; k < 3; ++k) {
        Vec3 va = v0, vb = v0, wa = w, wb = w;
        const double h = k < 2 ? hv : hv / lever;
        if (k < 2) { va[k] += h; vb[k] -= h; } else { wa.z() += h; wb.z() -= h; }
        Vec3 fa, ta, fb, tb;
        body_wrench(m, pose, va, wa, fa, ta);
        body_wrench(m, pose, vb, wb, fb, tb);
        J.col(k) = Eigen::Vector3d(fa.x() - fb.x(), fa.y() - fb.y(), ta.z() - tb.z()) / (2 * h);
      }
      const Eigen::Matrix3d Minv = Eigen::Vector3d(1 / mass, 1 / mass, 1 / iz).asDiagonal();
      const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - dt * J * Minv;
      const Eigen::Vector3d We = A.fullPivLu().solve(W);
      if (We.allFinite()) {
        force.x() = We.x();
        force.y() = We.y();
        torque.z() = We.z();
      }
    }
    world.add_central_force(m.handle, force);
    world.add_torque(m.handle, torque);
    max_force_N_ = std::max(max_force_N_, force.norm());
  }
}

void RftContact::finish(World& world) { world.summary().set("rft_max_body_force_N", max_force_N_); }

}  // namespace scincus::rft

SCINCUS_PLUGIN_LIBRARY(rft) {
  using namespace scincus;
  PluginInfo info{
      kind::kContact, "rft", "1.0",
      "granular resistive force theory on World bodies: in-plane law (subsurface) or 3D surface law",
      rft::contact_param_decls(),
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<rft::RftContact>(p); }};
  info.outputs = {
      summary_key("rft_medium", "", "the RFT medium file used"),
      summary_key("rft_law", "",
                  "which law: surface (Li, Zhang & Goldman 2013) or plane (Maladen et al. 2009 form), and whether the "
                  "free end caps had the medium's own caps law"),
      summary_key("rft_max_body_force_N", "N", "largest force the medium put on one body in a step"),
  };
  registry.add(std::move(info));
}
