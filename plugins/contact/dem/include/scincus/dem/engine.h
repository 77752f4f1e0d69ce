#pragma once
// Scincus DEM engine: the whole particle loop as a template over a pair law.
//
//   Engine<Law>   neighbour lists, contact forces (particle-particle,
//                 particle-wall, particle-body), symplectic integration.
//   LawPluginT<Law>  a "dem_law" plugin that builds Engine<Law>.
//
// Design (see ../../../README.md for the measurements behind it):
//  * Each particle's state is one record of 10 doubles (x y z r vx vy vz wx
//    wy wz), so the pair kernel reaches a neighbour's whole state in two
//    cache lines with three 4-wide loads; particles are re-sorted by cell
//    at every neighbour rebuild, so neighbours are close in memory.
//  * Cell grid (cell >= 2 r_max + skin) -> Verlet half list with a skin; the
//    list is rebuilt when any particle has moved more than skin/2 since the
//    last build (checked every step inside the integration loop).
//  * The half list is split by particle ranges, one range per thread; each
//    thread computes its pairs in blocks of kBlock: gather into small arrays,
//    a branch-free (SIMD) loop evaluates the law, then a scalar scatter adds
//    to the thread's own force buffer. Buffers are summed in a fixed order in
//    the integration loop: results are bit-identical for a given thread count
//    and equal to round-off across thread counts.
//  * Integration: symplectic (semi-implicit) Euler, v += dt F/m; x += dt v;
//    w += dt T/I (spheres: orientation is not needed). Wall contacts are
//    folded into the integration loop.
//  * Friction lever arm: the contact point is the middle of the overlap, at
//    distance (r - delta/2) from each centre (as LAMMPS); with it, pair and
//    body contacts conserve angular momentum exactly.
//  * Contact history (laws with `tangential_spring`, when `Law::history(p)`):
//    an elastic tangential displacement xi per contact (Cundall-Strack).
//    Pair contacts keep xi beside the pair list; at a rebuild each new pair
//    finds its xi in the last build's lists, by the two particles' memory
//    indices before the re-sort (the sort's permutation; the old lists are
//    held only during the rebuild), so xi survives re-sorting and is
//    independent of the thread count. A checkpoint keeps the touching pairs'
//    xi by particle id (the smaller id first, xi as that particle's
//    displacement relative to the other), counting-sorted by that id for the
//    first rebuild after a load. Wall contacts keep xi (in-plane components) per
//    particle and wall, but only for the particles within reach of that wall
//    when the list was built (no other can touch it before the next rebuild):
//    a compact record list, laid out again at each rebuild. Body contacts
//    keep xi per body, sorted by particle id.
//
// Compile with -O3 -fno-math-errno (g++ vectorises sqrt only then) and OpenMP.
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "scincus/error.h"
#include "types.h"

namespace scincus::dem {

namespace detail {

// Four doubles as one value (the GCC/Clang vector extension): the pair
// kernel's loads from the particle records, at any 8-byte alignment.
typedef double Vec4 __attribute__((vector_size(32), aligned(8), may_alias));

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Rotation matrix (row-major) of a unit quaternion w, x, y, z.
inline void quat_to_matrix(const double q[4], double m[9]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  m[0] = 1 - 2 * (y * y + z * z); m[1] = 2 * (x * y - w * z);     m[2] = 2 * (x * z + w * y);
  m[3] = 2 * (x * y + w * z);     m[4] = 1 - 2 * (x * x + z * z); m[5] = 2 * (y * z - w * x);
  m[6] = 2 * (x * z - w * y);     m[7] = 2 * (y * z + w * x);     m[8] = 1 - 2 * (x * x + y * y);
}

// q advanced by a rotation of angular velocity w (world frame) over time t.
inline void quat_advance(const double q[4], const double w[3], double t, double out[4]) {
  const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double ang = wn * t;
  if (ang < 1e-300) {
    for (int k = 0; k < 4; ++k) out[k] = q[k];
    return;
  }
  const double s = std::sin(0.5 * ang) / wn, c = std::cos(0.5 * ang);
  const double dw = c, dx = w[0] * s, dy = w[1] * s, dz = w[2] * s;
  // out = d * q
  out[0] = dw * q[0] - dx * q[1] - dy * q[2] - dz * q[3];
  out[1] = dw * q[1] + dx * q[0] + dy * q[3] - dz * q[2];
  out[2] = dw * q[2] - dx * q[3] + dy * q[0] + dz * q[1];
  out[3] = dw * q[3] + dx * q[2] - dy * q[1] + dz * q[0];
  const double n = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
  for (int k = 0; k < 4; ++k) out[k] /= n;
}

// Signed distance from a point (body frame) to a body's surface and the
// outward unit normal there (body frame). Negative inside.
inline double shape_distance(const BodyState& b, const double p[3], double n[3]) {
  if (b.shape == 0) {  // sphere
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (d > 0) {
      n[0] = p[0] / d; n[1] = p[1] / d; n[2] = p[2] / d;
    } else {
      n[0] = 0; n[1] = 0; n[2] = 1;
    }
    return d - b.radius;
  }
  if (b.shape == 1) {  // box
    double q[3], outside2 = 0, inside_max = -std::numeric_limits<double>::infinity();
    int inside_axis = 2;
    for (int k = 0; k < 3; ++k) {
      q[k] = std::fabs(p[k]) - b.half[k];
      if (q[k] > 0) outside2 += q[k] * q[k];
      if (q[k] > inside_max) { inside_max = q[k]; inside_axis = k; }
    }
    if (outside2 > 0) {
      const double d = std::sqrt(outside2);
      for (int k = 0; k < 3; ++k) n[k] = (q[k] > 0 ? std::copysign(q[k], p[k]) : 0.0) / d;
      return d;
    }
    n[0] = n[1] = n[2] = 0;
    n[inside_axis] = p[inside_axis] >= 0 ? 1.0 : -1.0;
    return inside_max;
  }
  // segment prism: 2D stadium (segment along x of length L, radius w/2) x slab |z| <= h/2
  const double hl = 0.5 * b.length, rr = 0.5 * b.width, hh = 0.5 * b.height;
  const double sx = std::clamp(p[0], -hl, hl);
  const double ex = p[0] - sx, ey = p[1];
  const double rho = std::sqrt(ex * ex + ey * ey);
  double ux, uy;  // radial unit vector in plan
  if (rho > 0) {
    ux = ex / rho; uy = ey / rho;
  } else {
    ux = 0; uy = p[1] >= 0 ? 1.0 : -1.0;
  }
  const double dr = rho - rr;
  const double dz = std::fabs(p[2]) - hh;
  const double sz = p[2] >= 0 ? 1.0 : -1.0;
  if (dr > 0 && dz > 0) {
    const double d = std::sqrt(dr * dr + dz * dz);
    n[0] = ux * dr / d; n[1] = uy * dr / d; n[2] = sz * dz / d;
    return d;
  }
  if (dr >= dz) {
    n[0] = ux; n[1] = uy; n[2] = 0;
    return dr;
  }
  n[0] = 0; n[1] = 0; n[2] = sz;
  return dz;
}

// Half extents of a body's axis-aligned bounding box in the world frame.
inline void shape_aabb_half(const BodyState& b, const double m[9], double h[3]) {
  if (b.shape == 0) {
    h[0] = h[1] = h[2] = b.radius;
    return;
  }
  double l[3];
  if (b.shape == 1) {
    l[0] = b.half[0]; l[1] = b.half[1]; l[2] = b.half[2];
  } else {
    l[0] = 0.5 * (b.length + b.width); l[1] = 0.5 * b.width; l[2] = 0.5 * b.height;
  }
  for (int r = 0; r < 3; ++r)
    h[r] = std::fabs(m[3 * r]) * l[0] + std::fabs(m[3 * r + 1]) * l[1] + std::fabs(m[3 * r + 2]) * l[2];
}

}  // namespace detail

namespace detail {
// A law that declares `tangential_spring` can run the history model.
template <class Law, class = void>
struct HasTangentialSpring : std::false_type {};
template <class Law>
struct HasTangentialSpring<Law, std::void_t<decltype(Law::tangential_spring(
                                    std::declval<const typename Law::Params&>(), 0.0,
                                    std::declval<double&>(), std::declval<double&>()))>> : std::true_type {};

template <class Law>
bool uses_history(const typename Law::Params& p) {
  if constexpr (HasTangentialSpring<Law>::value) return Law::history(p);
  return false;
}
}  // namespace detail

/// One scalar contact with contact history (walls, bodies): xi (in/out) is
/// the contact's tangential displacement, carried into the current tangent
/// plane (its length kept), advanced by the slip over dt, and reset so the
/// spring's force is mu F_n while sliding. Same conventions as scalar_contact.
template <class Law>
inline bool scalar_contact_history(const typename Law::Params& p, double delta, const double n[3],
                                   const double lever[3], const double vrel[3], double reff, double meff,
                                   double mu, double dt, double xi[3], double F[3], double T[3]) {
  if (!(delta > 0)) {
    xi[0] = xi[1] = xi[2] = 0;
    return false;
  }
  const double vn_sep = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  double fn, unused_gt;
  Law::normal(p, delta, -vn_sep, reff, meff, fn, unused_gt);
  fn = fn > 0 ? fn : 0;
  const double vt[3] = {vrel[0] - vn_sep * n[0], vrel[1] - vn_sep * n[1], vrel[2] - vn_sep * n[2]};
  const double xn = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
  const double m0 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  for (int k = 0; k < 3; ++k) xi[k] -= xn * n[k];
  const double m1 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  const double keep = m1 > 0 ? std::sqrt(m0 / m1) : 0.0;
  for (int k = 0; k < 3; ++k) xi[k] = xi[k] * keep + dt * vt[k];
  double kt, gth;
  Law::tangential_spring(p, delta, kt, gth);
  double ft[3] = {-(kt * xi[0] + gth * vt[0]), -(kt * xi[1] + gth * vt[1]), -(kt * xi[2] + gth * vt[2])};
  const double ftm = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  const double fc = mu * fn;
  if (ftm > fc) {
    const double s = fc / ftm;
    for (int k = 0; k < 3; ++k) {
      ft[k] *= s;
      xi[k] = -(ft[k] + gth * vt[k]) / kt;
    }
  }
  for (int k = 0; k < 3; ++k) F[k] = fn * n[k] + ft[k];
  detail::cross(lever, F, T);
  return true;
}

namespace detail {
/// A body moving kinematically for t seconds with its velocities.
inline void advance_body(BodyState& b, double t) {
  for (int k = 0; k < 3; ++k) b.pos[k] += b.v[k] * t;
  double q[4];
  quat_advance(b.q, b.w, t, q);
  for (int k = 0; k < 4; ++k) b.q[k] = q[k];
}

/// A particle against a body: where they touch, in world coordinates.
struct BodyContactPoint {
  double pl[3];     // particle centre in the body frame
  double delta;     // overlap (m), > 0
  double n[3];      // unit normal, from the body toward the particle
  double lever[3];  // contact point minus particle centre: -(r - delta/2) n
  double rb[3];     // contact point minus the body's centre of mass
  double vrel[3];   // particle's contact point velocity relative to the body's
};

/// The contact of a particle (centre x, velocity v, angular velocity w,
/// radius r) with body b (rotation matrix m, body to world) at the body's
/// current pose; false when they do not overlap. The same geometry for every
/// engine that couples a bed to the World's bodies (the dem and lammps_bed
/// contact plugins).
inline bool body_contact_point(const BodyState& b, const double m[9], const double x[3], const double v[3],
                               const double w[3], double r, BodyContactPoint& c) {
  const double rel[3] = {x[0] - b.pos[0], x[1] - b.pos[1], x[2] - b.pos[2]};
  // body frame: m^T rel
  c.pl[0] = m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2];
  c.pl[1] = m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2];
  c.pl[2] = m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2];
  double nl[3];
  const double dist = shape_distance(b, c.pl, nl) + b.inset;
  c.delta = r - dist;
  if (!(c.delta > 0)) return false;
  c.n[0] = m[0] * nl[0] + m[1] * nl[1] + m[2] * nl[2];
  c.n[1] = m[3] * nl[0] + m[4] * nl[1] + m[5] * nl[2];
  c.n[2] = m[6] * nl[0] + m[7] * nl[1] + m[8] * nl[2];
  const double a = r - 0.5 * c.delta;
  for (int k = 0; k < 3; ++k) c.lever[k] = -a * c.n[k];
  double vp[3], vb[3];
  cross(w, c.lever, vp);
  for (int k = 0; k < 3; ++k) c.rb[k] = x[k] + c.lever[k] - b.pos[k];
  cross(b.w, c.rb, vb);
  for (int k = 0; k < 3; ++k) c.vrel[k] = v[k] + vp[k] - b.v[k] - vb[k];
  return true;
}
}  // namespace detail

/// One scalar contact (walls, bodies): the law's force on the particle.
/// n: unit normal pointing toward the particle; lever: contact point minus
/// particle centre; vrel: velocity of the particle's contact point relative
/// to the other surface's. Returns false when delta <= 0.
template <class Law>
inline bool scalar_contact(const typename Law::Params& p, double delta, const double n[3],
                           const double lever[3], const double vrel[3], double reff, double meff,
                           double mu, double F[3], double T[3]) {
  if (!(delta > 0)) return false;
  const double vn_sep = vrel[0] * n[0] + vrel[1] * n[1] + vrel[2] * n[2];
  double fn, gt;
  Law::normal(p, delta, -vn_sep, reff, meff, fn, gt);
  fn = fn > 0 ? fn : 0;
  const double vt[3] = {vrel[0] - vn_sep * n[0], vrel[1] - vn_sep * n[1], vrel[2] - vn_sep * n[2]};
  const double vtn = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
  const double ft = std::min(mu * fn, gt * vtn);
  const double s = ft / std::max(vtn, 1e-300);
  for (int k = 0; k < 3; ++k) F[k] = fn * n[k] - s * vt[k];
  detail::cross(lever, F, T);
  return true;
}

namespace detail {
// A law may declare `static std::string describe_without_bodies(const Params&)`:
// its description without the parameters of particle-body contacts.
template <class Law, class = void>
struct DescribesWithoutBodies : std::false_type {};
template <class Law>
struct DescribesWithoutBodies<
    Law, std::void_t<decltype(Law::describe_without_bodies(std::declval<const typename Law::Params&>()))>>
    : std::true_type {};
}  // namespace detail

template <class Law>
class Engine final : public EngineBase {
 public:
  using Params = typename Law::Params;
  static constexpr int kBlock = 64;

  Engine(const EngineConfig& config, const Params& params)
      : cfg_(config), p_(params), history_(detail::uses_history<Law>(params)) {
    set_threads(config.threads);
  }
  Engine(const Engine&) = delete;  // the columns point into this engine's own state_
  Engine& operator=(const Engine&) = delete;

  /// True when contacts carry tangential history (the law's history model).
  bool history() const { return history_; }

  const char* law_name() const override { return Law::kName; }
  std::string law_description() const override { return Law::describe(p_) + slip_text(); }
  std::string bed_law_description() const override {
    if constexpr (detail::DescribesWithoutBodies<Law>::value) {
      if (!cfg_.wall_friction_body) return Law::describe_without_bodies(p_) + slip_text();
    }
    return Law::describe(p_) + slip_text();  // a law without the hook: every parameter keys the bed
  }
  // Only the non-default slip is named, so the default's texts (and the bed
  // cache keys made from them) are unchanged.
  std::string slip_text() const { return cfg_.slip_at_full_radius ? " slip_velocity=full_radius" : ""; }
  const Params& params() const { return p_; }

  void set_sleep(const SleepConfig& sleep) override {
    if (sleep.speed_m_s > 0 && history_)
      throw InputError("sleeping particles are not available with tangential history (the sleepers' contact "
                       "history would be lost at a rebuild): use the viscous friction or no sleep");
    if (sleep.checks < 1 || sleep.check_every_steps < 1 || !(sleep.body_distance_m >= 0))
      throw InputError("sleeping particles: checks and check_every_steps must be at least 1, the body distance >= 0");
    sleep_ = sleep;
    if (sleep_.speed_m_s <= 0) std::fill(asleep_.begin(), asleep_.end(), std::uint8_t{0});
    need_rebuild_ = true;
  }
  void set_dt(double dt) override { cfg_.dt = dt; }
  double dt() const override { return cfg_.dt; }
  void set_gravity(const double g[3]) override { for (int k = 0; k < 3; ++k) cfg_.gravity[k] = g[k]; }
  void set_threads(int threads) override {
    nthreads_ = std::max(1, threads);
    need_rebuild_ = true;
  }
  void set_container(const Container& c) override {
    cfg_.container = c;
    need_rebuild_ = true;
    // A wall switched off loses its springs, one switched on starts without;
    // the walls kept on keep theirs.
    lay_out_wall_history([&](int i, int slot, int k) {
      const std::ptrdiff_t e = wall_record(i, slot);
      return e >= 0 ? wall_xi_[2 * e + k] : 0.0;
    });
  }
  int count() const override { return n_; }
  double time_s() const override { return time_; }

  void set_particles(const ParticleArrays& in) override {
    n_ = static_cast<int>(in.size());
    state_.reset(new double[state_size()]());
    bind_columns();
    const std::vector<double>* from[kStateStride] = {&in.x, &in.y, &in.z, &in.radius, &in.vx,
                                                     &in.vy, &in.vz, &in.wx, &in.wy, &in.wz};
    for (int c = 0; c < kStateStride; ++c)
      for (int i = 0; i < n_; ++i) state_[kStateStride * static_cast<std::size_t>(i) + c] = (*from[c])[i];
    id_ = in.id;
    if (static_cast<int>(id_.size()) != n_) {
      id_.resize(n_);
      for (int i = 0; i < n_; ++i) id_[i] = i;
    }
    rmax_ = 0;
    for (int i = 0; i < n_; ++i) rmax_ = std::max(rmax_, r_[i]);
    x0_.assign(3 * static_cast<std::size_t>(n_), 0.0);
    // A new particle set starts without contact history, and without the
    // last set's pairs: their indices are the old set's (what reads the
    // lists before the next rebuild, elastic_energy and particle_contacts,
    // would read past the new records).
    for (auto& l : lists_) { l.i.clear(); l.j.clear(); l.hx.clear(); l.hy.clear(); l.hz.clear(); }
    clear_wall_history();
    carry_pending_ = false;
    release_pair_carry();
    asleep_.assign(n_, 0);
    slow_checks_.assign(n_, 0);
    need_rebuild_ = true;
  }

  ParticleArrays particles() const override {
    ParticleArrays out;
    out.resize(n_);
    for (int i = 0; i < n_; ++i) {
      // id order when ids are a permutation of 0..n-1, else memory order
      const int k = (id_[i] >= 0 && id_[i] < n_) ? id_[i] : i;
      out.x[k] = x_[i]; out.y[k] = y_[i]; out.z[k] = z_[i]; out.radius[k] = r_[i];
      out.vx[k] = vx_[i]; out.vy[k] = vy_[i]; out.vz[k] = vz_[i];
      out.wx[k] = wx_[i]; out.wy[k] = wy_[i]; out.wz[k] = wz_[i];
      out.id[k] = id_[i];
    }
    return out;
  }

  void set_bodies(const std::vector<BodyState>& bodies) override {
    bodies_ = bodies;
    loads_.assign(bodies.size(), BodyLoad{});
    // the same bodies move on (their contacts keep their history); another set starts afresh
    if (body_xi_.size() != bodies.size()) {
      body_xi_.assign(bodies.size(), {});
      body_xi_next_.assign(bodies.size(), {});
    }
  }
  const std::vector<BodyLoad>& body_loads() const override { return loads_; }

  double contact_duration_s(double m_eff, double r_eff, double v) const override {
    return Law::contact_duration(p_, m_eff, r_eff, v);
  }

  BedView view() const override {
    BedView v;
    v.count = n_;
    v.stride = kStateStride;
    v.x = x_.p; v.y = y_.p; v.z = z_.p; v.radius = r_.p;
    v.vx = vx_.p; v.vy = vy_.p; v.vz = vz_.p;
    v.wx = wx_.p; v.wy = wy_.p; v.wz = wz_.p;
    v.id = id_.data();
    v.container = cfg_.container;
    v.density = cfg_.density;
    v.time_s = time_;
    return v;
  }

  ParticleContacts particle_contacts() const override {
    ParticleContacts out;
    const int n = n_;
    out.fx.assign(n, 0.0);
    out.fy.assign(n, 0.0);
    out.fz.assign(n, 0.0);
    out.count.assign(n, 0);
    if (n == 0) return out;
    auto add = [&](int i, const double F[3], double sign) {
      out.fx[i] += sign * F[0];
      out.fy[i] += sign * F[1];
      out.fz[i] += sign * F[2];
      ++out.count[i];
    };
    const double rho43pi = cfg_.density * (4.0 / 3.0) * M_PI;
    // History model: the pair springs by the pair's ids (smaller first, xi of
    // that particle relative to the other), as the last step left them.
    std::vector<PairXi> springs;
    const auto by_ids = [](const PairXi& a, const PairXi& b) { return a.a < b.a || (a.a == b.a && a.b < b.b); };
    if (history_) {
      if (carry_pending_) springs = carry_;  // loaded from a checkpoint, not in a list yet
      else for_each_pair_xi([&](const PairXi& e) { springs.push_back(e); });
      std::sort(springs.begin(), springs.end(), by_ids);
    }

    // Pairs: a grid of the current positions (the neighbour list may be
    // stale: built at other positions, or not yet built), cells at least one
    // largest diameter wide so that touching particles are in adjacent cells.
    const double cell = std::max(2 * rmax_, 1e-9), inv = 1.0 / cell;
    double lo[3], hi[3];
    extent_of_particles(lo, hi);
    int nc[3];
    for (int k = 0; k < 3; ++k) {
      if (!(hi[k] >= lo[k])) { lo[k] = 0; hi[k] = 0; }
      nc[k] = static_cast<int>(std::min((hi[k] - lo[k]) * inv, 1e6)) + 1;
    }
    // bounded cell count; particles beyond the last cell are clamped into it
    // (pairs within one cell of each other stay so)
    while (static_cast<double>(nc[0]) * nc[1] * nc[2] > std::max(64.0, 4.0 * n)) {
      int k = 0;
      for (int a = 1; a < 3; ++a) if (nc[a] > nc[k]) k = a;
      nc[k] = std::max(1, nc[k] / 2);
    }
    auto coord = [&](double v, int k) {
      const double c = std::floor((v - lo[k]) * inv);
      return c > 0 ? static_cast<int>(std::min(c, static_cast<double>(nc[k] - 1))) : 0;
    };
    const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
    std::vector<std::int32_t> start(ncell + 1, 0), order(n), cellof(n);
    for (int i = 0; i < n; ++i) {
      cellof[i] = (coord(x_[i], 0) * nc[1] + coord(y_[i], 1)) * nc[2] + coord(z_[i], 2);
      ++start[cellof[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
    {
      std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
      for (int i = 0; i < n; ++i) order[fill[cellof[i]]++] = i;
    }
    const double mu_pp = Law::mu_pp(p_);
    for (int i = 0; i < n; ++i) {
      const int c0 = coord(x_[i], 0), c1 = coord(y_[i], 1), c2 = coord(z_[i], 2);
      for (int e0 = std::max(0, c0 - 1); e0 <= std::min(nc[0] - 1, c0 + 1); ++e0)
        for (int e1 = std::max(0, c1 - 1); e1 <= std::min(nc[1] - 1, c1 + 1); ++e1)
          for (int e2 = std::max(0, c2 - 1); e2 <= std::min(nc[2] - 1, c2 + 1); ++e2) {
            const int c = (e0 * nc[1] + e1) * nc[2] + e2;
            for (int s = start[c]; s < start[c + 1]; ++s) {
              const int j = order[s];
              if (j <= i) continue;  // each pair once
              const double d[3] = {x_[i] - x_[j], y_[i] - y_[j], z_[i] - z_[j]};
              const double ri = r_[i], rj = r_[j], dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
              if (!(dist2 < (ri + rj) * (ri + rj))) continue;
              const double dist = std::sqrt(dist2), delta = ri + rj - dist;
              double nrm[3] = {0, 0, 1};  // toward i; coincident centres: any direction
              if (dist > 0) for (int k = 0; k < 3; ++k) nrm[k] = d[k] / dist;
              // the contact point is the middle of the overlap (lever arms r - delta/2)
              const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
              const double li[3] = {-ai * nrm[0], -ai * nrm[1], -ai * nrm[2]};
              const double wi[3] = {wx_[i], wy_[i], wz_[i]}, wj[3] = {wx_[j], wy_[j], wz_[j]};
              // the slip's levers: the torque's, or the full radii (EngineConfig::slip_at_full_radius)
              const double si = cfg_.slip_at_full_radius ? ri : ai, sj = cfg_.slip_at_full_radius ? rj : aj;
              const double vli[3] = {-si * nrm[0], -si * nrm[1], -si * nrm[2]};
              const double vlj[3] = {sj * nrm[0], sj * nrm[1], sj * nrm[2]};
              double ui[3], uj[3];
              detail::cross(wi, vli, ui);
              detail::cross(wj, vlj, uj);
              const double vrel[3] = {vx_[i] + ui[0] - vx_[j] - uj[0], vy_[i] + ui[1] - vy_[j] - uj[1],
                                      vz_[i] + ui[2] - vz_[j] - uj[2]};
              double reff = 0, meff = 0;  // as the pair kernel passes them
              if constexpr (Law::kNeedsPairProperties) {
                const double mi = rho43pi * ri * ri * ri, mj = rho43pi * rj * rj * rj;
                reff = ri * rj / (ri + rj);
                meff = mi * mj / (mi + mj);
              }
              double F[3] = {0, 0, 0}, T[3];
              bool done = false;
              if constexpr (detail::HasTangentialSpring<Law>::value) {
                if (history_) {
                  const bool i_first = id_[i] < id_[j];
                  const PairXi key{i_first ? id_[i] : id_[j], i_first ? id_[j] : id_[i], {0, 0, 0}};
                  const auto it = std::lower_bound(springs.begin(), springs.end(), key, by_ids);
                  double xi[3] = {0, 0, 0};
                  if (it != springs.end() && it->a == key.a && it->b == key.b)
                    for (int k = 0; k < 3; ++k) xi[k] = i_first ? it->xi[k] : -it->xi[k];
                  // dt = 0: the spring as it stands, not advanced by another step's slip
                  scalar_contact_history<Law>(p_, delta, nrm, li, vrel, reff, meff, mu_pp, 0.0, xi, F, T);
                  done = true;
                }
              }
              if (!done) scalar_contact<Law>(p_, delta, nrm, li, vrel, reff, meff, mu_pp, F, T);
              add(i, F, 1.0);
              add(j, F, -1.0);
            }
          }
    }

    // Container walls (slots and arguments as in integrate/wall).
    const Container& c = cfg_.container;
    const double muw = cfg_.wall_friction_body ? Law::mu_bp(p_) : Law::mu_pp(p_);
    struct WallPlane { int axis; double sign, plane; int slot; };
    std::vector<WallPlane> walls;
    if (c.floor) walls.push_back({2, 1.0, c.lo[2], 0});
    if (c.lid) walls.push_back({2, -1.0, c.hi[2], 1});
    if (c.side_x) { walls.push_back({0, 1.0, c.lo[0], 2}); walls.push_back({0, -1.0, c.hi[0], 3}); }
    if (c.side_y) { walls.push_back({1, 1.0, c.lo[1], 4}); walls.push_back({1, -1.0, c.hi[1], 5}); }
    for (int i = 0; i < n; ++i) {
      const double pos[3] = {x_[i], y_[i], z_[i]}, r = r_[i], w[3] = {wx_[i], wy_[i], wz_[i]};
      for (const WallPlane& wp : walls) {
        const double delta = r - wp.sign * (pos[wp.axis] - wp.plane);
        if (!(delta > 0)) continue;
        double nrm[3] = {0, 0, 0};
        nrm[wp.axis] = wp.sign;
        const double a = r - 0.5 * delta;
        const double lever[3] = {-a * nrm[0], -a * nrm[1], -a * nrm[2]};
        const double av = cfg_.slip_at_full_radius ? r : a;
        const double slip_lever[3] = {-av * nrm[0], -av * nrm[1], -av * nrm[2]};
        double u[3];
        detail::cross(w, slip_lever, u);
        const double vrel[3] = {vx_[i] + u[0], vy_[i] + u[1], vz_[i] + u[2]};
        const double m = rho43pi * r * r * r;
        double F[3] = {0, 0, 0}, T[3];
        bool done = false;
        if constexpr (detail::HasTangentialSpring<Law>::value) {
          if (history_) {
            double xi[3] = {0, 0, 0};
            const std::ptrdiff_t e = wall_record(i, wp.slot);  // none: the spring is zero
            if (e >= 0) {
              xi[(wp.axis + 1) % 3] = wall_xi_[2 * e];
              xi[(wp.axis + 2) % 3] = wall_xi_[2 * e + 1];
            }
            scalar_contact_history<Law>(p_, delta, nrm, lever, vrel, r, m, muw, 0.0, xi, F, T);
            done = true;
          }
        }
        if (!done) scalar_contact<Law>(p_, delta, nrm, lever, vrel, r, m, muw, F, T);
        add(i, F, 1.0);
      }
    }

    // Bodies (as body_forces, at their current pose): few, so every particle
    // is tried against each body's bounding box.
    const double mu_bp = Law::mu_bp(p_);
    for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
      const BodyState& b = bodies_[bi];
      double m[9], h[3];
      detail::quat_to_matrix(b.q, m);
      detail::shape_aabb_half(b, m, h);
      for (int i = 0; i < n; ++i) {
        const double rel[3] = {x_[i] - b.pos[0], y_[i] - b.pos[1], z_[i] - b.pos[2]};
        if (std::fabs(rel[0]) > h[0] + r_[i] || std::fabs(rel[1]) > h[1] + r_[i] || std::fabs(rel[2]) > h[2] + r_[i])
          continue;
        const double xp[3] = {x_[i], y_[i], z_[i]}, vp[3] = {vx_[i], vy_[i], vz_[i]},
                     wp[3] = {wx_[i], wy_[i], wz_[i]};
        detail::BodyContactPoint cpt;
        if (!detail::body_contact_point(b, m, xp, vp, wp, r_[i], cpt)) continue;
        const double delta = cpt.delta;
        const double* nrm = cpt.n;
        const double* lever = cpt.lever;
        const double* vrel = cpt.vrel;
        const double mp = rho43pi * r_[i] * r_[i] * r_[i];
        double F[3] = {0, 0, 0}, T[3];
        bool done = false;
        if constexpr (detail::HasTangentialSpring<Law>::value) {
          if (history_ && bi < body_xi_.size()) {
            double xi[3] = {0, 0, 0};
            const auto& prev = body_xi_[bi];
            const auto it = std::lower_bound(prev.begin(), prev.end(), id_[i],
                                             [](const BodyContactXi& e, std::int32_t id) { return e.id < id; });
            if (it != prev.end() && it->id == id_[i]) for (int k = 0; k < 3; ++k) xi[k] = it->xi[k];
            scalar_contact_history<Law>(p_, delta, nrm, lever, vrel, r_[i], mp, mu_bp, 0.0, xi, F, T);
            done = true;
          }
        }
        if (!done) scalar_contact<Law>(p_, delta, nrm, lever, vrel, r_[i], mp, mu_bp, F, T);
        add(i, F, 1.0);
      }
    }
    return out;
  }

  EngineStats stats() const override {
    EngineStats s;
    s.steps = steps_;
    s.rebuilds = rebuilds_;
    s.pair_forces_wall_s = wall_pairs_s_;
    s.body_contacts_wall_s = wall_bodies_s_;
    s.neighbor_rebuild_wall_s = wall_rebuild_s_;
    s.integration_wall_s = wall_integrate_s_;
    for (int i = 0; i < n_; ++i) s.asleep += asleep_[i];
    s.asleep_fraction_mean = sleep_check_count_ > 0 ? asleep_fraction_sum_ / sleep_check_count_ : 0.0;
    long long busiest = 0;
    for (const auto& l : lists_) {
      s.pairs += static_cast<long long>(l.i.size());
      busiest = std::max(busiest, static_cast<long long>(l.i.size()));
    }
    s.busiest_thread_pair_share = s.pairs > 0 ? static_cast<double>(busiest) / s.pairs : 0.0;
    double msum = 0;
    for (int i = 0; i < n_; ++i) {
      const double m = sphere_mass(cfg_.density, r_[i]);
      const double I = 0.4 * m * r_[i] * r_[i];
      const double v2 = vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i];
      const double w2 = wx_[i] * wx_[i] + wy_[i] * wy_[i] + wz_[i] * wz_[i];
      s.kinetic_trans_J += 0.5 * m * v2;
      s.kinetic_J += 0.5 * m * v2 + 0.5 * I * w2;
      s.potential_gravity_J -= m * (cfg_.gravity[0] * x_[i] + cfg_.gravity[1] * y_[i] + cfg_.gravity[2] * z_[i]);
      s.max_speed = std::max(s.max_speed, std::sqrt(v2));
      msum += m;
    }
    s.mean_mass = n_ ? msum / n_ : 0;
    s.elastic_J = elastic_energy();
    s.bytes = bytes();
    return s;
  }

  /// Sum of the law's elastic energy over pair and wall contacts (NaN when
  /// the law defines none). Diagnostic: O(pairs), serial.
  double elastic_energy() const {
    if constexpr (!Law::kHasElasticEnergy) {
      return std::numeric_limits<double>::quiet_NaN();
    } else {
      double e = 0;
      for (const auto& l : lists_)
        for (std::size_t k = 0; k < l.i.size(); ++k) {
          const int i = l.i[k], j = l.j[k];
          const double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
          const double d = r_[i] + r_[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
          if (d > 0) e += Law::elastic_energy(p_, d, r_[i] * r_[j] / (r_[i] + r_[j]));
        }
      const Container& c = cfg_.container;
      for (int i = 0; i < n_; ++i) {
        const double pos[3] = {x_[i], y_[i], z_[i]};
        auto add = [&](double d) { if (d > 0) e += Law::elastic_energy(p_, d, r_[i]); };
        if (c.floor) add(r_[i] - (pos[2] - c.lo[2]));
        if (c.lid) add(r_[i] - (c.hi[2] - pos[2]));
        if (c.side_x) { add(r_[i] - (pos[0] - c.lo[0])); add(r_[i] - (c.hi[0] - pos[0])); }
        if (c.side_y) { add(r_[i] - (pos[1] - c.lo[1])); add(r_[i] - (c.hi[1] - pos[1])); }
      }
      return e;
    }
  }

  /// Heap held by the engine's arrays (their capacities): every array it
  /// keeps, per particle, pair, contact, thread or body. Buffers that only a
  /// rebuild uses are released after it and count only while held.
  std::size_t bytes() const {
    std::size_t b = 0;
    const auto add = [&b](const auto& v) {
      b += v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type);
    };
    b += state_size() * sizeof(double);
    add(x0_);
    add(id_); add(cellof_); add(cell_start_); add(cell_awake_);
    add(lists_);
    for (const auto& l : lists_) { add(l.i); add(l.j); add(l.hx); add(l.hy); add(l.hz); }
    add(wall_near_); add(wall_at_); add(wall_xi_); add(wall_xi_set_);
    add(asleep_); add(slow_checks_); add(flags_tmp_);
    add(body_xi_); add(body_xi_next_);
    for (const auto& v : body_xi_) add(v);
    for (const auto& v : body_xi_next_) add(v);
    add(carry_); add(carry_start_);
    add(bufs_);
    for (const auto& f : bufs_) add(f.f);
    add(range_); add(bodies_); add(loads_); add(thread_max_); add(thread_bad_);
    return b;
  }

  void run(int steps) override {
    for (auto& l : loads_) l = BodyLoad{};
    for (int s = 0; s < steps; ++s) {
      if (sleeping() && steps_ % sleep_.check_every_steps == 0) need_rebuild_ = true;
      if (need_rebuild_) {
        const auto start = Clock::now();
        if (sleeping()) update_sleep();
        rebuild();
        wall_rebuild_s_ += seconds_between(start, Clock::now());
      }
      step_once(s);
    }
    if (steps > 0)
      for (auto& l : loads_)
        for (int k = 0; k < 3; ++k) {
          l.force[k] /= steps;
          l.torque[k] /= steps;
          l.end_force[k] /= steps;
          l.front_end_force[k] /= steps;
        }
    // Bodies move kinematically within the run: leave them at their end pose.
    for (auto& b : bodies_) advance_body(b, steps * cfg_.dt);
  }

  long long rebuilds() const { return rebuilds_; }

  void save_state(StateWriter& out) const override {
    out.value<std::int32_t>(n_);
    out.value(time_);
    out.value(steps_);
    out.value(rebuilds_);
    out.value(need_rebuild_);
    // one array per quantity, as the format has always been
    std::vector<double> column(n_);
    for (const Column* a : columns()) {
      for (int i = 0; i < n_; ++i) column[i] = (*a)[i];
      out.vector(column);
    }
    out.vector(x0_);
    out.vector(id_);
    if (sleeping()) {  // without sleep the state's format is unchanged
      out.vector(asleep_);
      out.vector(slow_checks_);
      out.value(sleep_check_count_);
      out.value(asleep_fraction_sum_);
    }
    if (history_) save_history(out);  // the viscous law's state format is unchanged
  }

  void load_state(StateReader& in) override {
    const auto n = in.value<std::int32_t>();
    const auto time = in.value<double>();
    const auto steps = in.value<long long>();
    const auto rebuilds = in.value<long long>();
    const bool need_rebuild = in.value<bool>();
    std::vector<double> arrays[11];
    for (auto& a : arrays) in.vector(a);
    std::vector<std::int32_t> id;
    in.vector(id);
    bool sizes_ok = n >= 0 && id.size() == static_cast<std::size_t>(n) &&
                    arrays[10].size() == 3 * static_cast<std::size_t>(n);
    for (int k = 0; k < 10; ++k) sizes_ok = sizes_ok && arrays[k].size() == static_cast<std::size_t>(n);
    if (!sizes_ok) throw InputError("DEM checkpoint: particle arrays of unequal length (corrupt)");
    // A state the engine itself never writes (non-finite, non-positive radius)
    // would reach the cell grid's float-to-int conversions: refused.
    bool values_ok = std::isfinite(time) && steps >= 0 && rebuilds >= 0;
    for (const auto& a : arrays)
      for (double v : a) values_ok = values_ok && std::isfinite(v);
    for (double r : arrays[3]) values_ok = values_ok && r > 0;
    if (!values_ok) throw InputError("DEM checkpoint: non-finite particle state or non-positive radius (corrupt)");
    ParticleArrays p;
    p.x.swap(arrays[0]); p.y.swap(arrays[1]); p.z.swap(arrays[2]); p.radius.swap(arrays[3]);
    p.vx.swap(arrays[4]); p.vy.swap(arrays[5]); p.vz.swap(arrays[6]);
    p.wx.swap(arrays[7]); p.wy.swap(arrays[8]); p.wz.swap(arrays[9]);
    p.id.swap(id);
    set_particles(p);  // memory order as saved: set_particles keeps it
    x0_.swap(arrays[10]);
    if (sleeping()) {
      std::vector<std::uint8_t> asleep, slow;
      in.vector(asleep);
      in.vector(slow);
      if (asleep.size() != static_cast<std::size_t>(n) || slow.size() != static_cast<std::size_t>(n))
        throw InputError("DEM checkpoint: sleep flags of another length than the particles (corrupt, or saved "
                         "without sleep)");
      asleep_.swap(asleep);
      slow_checks_.swap(slow);
      in.value(sleep_check_count_);
      in.value(asleep_fraction_sum_);
    }
    time_ = time;
    steps_ = steps;
    if (!need_rebuild) rebuild_list_at_reference();
    need_rebuild_ = need_rebuild;
    rebuilds_ = rebuilds;
    if (history_) load_history(in, need_rebuild);
  }

 private:
  struct PairList {
    std::vector<std::int32_t> i, j;
    std::vector<double> hx, hy, hz;  // history: xi of pair k (i's displacement relative to j); empty otherwise
  };
  // A touching pair's xi keyed by particle ids, a < b, xi of a relative to b.
  struct PairXi {
    std::int32_t a, b;
    double xi[3];
  };
  struct BodyContactXi {
    std::int32_t id;
    double xi[3];
  };
  struct ForceBuffer {
    int lo = 0, hi = 0;           // particle range [lo, hi) covered
    std::vector<double> f;        // 6 * (hi - lo): fx.., fy.., fz.., tx.., ty.., tz..
    double* comp(int c) { return f.data() + static_cast<std::size_t>(c) * (hi - lo); }
    bool covers(int i) const { return i >= lo && i < hi; }
    std::size_t stride() const { return static_cast<std::size_t>(hi - lo); }
    // particle i's fx; its other components follow at multiples of stride()
    double* entry(int i) { return f.data() + (i - lo); }
  };
  struct BodyFrame {
    double m[9];     // rotation body -> world
    double pos[3];
    double v[3], w[3];
  };

  static void advance_body(BodyState& b, double t) { detail::advance_body(b, t); }

  // ---- neighbour list -------------------------------------------------
  // Returns whether the sort kept the memory order (rebuild_list_at_reference).
  bool rebuild() {
    need_rebuild_ = false;
    ++rebuilds_;
    const int n = n_;
    // History: the springs go from the lists in use to the new ones by the
    // particles' memory indices before the sort (perm below), the lists in
    // use being kept until then; after a load, by ids from the checkpoint
    // (carry_). Either way the same spring reaches the same pair.
    PairCarry old;
    if (history_) {
      if (!carry_pending_ && lists_hold_springs()) {
        old.lists.swap(lists_);
        old.range = range_;
        old.index_by_owner(n);
      }
      carry_pending_ = false;
    }
    // grid from the particles' extent (clamped so the cell count stays bounded)
    const double cell = std::max(2 * rmax_ + cfg_.skin, 1e-9);
    // The rebuild's per-particle passes run on the engine's threads: a
    // rebuild comes every 20-40 steps and costs several steps' pair forces,
    // so left serial it held the second core idle for a tenth of a swim.
    // Each pass is a gather, a per-particle map or an exact min/max: the
    // same result at any thread count.
    const int T = nthreads_;
    double lo[3], hi[3];
    extent_of_particles(lo, hi);
    if (n == 0) for (int k = 0; k < 3; ++k) { lo[k] = 0; hi[k] = 0; }
    const double cap = std::max(64.0, 4.0 * n);
    int nc[3];
    for (int k = 0; k < 3; ++k) {
      if (!(hi[k] >= lo[k])) { lo[k] = 0; hi[k] = 0; }  // NaN: faults are caught in integration
      nc[k] = static_cast<int>(std::min((hi[k] - lo[k]) / cell, 1e6)) + 1;
    }
    // bound the cell count: clamp the tallest axis (particles far outside are clamped into edge cells)
    while (static_cast<double>(nc[0]) * nc[1] * nc[2] > cap) {
      int k = 0;
      for (int a = 1; a < 3; ++a) if (nc[a] > nc[k]) k = a;
      nc[k] = std::max(1, nc[k] / 2);
    }
    // axis order: slowest-varying = the axis with most cells (shortest forward reach)
    int ax[3] = {0, 1, 2};
    std::sort(ax, ax + 3, [&](int a, int b) { return nc[a] > nc[b] || (nc[a] == nc[b] && a < b); });
    for (int k = 0; k < 3; ++k) { glo_[k] = lo[k]; gnc_[k] = nc[k]; gax_[k] = ax[k]; }
    ginv_ = 1.0 / cell;
    const long long ncell = static_cast<long long>(nc[0]) * nc[1] * nc[2];
    // cellof_, perm and the sort's buffers serve this rebuild only: allocated
    // here, released at its end (not held between rebuilds).
    cell_start_.assign(ncell + 1, 0);
    cellof_.resize(n);
#pragma omp parallel for num_threads(T) schedule(static)
    for (int i = 0; i < n; ++i) cellof_[i] = cell_index(x_[i], y_[i], z_[i]);
    for (int i = 0; i < n; ++i) ++cell_start_[cellof_[i] + 1];
    for (long long c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    std::vector<std::int32_t> perm(n);  // stable counting sort: perm[new] = old
    {
      std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (int i = 0; i < n; ++i) perm[fill[cellof_[i]]++] = i;
    }
    permute_state(perm);
    if (sleeping())
      for (auto* a : {&asleep_, &slow_checks_}) permute_by(perm, *a, flags_tmp_);
    {
      std::vector<std::int32_t> t(n);
      permute_by(perm, id_, t);
      permute_by(perm, cellof_, t);
    }
#pragma omp parallel for num_threads(T) schedule(static)
    for (int i = 0; i < n; ++i) { x0_[3 * i] = x_[i]; x0_[3 * i + 1] = y_[i]; x0_[3 * i + 2] = z_[i]; }
    // the walls in reach of x0_, with their springs carried to the new order
    lay_out_wall_history([&](int k, int slot, int c) {
      const std::ptrdiff_t e = wall_record(perm[k], slot);
      return e >= 0 ? wall_xi_[2 * e + c] : 0.0;
    });

    // per-thread particle ranges and half lists
    lists_.resize(T);
    bufs_.resize(T);
    // the lists handed to the carry leave their sizes behind: a thread's share
    std::size_t size_hint = 0;
    for (const PairList& L : old.lists) size_hint += L.i.size();
    size_hint /= T;
    split_ranges_for_search();
    mark_awake_cells(ncell);
#pragma omp parallel num_threads(T)
    build_pairs(omp_get_thread_num(), size_hint);
    if (sleeping() && T > 1) resplit_lists_by_work();
#pragma omp parallel num_threads(T)
    {
      const int t = omp_get_thread_num();
      // the list is held until the next rebuild: no spare capacity from its growth
      lists_[t].i.shrink_to_fit();
      lists_[t].j.shrink_to_fit();
      if (history_) {
        if (old.range.empty()) apply_pair_history(t);
        else carry_pair_history(t, old, perm);
      }
      ForceBuffer& b = bufs_[t];
      b.lo = range_[t];
      int hi = range_[t + 1];
      for (auto j : lists_[t].j) hi = std::max(hi, j + 1);
      b.hi = hi;
      // Exactly sized (it is held until the next rebuild): resize's growth
      // would double it for a reach grown by a particle. Zero here; after
      // that the integration zeroes what it reads (see integrate).
      const std::size_t need = 6 * static_cast<std::size_t>(hi - b.lo);
      if (b.f.size() != need || b.f.capacity() != need) std::vector<double>(need).swap(b.f);
      else std::fill(b.f.begin(), b.f.end(), 0.0);
    }
    shared_end_.assign(T, 0);
    int reach = 0;  // 1 + the highest particle an earlier thread's buffer covers
    for (int t = 0; t < T; ++t) {
      shared_end_[t] = std::clamp(reach, range_[t], range_[t + 1]);
      reach = std::max(reach, bufs_[t].hi);
    }
    if (history_) release_pair_carry();
    std::vector<std::int32_t>().swap(cellof_);
    std::vector<std::uint8_t>().swap(cell_awake_);
    for (int k = 0; k < n; ++k)
      if (perm[k] != k) return false;
    return true;
  }

  // lo, hi := the particles' bounding box (inf, -inf when there are none;
  // a NaN coordinate is skipped, as std::min and std::max skip it).
  void extent_of_particles(double lo[3], double hi[3]) const {
    const int T = nthreads_, n = n_;
    std::vector<double> part(6 * static_cast<std::size_t>(T));
#pragma omp parallel num_threads(T)
    {
      const int t = omp_get_thread_num();
      double l[3], h[3];
      for (int k = 0; k < 3; ++k) { l[k] = std::numeric_limits<double>::infinity(); h[k] = -l[k]; }
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        l[0] = std::min(l[0], x_[i]); h[0] = std::max(h[0], x_[i]);
        l[1] = std::min(l[1], y_[i]); h[1] = std::max(h[1], y_[i]);
        l[2] = std::min(l[2], z_[i]); h[2] = std::max(h[2], z_[i]);
      }
      for (int k = 0; k < 3; ++k) { part[6 * t + k] = l[k]; part[6 * t + 3 + k] = h[k]; }
    }
    for (int k = 0; k < 3; ++k) { lo[k] = std::numeric_limits<double>::infinity(); hi[k] = -lo[k]; }
    for (int t = 0; t < T; ++t)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], part[6 * t + k]);
        hi[k] = std::max(hi[k], part[6 * t + 3 + k]);
      }
  }

  // a := a in the new order (a[k] = old a[perm[k]]), through buffer tmp.
  template <class V>
  void permute_by(const std::vector<std::int32_t>& perm, V& a, V& tmp) const {
    const int n = static_cast<int>(perm.size());
    tmp.resize(n);
#pragma omp parallel for num_threads(nthreads_) schedule(static)
    for (int k = 0; k < n; ++k) tmp[k] = a[perm[k]];
    a.swap(tmp);
  }

  // The particle records in the new order, through a copy held only here
  // (not zeroed first: every record is written).
  void permute_state(const std::vector<std::int32_t>& perm) {
    const int n = static_cast<int>(perm.size());
    std::unique_ptr<double[]> moved(new double[state_size()]);
#pragma omp parallel for num_threads(nthreads_) schedule(static)
    for (int k = 0; k < n; ++k) {
      const double* from = state_.get() + kStateStride * static_cast<std::size_t>(perm[k]);
      double* to = moved.get() + kStateStride * static_cast<std::size_t>(k);
      for (int c = 0; c < kStateStride; ++c) to[c] = from[c];
    }
    for (int c = 0; c < kStatePad; ++c) moved[kStateStride * static_cast<std::size_t>(n) + c] = 0.0;
    state_.swap(moved);
    bind_columns();
  }

  // With sleep: whether each cell holds an awake particle (build_pairs).
  void mark_awake_cells(long long ncell) {
    if (!sleeping()) return;
    cell_awake_.assign(ncell, 0);
    for (int i = 0; i < n_; ++i)
      if (!asleep_[i]) cell_awake_[cellof_[i]] = 1;
  }

  // Per-thread particle ranges for the neighbour search, contiguous in memory
  // (cell) order. Without sleep every particle costs about the same: equal
  // counts (and the steps keep this split). With sleep the search costs an
  // awake bead about 40 times a sleeper, which skips the cells where all
  // sleep (the one-thread profile of the full-size swim).
  void split_ranges_for_search() {
    const int T = nthreads_, n = n_;
    range_.assign(T + 1, 0);
    if (!sleeping() || T == 1) {
      for (int t = 0; t <= T; ++t) range_[t] = static_cast<int>((static_cast<long long>(n) * t) / T);
      return;
    }
    constexpr long long kAwakeWeight = 40, kAsleepWeight = 1;
    std::vector<long long> work(n);
    for (int i = 0; i < n; ++i) work[i] = asleep_[i] ? kAsleepWeight : kAwakeWeight;
    range_ = cut_at_equal_work(work);
  }

  // T + 1 range bounds that cut 0..n at equal shares of the summed work
  std::vector<int> cut_at_equal_work(const std::vector<long long>& work) const {
    const int T = nthreads_, n = static_cast<int>(work.size());
    long long total = 0;
    for (long long w : work) total += w;
    std::vector<int> cut(T + 1, n);
    cut[0] = 0;
    long long done = 0;
    int t = 1;
    for (int i = 0; i < n && t < T; ++i) {
      done += work[i];
      while (t < T && done * T >= total * t) cut[t++] = i + 1;
    }
    return cut;
  }

  // With sleep the step's work sits where the bed is awake (by the robot, at
  // one end of the cell order): equal counts left one thread nearly all of
  // it, and the search's split gives a step's work unequally too (one thread
  // twice the other's pairs on the full-size swim). Once the lists are built
  // each particle's step work is known: the pairs it owns (listed with it
  // first) and, awake, its integration. The ranges are
  // cut again at equal shares of that work and the lists, which run in owner
  // order, cut with them. Weights: the one-thread cost of a pair (~16 ns), an
  // integration (~18 ns) and a skipped sleeper (~2 ns) on the peers' bed. A
  // function of the state alone: deterministic, and the same after a resume.
  void resplit_lists_by_work() {
    constexpr long long kPairCost = 8, kAwakeCost = 9, kAsleepCost = 1;
    const int T = nthreads_, n = n_;
    std::vector<long long> work(n);
    for (int i = 0; i < n; ++i) work[i] = asleep_[i] ? kAsleepCost : kAwakeCost;
    for (const PairList& L : lists_)
      for (std::int32_t i : L.i) work[i] += kPairCost;
    std::vector<int> cut = cut_at_equal_work(work);
    // The lists concatenated run in owner order: each new range's pairs are
    // one slice of each old list, found by bisection and copied whole.
    std::vector<PairList> cutl(T);
    for (int u = 0; u < T; ++u) {
      PairList& out = cutl[u];
      for (const PairList& L : lists_) {
        const auto b = std::lower_bound(L.i.begin(), L.i.end(), cut[u]) - L.i.begin();
        const auto e = std::lower_bound(L.i.begin(), L.i.end(), cut[u + 1]) - L.i.begin();
        out.i.insert(out.i.end(), L.i.begin() + b, L.i.begin() + e);
        out.j.insert(out.j.end(), L.j.begin() + b, L.j.begin() + e);
      }
    }
    lists_.swap(cutl);
    range_.swap(cut);
  }

  // The list in use was built when the particles stood at x0_, already
  // sorted by cell: building it there again gives the same pairs in the same
  // order (the sort is then the identity), hence the same forces.
  void rebuild_list_at_reference() {
    std::vector<double> cx(n_), cy(n_), cz(n_);
    for (int i = 0; i < n_; ++i) {
      cx[i] = x_[i]; cy[i] = y_[i]; cz[i] = z_[i];
      x_[i] = x0_[3 * i]; y_[i] = x0_[3 * i + 1]; z_[i] = x0_[3 * i + 2];
    }
    if (!rebuild()) throw InputError("DEM checkpoint: particle order does not match its neighbour list (corrupt)");
    for (int i = 0; i < n_; ++i) { x_[i] = cx[i]; y_[i] = cy[i]; z_[i] = cz[i]; }
  }

  // ---- contact history ---------------------------------------------------
  // Wall slots: 0 floor, 1 lid, 2/3 x = lo/hi, 4/5 y = lo/hi.
  bool wall_on(int slot) const {
    const Container& c = cfg_.container;
    return slot == 0 ? c.floor : slot == 1 ? c.lid : slot < 4 ? c.side_x : c.side_y;
  }

  // Calls put(PairXi) for each touching pair of the lists in use, keyed by
  // ids (smaller first, xi of that particle relative to the other).
  template <class Put>
  void for_each_pair_xi(Put&& put) const {
    for (const auto& L : lists_) {
      if (L.hx.size() != L.i.size()) continue;
      for (std::size_t k = 0; k < L.i.size(); ++k) {
        if (L.hx[k] == 0 && L.hy[k] == 0 && L.hz[k] == 0) continue;
        const std::int32_t ia = id_[L.i[k]], ib = id_[L.j[k]];
        if (ia < ib) put(PairXi{ia, ib, {L.hx[k], L.hy[k], L.hz[k]}});
        else put(PairXi{ib, ia, {-L.hx[k], -L.hy[k], -L.hz[k]}});
      }
    }
  }

  static int wall_axis(int slot) { return slot < 2 ? 2 : slot < 4 ? 0 : 1; }
  static int bit_count(unsigned m) {
    int c = 0;
    for (; m; m &= m - 1) ++c;
    return c;
  }

  // Index into wall_xi_ (of 2) of particle i's record for wall `slot`; -1
  // when it has none (its spring there is zero). A particle's records follow
  // one another, by slot.
  std::ptrdiff_t wall_record(int i, int slot) const {
    const unsigned near = wall_near_[i], bit = 1u << slot;
    if (!(near & bit)) return -1;
    return static_cast<std::ptrdiff_t>(wall_at_[i]) + bit_count(near & (bit - 1));
  }

  // No wall springs (a new particle set); no wall in reach until the rebuild
  // that a new set always gets before its first step.
  void clear_wall_history() {
    const std::size_t n = history_ ? n_ : 0;
    wall_near_.assign(n_, 0);
    wall_at_.assign(n, 0);
    std::vector<double>().swap(wall_xi_);
    wall_xi_set_.assign(n, 0);
  }

  // Marks afresh, for the particles in their memory order, the walls each
  // must be tried against until the next rebuild (wall_near_; integrate
  // visits only those): every wall that is on and within reach of x0_
  // (closer than r + skin: while the list is in use no particle moves more
  // than skin/2 from x0_, so no farther wall is touched before the next
  // rebuild). The walls out of reach would add exactly nothing, so skipping
  // them keeps every result bit for bit, and most of a bed's particles are
  // far from every wall.
  // With history, also every wall where xi_of(i, slot, c) is not +0.0, and
  // each marked wall gets a record of the spring (kept bit for bit: a record
  // holds what the per-particle arrays did). Other springs are zero. Bit
  // `slot` of wall_xi_set_[i]: particle i may hold a wall spring there
  // (clear: its xi is exactly zero). The integration then touches a
  // particle's wall springs only where one is loaded, not every step.
  template <class XiOf>
  void lay_out_wall_history(XiOf&& xi_of) {
    const int n = n_;
    const int nh = history_ ? n_ : 0;
    std::vector<std::uint8_t> near(n, 0), set(nh, 0);
    std::vector<std::int32_t> at(nh, 0);
    const Container& c = cfg_.container;
    const auto kept = [](double v) { return v != 0 || std::signbit(v); };
#pragma omp parallel for num_threads(nthreads_) schedule(static)
    for (int i = 0; i < n; ++i) {
      const double reach_m = r_[i] + cfg_.skin;
      unsigned m = 0;
      for (int s = 0; s < 6; ++s) {
        if (!wall_on(s)) continue;
        const int axis = wall_axis(s);
        const double x0 = x0_[3 * static_cast<std::size_t>(i) + axis];
        const double gap_m = s % 2 == 0 ? x0 - c.lo[axis] : c.hi[axis] - x0;
        if (gap_m < reach_m || (history_ && (kept(xi_of(i, s, 0)) || kept(xi_of(i, s, 1))))) m |= 1u << s;
      }
      near[i] = static_cast<std::uint8_t>(m);
    }
    if (!history_) {
      wall_near_.swap(near);
      return;
    }
    std::int32_t records = 0;
    for (int i = 0; i < n; ++i) {
      at[i] = records;
      records += bit_count(near[i]);
    }
    std::vector<double> xi(2 * static_cast<std::size_t>(records));
    for (int i = 0; i < n; ++i) {
      std::size_t e = at[i];
      for (int s = 0; s < 6; ++s) {
        if (!(near[i] & (1u << s))) continue;
        const double a = xi_of(i, s, 0), b = xi_of(i, s, 1);
        xi[2 * e] = a;
        xi[2 * e + 1] = b;
        ++e;
        if (a != 0 || b != 0) set[i] |= std::uint8_t(1u << s);
      }
    }
    wall_near_.swap(near);
    wall_at_.swap(at);
    wall_xi_.swap(xi);
    wall_xi_set_.swap(set);
  }

  // carry_ / carry_start_ := the pairs that for_each(put) gives, counting-
  // sorted by `a` (stable: in the order given). for_each runs three times
  // (largest id, counts, entries) so that no unsorted copy is held.
  template <class ForEach>
  void index_pair_history(ForEach&& for_each) {
    std::int32_t max_id = -1;
    for (int i = 0; i < n_; ++i) max_id = std::max(max_id, id_[i]);
    for_each([&](const PairXi& e) { max_id = std::max(max_id, e.a); });
    std::vector<std::int32_t>(static_cast<std::size_t>(max_id) + 2, 0).swap(carry_start_);
    for_each([&](const PairXi& e) { ++carry_start_[e.a + 1]; });
    for (std::size_t k = 1; k < carry_start_.size(); ++k) carry_start_[k] += carry_start_[k - 1];
    std::vector<PairXi>(static_cast<std::size_t>(carry_start_.back())).swap(carry_);
    std::vector<std::int32_t> fill(carry_start_.begin(), carry_start_.end() - 1);
    for_each([&](const PairXi& e) { carry_[fill[e.a]++] = e; });
  }

  // The lists in use have their springs (none after set_particles) and
  // their ranges cover the particles as they are.
  bool lists_hold_springs() const {
    if (lists_.empty() || range_.size() != lists_.size() + 1 || range_.back() > n_) return false;
    for (const PairList& L : lists_)
      if (L.hx.size() != L.i.size() || L.hy.size() != L.i.size() || L.hz.size() != L.i.size()) return false;
    return true;
  }

  // The lists of the last build, with each owner's pairs found by its
  // memory index: list u holds the pairs whose first particle lies in
  // [range[u], range[u + 1]), one owner after another (built i by i).
  struct PairCarry {
    std::vector<PairList> lists;
    std::vector<int> range;
    std::vector<std::int32_t> first;  // per particle: its first pair in its owner's list
    void index_by_owner(int n) {
      first.assign(static_cast<std::size_t>(n) + 1, 0);
      for (std::size_t u = 0; u < lists.size(); ++u) {
        const auto& I = lists[u].i;
        std::size_t k = 0;
        for (int p = range[u]; p < range[u + 1]; ++p) {
          first[p] = static_cast<std::int32_t>(k);
          while (k < I.size() && I[k] == p) ++k;
        }
      }
    }
    // The spring of the pair (p, q) as p's displacement relative to q, if
    // listed (as p's or as q's pair) and nonzero: false otherwise. The lists
    // hold their springs (lists_hold_springs).
    bool find(std::int32_t p, std::int32_t q, double xi[3]) const {
      for (int pass = 0; pass < 2; ++pass) {
        const std::int32_t a = pass == 0 ? p : q, b = pass == 0 ? q : p;
        std::size_t u = 0;
        while (u + 1 < lists.size() && a >= range[u + 1]) ++u;
        if (a < range[u] || a >= range[u + 1]) continue;
        const PairList& L = lists[u];
        const std::size_t end = a + 1 < range[u + 1] ? static_cast<std::size_t>(first[a + 1]) : L.i.size();
        for (std::size_t k = first[a]; k < end; ++k) {
          if (L.j[k] != b) continue;
          if (L.hx[k] == 0 && L.hy[k] == 0 && L.hz[k] == 0) return false;  // as for_each_pair_xi skips it
          const double sg = pass == 0 ? 1.0 : -1.0;
          xi[0] = sg * L.hx[k]; xi[1] = sg * L.hy[k]; xi[2] = sg * L.hz[k];
          return true;
        }
      }
      return false;
    }
  };

  // xi of thread t's new pairs from the lists of the last build (perm[new]
  // = old memory index; zero for new contacts): what apply_pair_history
  // gives from the same springs keyed by ids, without the sort by id, whose
  // every access lands at random in the bed.
  void carry_pair_history(int t, const PairCarry& old, const std::vector<std::int32_t>& perm) {
    PairList& L = lists_[t];
    const std::size_t np = L.i.size();
    assign_exact(L.hx, np); assign_exact(L.hy, np); assign_exact(L.hz, np);
    double xi[3];
    for (std::size_t k = 0; k < np; ++k) {
      if (!old.find(perm[L.i[k]], perm[L.j[k]], xi)) continue;
      L.hx[k] = xi[0]; L.hy[k] = xi[1]; L.hz[k] = xi[2];
    }
  }

  // The carried springs serve only the lookups of a rebuild (or a load).
  void release_pair_carry() {
    std::vector<PairXi>().swap(carry_);
    std::vector<std::int32_t>().swap(carry_start_);
  }

  // Sets h to np zeros, its capacity exactly np (it is held until the next rebuild).
  static void assign_exact(std::vector<double>& h, std::size_t np) {
    if (h.capacity() != np) std::vector<double>(np, 0.0).swap(h);
    else h.assign(np, 0.0);
  }

  // xi of thread t's new pairs from carry_ (zero for new contacts).
  void apply_pair_history(int t) {
    PairList& L = lists_[t];
    const std::size_t np = L.i.size();
    assign_exact(L.hx, np); assign_exact(L.hy, np); assign_exact(L.hz, np);
    if (carry_.empty()) return;
    const std::int32_t top = static_cast<std::int32_t>(carry_start_.size()) - 1;
    for (std::size_t k = 0; k < np; ++k) {
      const std::int32_t ii = id_[L.i[k]], ij = id_[L.j[k]];
      const bool i_first = ii < ij;
      const std::int32_t a = i_first ? ii : ij, b = i_first ? ij : ii;
      if (a < 0 || a >= top) continue;
      for (std::int32_t e = carry_start_[a]; e < carry_start_[a + 1]; ++e) {
        if (carry_[e].b != b) continue;
        const double sg = i_first ? 1.0 : -1.0;
        L.hx[k] = sg * carry_[e].xi[0]; L.hy[k] = sg * carry_[e].xi[1]; L.hz[k] = sg * carry_[e].xi[2];
        break;
      }
    }
  }

  void save_history(StateWriter& out) const {
    std::vector<std::int32_t> ab;
    std::vector<double> xi;
    auto put = [&](const PairXi& e) {
      ab.push_back(e.a); ab.push_back(e.b); xi.insert(xi.end(), e.xi, e.xi + 3);
    };
    if (carry_pending_) {
      for (const auto& e : carry_) put(e);
    } else {
      for_each_pair_xi(put);
    }
    out.vector(ab);
    out.vector(xi);
    // The wall springs as one array per wall and component, a value per
    // particle (zero without a record) for the walls that are on.
    for (int s = 0; s < 6; ++s)
      for (int c = 0; c < 2; ++c) {
        std::vector<double> v(wall_on(s) ? n_ : 0, 0.0);
        for (std::size_t i = 0; i < v.size(); ++i) {
          const std::ptrdiff_t e = wall_record(static_cast<int>(i), s);
          if (e >= 0) v[i] = wall_xi_[2 * e + c];
        }
        out.vector(v);
      }
    out.value<std::int32_t>(static_cast<std::int32_t>(body_xi_.size()));
    for (const auto& v : body_xi_) {
      std::vector<std::int32_t> ids;
      std::vector<double> xs;
      for (const auto& c : v) { ids.push_back(c.id); xs.insert(xs.end(), c.xi, c.xi + 3); }
      out.vector(ids);
      out.vector(xs);
    }
  }

  void load_history(StateReader& in, bool need_rebuild) {
    std::vector<std::int32_t> ab;
    std::vector<double> xi;
    in.vector(ab);
    in.vector(xi);
    const std::size_t ne = ab.size() / 2;
    bool ok = ab.size() % 2 == 0 && xi.size() == 3 * ne;
    for (std::size_t e = 0; ok && e < ne; ++e) ok = ab[2 * e] >= 0 && ab[2 * e] < ab[2 * e + 1];
    for (double v : xi) ok = ok && std::isfinite(v);
    std::vector<double> walls[6][2];
    for (int s = 0; s < 6; ++s)
      for (int c = 0; c < 2; ++c) {
        in.vector(walls[s][c]);
        ok = ok && walls[s][c].size() == (wall_on(s) ? static_cast<std::size_t>(n_) : 0);
        for (double v : walls[s][c]) ok = ok && std::isfinite(v);
      }
    const auto nb = in.value<std::int32_t>();
    ok = ok && nb >= 0 && nb <= (1 << 20);
    std::vector<std::vector<BodyContactXi>> bodies(ok ? nb : 0);
    for (auto& v : bodies) {
      std::vector<std::int32_t> ids;
      std::vector<double> xs;
      in.vector(ids);
      in.vector(xs);
      ok = ok && xs.size() == 3 * ids.size();
      for (std::size_t k = 0; ok && k < ids.size(); ++k) {
        ok = ok && (k == 0 || ids[k - 1] < ids[k]) && std::isfinite(xs[3 * k] + xs[3 * k + 1] + xs[3 * k + 2]);
        v.push_back({ids[k], {xs[3 * k], xs[3 * k + 1], xs[3 * k + 2]}});
      }
    }
    if (!ok) throw InputError("DEM checkpoint: contact history inconsistent with the particles (corrupt)");
    index_pair_history([&](auto&& put) {
      for (std::size_t e = 0; e < ne; ++e)
        put(PairXi{ab[2 * e], ab[2 * e + 1], {xi[3 * e], xi[3 * e + 1], xi[3 * e + 2]}});
    });
    if (need_rebuild) {
      carry_pending_ = true;  // the next rebuild starts from these, as the saved run's would have
    } else {
      for (int t = 0; t < static_cast<int>(lists_.size()); ++t) apply_pair_history(t);
      release_pair_carry();
    }
    // x0_ is the list's reference here (loaded, or rebuilt at it)
    lay_out_wall_history([&](int i, int slot, int c) { return walls[slot][c].empty() ? 0.0 : walls[slot][c][i]; });
    body_xi_.swap(bodies);
    body_xi_next_.assign(body_xi_.size(), {});
  }

  int cell_coord(double v, int k) const {
    // Clamped as a double: a particle far outside the grid (a corrupt
    // checkpoint's, or NaN before the fault check) must not overflow the cast.
    const double c = std::floor((v - glo_[k]) * ginv_);
    if (!(c > 0)) return 0;
    return static_cast<int>(std::min(c, static_cast<double>(gnc_[k] - 1)));
  }
  int cell_of_coords(const int c[3]) const {
    return (c[gax_[0]] * gnc_[gax_[1]] + c[gax_[1]]) * gnc_[gax_[2]] + c[gax_[2]];
  }
  int cell_index(double px, double py, double pz) const {
    const int c[3] = {cell_coord(px, 0), cell_coord(py, 1), cell_coord(pz, 2)};
    return cell_of_coords(c);
  }

  bool sleeping() const { return sleep_.speed_m_s > 0; }

  // Before a rebuild (SleepConfig): wakes and sleeps, from the state now and
  // the list in use (it holds every touching pair with an awake bead in it:
  // no particle has moved half a skin since it was built; two sleepers'
  // pairs are not listed and not needed here). Deterministic and independent
  // of threads.
  void update_sleep() {
    const int n = n_, T = nthreads_;
    const double vs2 = sleep_.speed_m_s * sleep_.speed_m_s;
    std::vector<std::uint8_t>& fast = flags_tmp_;
    fast.resize(n);
    // each body's centre and squared reach: never asleep closer
    std::vector<double> near_body(4 * bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const BodyState& b = bodies_[k];
      double m[9], h[3];
      detail::quat_to_matrix(b.q, m);
      detail::shape_aabb_half(b, m, h);
      const double reach = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) + sleep_.body_distance_m + rmax_;
      for (int c = 0; c < 3; ++c) near_body[4 * k + c] = b.pos[c];
      near_body[4 * k + 3] = reach * reach;
    }
    // wake[t][i]: the lists thread t scans hold a touching moving neighbour of
    // sleeper i (one array per thread: a pair's j may be another's particle)
    std::vector<std::vector<std::uint8_t>> wake(T);
    long long asleep_now = 0;
#pragma omp parallel num_threads(T) reduction(+ : asleep_now)
    {
      const int t = omp_get_thread_num();
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        const double v2 = vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i];
        const double w2 = (wx_[i] * wx_[i] + wy_[i] * wy_[i] + wz_[i] * wz_[i]) * r_[i] * r_[i];
        const bool moving = v2 > vs2 || w2 > vs2;
        bool by_body = false;
        for (std::size_t k = 0; k < bodies_.size() && !by_body; ++k) {
          const double* b = &near_body[4 * k];
          const double dx = x_[i] - b[0], dy = y_[i] - b[1], dz = z_[i] - b[2];
          by_body = dx * dx + dy * dy + dz * dz < b[3];
        }
        // bit 0: stays awake; bit 1: moving, which also wakes the sleepers it
        // touches (a slow bead by a body stays awake but wakes nobody)
        fast[i] = static_cast<std::uint8_t>((moving || by_body) | (moving << 1));
      }
      std::vector<std::uint8_t>& w = wake[t];
      w.assign(n, 0);
      // the lists are the last rebuild's, perhaps at another thread count
      for (std::size_t l = t; l < lists_.size(); l += T) {
        const PairList& L = lists_[l];
        for (std::size_t k = 0; k < L.i.size(); ++k) {
          const int i = L.i[k], j = L.j[k];
          if (asleep_[i] == asleep_[j]) continue;
          const double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
          const double rc = r_[i] + r_[j];
          if (dx * dx + dy * dy + dz * dz >= rc * rc) continue;
          if (asleep_[i] && (fast[j] & 2)) w[i] = 1;
          if (asleep_[j] && (fast[i] & 2)) w[j] = 1;
        }
      }
#pragma omp barrier
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        bool woken = fast[i] != 0;
        for (int u = 0; u < T; ++u) woken = woken || wake[u][i];
        if (woken) {
          asleep_[i] = 0;
          slow_checks_[i] = 0;
        } else if (!asleep_[i]) {
          if (slow_checks_[i] < 255) ++slow_checks_[i];
          if (slow_checks_[i] >= sleep_.checks) {
            asleep_[i] = 1;
            vx_[i] = vy_[i] = vz_[i] = 0;
            wx_[i] = wy_[i] = wz_[i] = 0;
          }
        }
        asleep_now += asleep_[i];
      }
    }
    ++sleep_check_count_;
    asleep_fraction_sum_ += n > 0 ? static_cast<double>(asleep_now) / n : 0.0;
  }

  void build_pairs(int t, std::size_t size_hint) {
    PairList& L = lists_[t];
    // Room for the last list's count (size_hint where the history carry took
    // the lists: a thread's share of their pairs) and a sixteenth more (the
    // count changes little between rebuilds), so the list seldom grows by
    // doubling while built; the rebuild then trims it to its size.
    const std::size_t last = std::max(L.i.size(), size_hint);
    const std::size_t expect = last + last / 16 + 64;
    L.i.clear();
    L.j.clear();
    L.i.reserve(expect);
    L.j.reserve(expect);
    const int a = range_[t], b = range_[t + 1];
    const double skin = cfg_.skin;
    const int n0 = gnc_[gax_[0]], n1 = gnc_[gax_[1]], n2 = gnc_[gax_[2]];
    // Two sleepers feel nothing (neither moves): their pair is not listed, and
    // a sleeper skips the cells where everything sleeps.
    const std::uint8_t* asleep = sleeping() ? asleep_.data() : nullptr;
    for (int i = a; i < b; ++i) {
      const int c = cellof_[i];
      const int c2 = c % n2, c1 = (c / n2) % n1, c0 = c / (n2 * n1);
      const double xi = x_[i], yi = y_[i], zi = z_[i], ri = r_[i] + skin;
      const bool i_asleep = asleep && asleep[i];
      auto scan = [&](int jb, int je) {
        for (int j = jb; j < je; ++j) {
          if (i_asleep && asleep[j]) continue;
          const double dx = xi - x_[j], dy = yi - y_[j], dz = zi - z_[j];
          const double rc = ri + r_[j];
          if (dx * dx + dy * dy + dz * dz < rc * rc) {
            L.i.push_back(i);
            L.j.push_back(j);
          }
        }
      };
      // same cell, j > i
      if (!i_asleep || cell_awake_[c]) scan(i + 1, cell_start_[c + 1]);
      // 13 forward neighbour cells in lexicographic (d0, d1, d2) order
      for (int d0 = 0; d0 <= 1; ++d0) {
        const int e0 = c0 + d0;
        if (e0 >= n0) continue;
        for (int d1 = (d0 == 0 ? 0 : -1); d1 <= 1; ++d1) {
          const int e1 = c1 + d1;
          if (e1 < 0 || e1 >= n1) continue;
          for (int d2 = ((d0 == 0 && d1 == 0) ? 1 : -1); d2 <= 1; ++d2) {
            const int e2 = c2 + d2;
            if (e2 < 0 || e2 >= n2) continue;
            const int cc = (e0 * n1 + e1) * n2 + e2;
            if (i_asleep && !cell_awake_[cc]) continue;
            scan(cell_start_[cc], cell_start_[cc + 1]);
          }
        }
      }
    }
  }

  // ---- forces -----------------------------------------------------------
  template <bool kHistory>
  void pair_forces(int t) {
    ForceBuffer& B = bufs_[t];  // zero: see integrate
    const PairList& L = lists_[t];
    const int np = static_cast<int>(L.i.size());
    const int lo = B.lo;
    double* fx = B.comp(0); double* fy = B.comp(1); double* fz = B.comp(2);
    double* tx = B.comp(3); double* ty = B.comp(4); double* tz = B.comp(5);
    const double* S = state_.get();
    const double mu = Law::mu_pp(p_);
    const Params p = p_;
    const double rho43pi = cfg_.density * (4.0 / 3.0) * M_PI;
    const double dt = cfg_.dt;
    const double slip_shift = cfg_.slip_at_full_radius ? 0.0 : 1.0;
    double* HX = kHistory ? L_hist(t, 0) : nullptr;
    double* HY = kHistory ? L_hist(t, 1) : nullptr;
    double* HZ = kHistory ? L_hist(t, 2) : nullptr;

    // the block: position and velocity differences, ri w_i + rj w_j and
    // w_i + w_j, 4 doubles a pair (x y z, the 4th unused); radii and the
    // law's pair properties one a pair
    alignas(64) double gd[4 * kBlock], gv[4 * kBlock], grw[4 * kBlock], gws[4 * kBlock];
    alignas(64) double gri[kBlock], grj[kBlock], greff[kBlock], gmeff[kBlock];
    alignas(64) double oFx[kBlock], oFy[kBlock], oFz[kBlock];
    alignas(64) double oGix[kBlock], oGiy[kBlock], oGiz[kBlock], oGjx[kBlock], oGjy[kBlock], oGjz[kBlock];

    for (int s = 0; s < np; s += kBlock) {
      const int nb = std::min(kBlock, np - s);
      const std::int32_t* I = L.i.data() + s;
      const std::int32_t* J = L.j.data() + s;
      // Each record as three 4-wide loads (x y z r, vx vy vz wx, wx wy wz
      // and the next record's x), the block kept as 4 doubles a pair: a
      // third of the loads and stores of one scalar per quantity (measured:
      // README, "Performance design").
      using detail::Vec4;
      for (int b = 0; b < nb; ++b) {
        const double* si = S + kStateStride * static_cast<std::size_t>(I[b]);
        const double* sj = S + kStateStride * static_cast<std::size_t>(J[b]);
        const Vec4 pi = *reinterpret_cast<const Vec4*>(si), pj = *reinterpret_cast<const Vec4*>(sj);
        const Vec4 wi = *reinterpret_cast<const Vec4*>(si + kW), wj = *reinterpret_cast<const Vec4*>(sj + kW);
        const double ri = pi[3], rj = pj[3];
        *reinterpret_cast<Vec4*>(gd + 4 * b) = pi - pj;
        *reinterpret_cast<Vec4*>(gv + 4 * b) = *reinterpret_cast<const Vec4*>(si + kV) - *reinterpret_cast<const Vec4*>(sj + kV);
        *reinterpret_cast<Vec4*>(grw + 4 * b) = ri * wi + rj * wj;
        *reinterpret_cast<Vec4*>(gws + 4 * b) = wi + wj;
        gri[b] = ri; grj[b] = rj;
      }
      if constexpr (Law::kNeedsPairProperties) {
        for (int b = 0; b < nb; ++b) {
          const double ri = gri[b], rj = grj[b];
          const double mi = rho43pi * ri * ri * ri, mj = rho43pi * rj * rj * rj;
          greff[b] = ri * rj / (ri + rj);
          gmeff[b] = mi * mj / (mi + mj);
        }
      } else {
        for (int b = 0; b < nb; ++b) { greff[b] = 0; gmeff[b] = 0; }
      }
#pragma omp simd
      for (int b = 0; b < nb; ++b) {
        const double dx = gd[4 * b], dy = gd[4 * b + 1], dz = gd[4 * b + 2];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
        const double ov = gri[b] + grj[b] - dist;
        const bool touch = ov > 0;
        const double d = touch ? ov : 0.0;
        const double hd = 0.5 * d;
        const double hs = slip_shift * hd;  // the slip's lever shift: hd, or 0 with the full radii
        const double Wx = grw[4 * b] - hs * gws[4 * b], Wy = grw[4 * b + 1] - hs * gws[4 * b + 1],
                     Wz = grw[4 * b + 2] - hs * gws[4 * b + 2];
        // relative velocity of the contact point: dv - W x n
        const double vrx = gv[4 * b] - (Wy * nz - Wz * ny);
        const double vry = gv[4 * b + 1] - (Wz * nx - Wx * nz);
        const double vrz = gv[4 * b + 2] - (Wx * ny - Wy * nx);
        const double vsep = vrx * nx + vry * ny + vrz * nz;
        double fn, gt;
        Law::normal(p, d, -vsep, greff[b], gmeff[b], fn, gt);
        fn = (touch && fn > 0) ? fn : 0.0;
        gt = touch ? gt : 0.0;
        const double vtx = vrx - vsep * nx, vty = vry - vsep * ny, vtz = vrz - vsep * nz;
        double Ftx, Fty, Ftz;
        if constexpr (kHistory) {
          // xi into the current tangent plane (length kept), advanced by the slip
          double xix = HX[s + b], xiy = HY[s + b], xiz = HZ[s + b];
          const double xn = xix * nx + xiy * ny + xiz * nz;
          const double m0 = xix * xix + xiy * xiy + xiz * xiz;
          xix -= xn * nx; xiy -= xn * ny; xiz -= xn * nz;
          const double m1 = xix * xix + xiy * xiy + xiz * xiz;
          const double keep = m1 > 0 ? std::sqrt(m0 / (m1 > 0 ? m1 : 1.0)) : 0.0;
          xix = xix * keep + dt * vtx; xiy = xiy * keep + dt * vty; xiz = xiz * keep + dt * vtz;
          double kt, gth;
          Law::tangential_spring(p, d, kt, gth);
          double fx_ = -(kt * xix + gth * vtx), fy_ = -(kt * xiy + gth * vty), fz_ = -(kt * xiz + gth * vtz);
          const double ftm = std::sqrt(fx_ * fx_ + fy_ * fy_ + fz_ * fz_);
          const double fc = mu * fn;
          const bool slide = ftm > fc;
          const double cap = slide ? fc / ftm : 1.0;
          fx_ *= cap; fy_ *= cap; fz_ *= cap;
          const double ikt = touch ? 1.0 / kt : 0.0;
          // sliding: the spring stretched so that it gives exactly the capped force
          xix = slide ? -(fx_ + gth * vtx) * ikt : xix;
          xiy = slide ? -(fy_ + gth * vty) * ikt : xiy;
          xiz = slide ? -(fz_ + gth * vtz) * ikt : xiz;
          HX[s + b] = touch ? xix : 0.0; HY[s + b] = touch ? xiy : 0.0; HZ[s + b] = touch ? xiz : 0.0;
          Ftx = touch ? fx_ : 0.0; Fty = touch ? fy_ : 0.0; Ftz = touch ? fz_ : 0.0;
        } else {
          const double vt = std::sqrt(vtx * vtx + vty * vty + vtz * vtz);
          const double ft = std::min(mu * fn, gt * vt);
          const double sc = ft / std::max(vt, 1e-300);
          Ftx = -sc * vtx; Fty = -sc * vty; Ftz = -sc * vtz;
        }
        oFx[b] = fn * nx + Ftx; oFy[b] = fn * ny + Fty; oFz[b] = fn * nz + Ftz;
        // G = n x Ft; torque_i = -(ri - d/2) G, torque_j = -(rj - d/2) G
        const double Gx = ny * Ftz - nz * Fty, Gy = nz * Ftx - nx * Ftz, Gz = nx * Fty - ny * Ftx;
        const double ai = gri[b] - hd, aj = grj[b] - hd;
        oGix[b] = ai * Gx; oGiy[b] = ai * Gy; oGiz[b] = ai * Gz;
        oGjx[b] = aj * Gx; oGjy[b] = aj * Gy; oGjz[b] = aj * Gz;
      }
      for (int b = 0; b < nb; ++b) {
        const int i = I[b] - lo, j = J[b] - lo;
        fx[i] += oFx[b]; fy[i] += oFy[b]; fz[i] += oFz[b];
        fx[j] -= oFx[b]; fy[j] -= oFy[b]; fz[j] -= oFz[b];
        tx[i] -= oGix[b]; ty[i] -= oGiy[b]; tz[i] -= oGiz[b];
        tx[j] -= oGjx[b]; ty[j] -= oGjy[b]; tz[j] -= oGjz[b];
      }
    }
  }

  // Particle-body contacts (serial; few). Adds to the owning thread's buffer
  // and to loads_ (force and torque about the body's centre).
  void body_forces(int substep) {
    if (bodies_.empty()) return;
    const double t = substep * cfg_.dt;
    const double mu = Law::mu_bp(p_);
    const double reach = rmax_ + 0.5 * cfg_.skin + 1e-12;
    for (std::size_t bi = 0; bi < bodies_.size(); ++bi) {
      BodyState b = bodies_[bi];
      advance_body(b, t);
      double m[9];
      detail::quat_to_matrix(b.q, m);
      double h[3];
      detail::shape_aabb_half(b, m, h);
      int clo[3], chi[3];
      for (int k = 0; k < 3; ++k) {
        clo[k] = cell_coord(b.pos[k] - h[k] - reach, k);
        chi[k] = cell_coord(b.pos[k] + h[k] + reach, k);
      }
      BodyLoad& load = loads_[bi];
      int c[3];
      // iterate cells in memory order (deterministic)
      const int a0 = gax_[0], a1 = gax_[1], a2 = gax_[2];
      for (c[a0] = clo[a0]; c[a0] <= chi[a0]; ++c[a0])
        for (c[a1] = clo[a1]; c[a1] <= chi[a1]; ++c[a1]) {
          c[a2] = clo[a2];
          const int cb = cell_of_coords(c);
          c[a2] = chi[a2];
          const int ce = cell_of_coords(c);
          for (int i = cell_start_[cb]; i < cell_start_[ce + 1]; ++i) {
            const double xp[3] = {x_[i], y_[i], z_[i]}, vp[3] = {vx_[i], vy_[i], vz_[i]},
                         wp[3] = {wx_[i], wy_[i], wz_[i]};
            detail::BodyContactPoint cpt;
            if (!detail::body_contact_point(b, m, xp, vp, wp, r_[i], cpt)) continue;
            if (asleep_[i]) {
              // Its pairs with other sleepers are not in the list: rebuilt at the next step.
              asleep_[i] = 0;
              slow_checks_[i] = 0;
              need_rebuild_ = true;
              clear_forces_of(i);  // left by pairs while it slept (integrate): not this step's
            }
            const double delta = cpt.delta;
            const double* n = cpt.n;
            const double* lever = cpt.lever;
            const double* rb = cpt.rb;
            const double* vrel = cpt.vrel;
            const double* pl = cpt.pl;
            const double mp = sphere_mass(cfg_.density, r_[i]);
            double F[3], T[3];
            if constexpr (detail::HasTangentialSpring<Law>::value) {
              if (history_) {
                BodyContactXi c{id_[i], {0, 0, 0}};
                const auto& prev = body_xi_[bi];
                const auto it = std::lower_bound(prev.begin(), prev.end(), c.id,
                                                 [](const BodyContactXi& e, std::int32_t id) { return e.id < id; });
                if (it != prev.end() && it->id == c.id) for (int k = 0; k < 3; ++k) c.xi[k] = it->xi[k];
                scalar_contact_history<Law>(p_, delta, n, lever, vrel, r_[i], mp, mu, cfg_.dt, c.xi, F, T);
                body_xi_next_[bi].push_back(c);
              } else if (!scalar_contact<Law>(p_, delta, n, lever, vrel, r_[i], mp, mu, F, T)) {
                continue;
              }
            } else {
              if (!scalar_contact<Law>(p_, delta, n, lever, vrel, r_[i], mp, mu, F, T)) continue;
            }
            add_to_owner(i, F, T);
            const double Fb[3] = {-F[0], -F[1], -F[2]};
            double Tb[3];
            detail::cross(rb, Fb, Tb);
            load.add_contact(b, pl[0], Fb, Tb);
          }
        }
      if (history_) {
        auto& next = body_xi_next_[bi];
        std::sort(next.begin(), next.end(), [](const BodyContactXi& a, const BodyContactXi& b) { return a.id < b.id; });
        body_xi_[bi].swap(next);
        next.clear();
      }
    }
  }

  double* L_hist(int t, int c) {
    PairList& L = lists_[t];
    std::vector<double>& h = c == 0 ? L.hx : c == 1 ? L.hy : L.hz;
    if (h.size() != L.i.size()) h.assign(L.i.size(), 0.0);
    return h.data();
  }

  void clear_forces_of(int i) {
    for (ForceBuffer& B : bufs_) {
      if (!B.covers(i)) continue;
      double* f = B.entry(i);
      for (int k = 0; k < 6; ++k) f[k * B.stride()] = 0.0;
    }
  }

  void add_to_owner(int i, const double F[3], const double T[3]) {
    int t = 0;
    while (t + 1 < nthreads_ && i >= range_[t + 1]) ++t;
    ForceBuffer& B = bufs_[t];
    const int k = i - B.lo;
    B.comp(0)[k] += F[0]; B.comp(1)[k] += F[1]; B.comp(2)[k] += F[2];
    B.comp(3)[k] += T[0]; B.comp(4)[k] += T[1]; B.comp(5)[k] += T[2];
  }

  // Wall contact of particle i with the plane whose inward normal is +-axis.
  // slot: the wall's history slot (wall_on); its xi has the two in-plane
  // components (axis + 1, axis + 2). unrecorded: set when the contact's
  // spring had no record to go to (see integrate).
  inline void wall(int i, int axis, double sign, double plane, double mu, int slot, double F[3], double T[3],
                   bool& unrecorded) {
    const double pos[3] = {x_[i], y_[i], z_[i]};
    const double r = r_[i];
    const double delta = r - sign * (pos[axis] - plane);
    const int c1 = (axis + 1) % 3, c2 = (axis + 2) % 3;
    const std::uint8_t bit = std::uint8_t(1u << slot);
    if (!(delta > 0)) {
      if (history_ && (wall_xi_set_[i] & bit)) {  // set: it has a record
        double* h = wall_xi_.data() + 2 * wall_record(i, slot);
        h[0] = 0;
        h[1] = 0;
        wall_xi_set_[i] &= std::uint8_t(~bit);
      }
      return;
    }
    double n[3] = {0, 0, 0};
    n[axis] = sign;
    const double a = r - 0.5 * delta;
    const double lever[3] = {-a * n[0], -a * n[1], -a * n[2]};
    const double w[3] = {wx_[i], wy_[i], wz_[i]};
    const double av = cfg_.slip_at_full_radius ? r : a;
    const double slip_lever[3] = {-av * n[0], -av * n[1], -av * n[2]};
    double vr[3];
    detail::cross(w, slip_lever, vr);
    const double vrel[3] = {vx_[i] + vr[0], vy_[i] + vr[1], vz_[i] + vr[2]};
    double f[3], t[3];
    if constexpr (detail::HasTangentialSpring<Law>::value) {
      if (history_) {
        const std::ptrdiff_t e = wall_record(i, slot);
        double xi[3] = {0, 0, 0};
        if (wall_xi_set_[i] & bit) {
          xi[c1] = wall_xi_[2 * e];
          xi[c2] = wall_xi_[2 * e + 1];
        }
        scalar_contact_history<Law>(p_, delta, n, lever, vrel, r, sphere_mass(cfg_.density, r), mu, cfg_.dt, xi, f,
                                    t);
        if (e >= 0) {
          wall_xi_[2 * e] = xi[c1];
          wall_xi_[2 * e + 1] = xi[c2];
          wall_xi_set_[i] |= bit;
        } else {
          unrecorded = true;
        }
        for (int k = 0; k < 3; ++k) { F[k] += f[k]; T[k] += t[k]; }
        return;
      }
    }
    if (scalar_contact<Law>(p_, delta, n, lever, vrel, r, sphere_mass(cfg_.density, r), mu, f, t))
      for (int k = 0; k < 3; ++k) { F[k] += f[k]; T[k] += t[k]; }
  }

  void step_once(int substep) {
    const int T = nthreads_;
    std::vector<double>& dmax = thread_max_;
    std::vector<int>& bad = thread_bad_;
    dmax.assign(T, 0.0);
    bad.assign(T, -1);
    const bool has_bodies = !bodies_.empty();
    // Thread 0 reads the clock after each barrier: four reads a step.
    const auto start = Clock::now();
    Clock::time_point pairs_done, bodies_done;
    // The body contacts come first: a sleeper a body wakes then starts the
    // step with no force (body_forces clears what its awake neighbours' pairs
    // had left in its entries, never read while it slept), and this step's
    // pairs add to it as to any awake particle.
#pragma omp parallel num_threads(T)
    {
      const int t = omp_get_thread_num();
      if (has_bodies) {
#pragma omp single
        body_forces(substep);
        // implicit barrier after single
      }
      if (t == 0) bodies_done = Clock::now();
      if constexpr (detail::HasTangentialSpring<Law>::value) {
        if (history_) pair_forces<true>(t);
        else pair_forces<false>(t);
      } else {
        pair_forces<false>(t);
      }
#pragma omp barrier
      if (t == 0) pairs_done = Clock::now();
      integrate(t, dmax[t], bad[t]);
    }
    const auto integrated = Clock::now();
    wall_bodies_s_ += seconds_between(start, bodies_done);
    wall_pairs_s_ += seconds_between(bodies_done, pairs_done);
    wall_integrate_s_ += seconds_between(pairs_done, integrated);
    ++steps_;
    time_ += cfg_.dt;
    double m = 0;
    for (int t = 0; t < T; ++t) {
      m = std::max(m, dmax[t]);
      if (bad[t] >= 0) fault(bad[t]);
    }
    const double half = 0.5 * cfg_.skin;
    if (m > half * half) need_rebuild_ = true;
  }

  void integrate(int t, double& dmax, int& bad) {
    const int a = range_[t], b = range_[t + 1];
    const int T = nthreads_;
    const double dt = cfg_.dt;
    const double gx = cfg_.gravity[0], gy = cfg_.gravity[1], gz = cfg_.gravity[2];
    const Container& c = cfg_.container;
    const double muw = cfg_.wall_friction_body ? Law::mu_bp(p_) : Law::mu_pp(p_);
    const double rho43pi = cfg_.density * (4.0 / 3.0) * M_PI;
    const double vmax2 = cfg_.max_speed * cfg_.max_speed;
    double dm = 0;
    int first_bad = -1;
    bool unrecorded = false;
    const std::uint8_t* asleep = sleeping() ? asleep_.data() : nullptr;
    // Each particle's entries in the force buffers are zeroed as they are
    // read, ready for the next step, instead of clearing the buffers before
    // each step: a bed mostly asleep then costs nothing for its sleepers,
    // whose entries are never read (what pairs with awake neighbours add to
    // them is dropped when the next rebuild zeroes the buffers, before
    // anyone wakes, or when a body wakes one: body_forces). Every entry of
    // every buffer is some particle's, read by the thread that owns it.
    // Past shared_end_[t] no earlier thread's buffer reaches (its pairs end
    // below), so only this thread's own buffer is read: the same sum, 0 plus
    // the one term, without the walk over every buffer.
    const int shared_end = shared_end_[t];
    ForceBuffer& own = bufs_[t];
    double* const own_f[6] = {own.comp(0), own.comp(1), own.comp(2), own.comp(3), own.comp(4), own.comp(5)};
    const int own_lo = own.lo;
    for (int i = a; i < b; ++i) {
      if (asleep && asleep[i]) continue;  // held where it fell asleep, at rest
      double F[3] = {0, 0, 0}, Tq[3] = {0, 0, 0};
      if (i >= shared_end) {
        const int k = i - own_lo;
        F[0] += own_f[0][k]; F[1] += own_f[1][k]; F[2] += own_f[2][k];
        Tq[0] += own_f[3][k]; Tq[1] += own_f[4][k]; Tq[2] += own_f[5][k];
        for (int c = 0; c < 6; ++c) own_f[c][k] = 0.0;
      } else {
        for (int s = 0; s < T; ++s) {
          ForceBuffer& B = bufs_[s];
          if (!B.covers(i)) continue;
          double* f = B.entry(i);
          const std::size_t stride = B.stride();
          F[0] += f[0]; F[1] += f[stride]; F[2] += f[2 * stride];
          Tq[0] += f[3 * stride]; Tq[1] += f[4 * stride]; Tq[2] += f[5 * stride];
          for (int c = 0; c < 6; ++c) f[c * stride] = 0.0;
        }
      }
      const double r = r_[i];
      // the walls in reach, by slot (floor, lid, x lo/hi, y lo/hi)
      for (unsigned m = wall_near_[i]; m; m &= m - 1) {
        const int s = __builtin_ctz(m), axis = wall_axis(s);
        if (s % 2 == 0) wall(i, axis, 1.0, c.lo[axis], muw, s, F, Tq, unrecorded);
        else wall(i, axis, -1.0, c.hi[axis], muw, s, F, Tq, unrecorded);
      }
      const double mass = rho43pi * r * r * r;
      const double im = 1.0 / mass;
      const double iI = 2.5 * im / (r * r);
      const double vx = vx_[i] + dt * (F[0] * im + gx);
      const double vy = vy_[i] + dt * (F[1] * im + gy);
      const double vz = vz_[i] + dt * (F[2] * im + gz);
      vx_[i] = vx; vy_[i] = vy; vz_[i] = vz;
      wx_[i] += dt * Tq[0] * iI; wy_[i] += dt * Tq[1] * iI; wz_[i] += dt * Tq[2] * iI;
      const double px = x_[i] + dt * vx, py = y_[i] + dt * vy, pz = z_[i] + dt * vz;
      x_[i] = px; y_[i] = py; z_[i] = pz;
      const double ex = px - x0_[3 * i], ey = py - x0_[3 * i + 1], ez = pz - x0_[3 * i + 2];
      dm = std::max(dm, ex * ex + ey * ey + ez * ez);
      const double v2 = vx * vx + vy * vy + vz * vz;
      bool ok = v2 <= vmax2;  // false for NaN too
      if (c.floor) ok = ok && pz >= c.lo[2];
      if (c.lid) ok = ok && pz <= c.hi[2];
      if (c.side_x) ok = ok && px >= c.lo[0] && px <= c.hi[0];
      if (c.side_y) ok = ok && py >= c.lo[1] && py <= c.hi[1];
      if (!ok && first_bad < 0) first_bad = i;
    }
    // A wall spring without a record means that a particle touched a wall
    // out of reach of x0_, which the rebuild check rules out: should it ever
    // happen, the list is rebuilt at once (its records laid out again).
    if (unrecorded) dm = std::numeric_limits<double>::infinity();
    dmax = dm;
    bad = first_bad;
  }

  [[noreturn]] void fault(int i) const {
    std::ostringstream o;
    o.precision(6);
    const double v = std::sqrt(vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
    o << "DEM: particle " << id_[i] << " at t = " << time_ << " s, position (" << x_[i] << ", " << y_[i]
      << ", " << z_[i] << ") m, speed " << v << " m/s: ";
    const Container& c = cfg_.container;
    const bool outside = (c.floor && z_[i] < c.lo[2]) || (c.lid && z_[i] > c.hi[2]) ||
                         (c.side_x && (x_[i] < c.lo[0] || x_[i] > c.hi[0])) ||
                         (c.side_y && (y_[i] < c.lo[1] || y_[i] > c.hi[1]));
    if (!std::isfinite(v) || !std::isfinite(x_[i] + y_[i] + z_[i]))
      o << "non-finite state (the integration blew up: time step too coarse for the contact law?)";
    else if (outside)
      o << "left the container [" << c.lo[0] << ", " << c.hi[0] << "] x [" << c.lo[1] << ", " << c.hi[1]
        << "] x [" << c.lo[2] << ", " << (c.lid ? c.hi[2] : INFINITY) << "] m (its centre crossed a wall)";
    else
      o << "gained impossible energy (speed above max_particle_speed_m_s = " << cfg_.max_speed
        << " m/s; time step too coarse, or particles created overlapping)";
    throw SimulationError(o.str());
  }

  EngineConfig cfg_;
  Params p_;
  bool history_ = false;
  // Walls in reach (lay_out_wall_history), per particle, memory order:
  std::vector<std::uint8_t> wall_near_;    // bit slot: integrate tries that wall (and, with history, its record)
  // contact history (empty unless history_)
  // Wall springs: records of the two in-plane components, for the particles
  // within reach of a wall (lay_out_wall_history); per particle, memory order:
  std::vector<std::int32_t> wall_at_;      // its first record (the others follow, by slot)
  std::vector<double> wall_xi_;            // 2 per record
  std::vector<std::uint8_t> wall_xi_set_;  // bit slot: that spring may be nonzero
  std::vector<std::vector<BodyContactXi>> body_xi_, body_xi_next_;  // per body, sorted by id
  // Touching pairs' xi from a list to the next: held only during a rebuild,
  // or from a checkpoint's load to the next rebuild (carry_pending_).
  std::vector<PairXi> carry_;
  std::vector<std::int32_t> carry_start_;  // carry_ index by the smaller id
  bool carry_pending_ = false;             // carry_ loaded from a checkpoint for the next rebuild
  int nthreads_ = 1;
  int n_ = 0;
  double rmax_ = 0;
  double time_ = 0;
  long long steps_ = 0, rebuilds_ = 0;
  using Clock = std::chrono::steady_clock;
  static double seconds_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }
  double wall_pairs_s_ = 0, wall_bodies_s_ = 0, wall_rebuild_s_ = 0, wall_integrate_s_ = 0;
  SleepConfig sleep_;
  std::vector<std::uint8_t> asleep_, slow_checks_, flags_tmp_;  // per particle, memory order
  long long sleep_check_count_ = 0;
  double asleep_fraction_sum_ = 0;
  bool need_rebuild_ = true;
  // ---- particle state: one record per particle, memory order -------------
  // x y z r vx vy vz wx wy wz. The pair kernel loads 4 doubles at 0 (x..r),
  // kV (vx..wx) and kW (wx..wz and one past the record: kStatePad keeps the
  // last record's load inside the array).
  static constexpr int kStateStride = 10, kV = 4, kW = 7, kStatePad = 4;
  std::unique_ptr<double[]> state_;  // state_size() doubles
  std::size_t state_size() const { return kStateStride * static_cast<std::size_t>(n_) + kStatePad; }
  // One quantity of every particle: column[i] = state_[kStateStride * i + its offset].
  struct Column {
    double* p = nullptr;
    double& operator[](std::size_t i) const { return p[kStateStride * i]; }
  };
  Column x_, y_, z_, r_, vx_, vy_, vz_, wx_, wy_, wz_;
  // the columns in record order (the one list of them; const or not as the engine)
  template <class Self>
  static auto column_list(Self& e) {
    return std::array{&e.x_, &e.y_, &e.z_, &e.r_, &e.vx_, &e.vy_, &e.vz_, &e.wx_, &e.wy_, &e.wz_};
  }
  std::array<const Column*, kStateStride> columns() const { return column_list(*this); }
  // after every (re)allocation of state_
  void bind_columns() {
    int k = 0;
    for (Column* c : column_list(*this)) c->p = state_.get() + k++;
  }
  std::vector<std::int32_t> id_;
  std::vector<double> x0_;
  std::vector<std::int32_t> cellof_;  // during a rebuild only
  std::vector<std::int32_t> cell_start_;
  std::vector<std::uint8_t> cell_awake_;  // during a rebuild with sleep only
  double glo_[3] = {0, 0, 0}, ginv_ = 1;
  int gnc_[3] = {1, 1, 1}, gax_[3] = {0, 1, 2};
  std::vector<PairList> lists_;
  std::vector<ForceBuffer> bufs_;
  std::vector<int> range_;
  // per thread: its particles below this one an earlier thread's pairs reach
  // too (that buffer's overlap into this range); the rest only its own
  std::vector<int> shared_end_;
  std::vector<BodyState> bodies_;
  std::vector<BodyLoad> loads_;
  std::vector<double> thread_max_;
  std::vector<int> thread_bad_;
};

/// The "dem_law" plugin object for a law: register it with
///   registry.add(PluginInfo{"dem_law", Law::kName, ..., params,
///       [](const ParamSet& ps) { return std::make_unique<LawPluginT<Law>>(Law::from_params(ps)); }});
template <class Law>
class LawPluginT final : public LawPlugin {
 public:
  explicit LawPluginT(const typename Law::Params& p) : p_(p) {}
  std::unique_ptr<EngineBase> make_engine(const EngineConfig& config) const override {
    return std::make_unique<Engine<Law>>(config, p_);
  }
  std::string description() const override { return Law::describe(p_); }
  const typename Law::Params& params() const { return p_; }

 private:
  typename Law::Params p_;
};

}  // namespace scincus::dem
