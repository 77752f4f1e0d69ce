#include "quasi_static.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <scincus/locomotion/swim.h>
#include <stdexcept>
#include <utility>

namespace scincus::rft {

namespace {
Eigen::Vector2d rotate(const Eigen::Vector2d& v, double c, double s) {
  return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

void WaveGait::joint_angles(int segments, double t_s, std::vector<double>& angles) const {
  angles.resize(segments - 1);
  const double sign = mirrored ? -1.0 : 1.0;
  for (int i = 1; i < segments; ++i)
    angles[i - 1] = sign * amplitude_rad * wavelengths *
                    std::sin(2 * kPi * wavelengths * i / segments - 2 * kPi * frequency_hz * t_s);
}

QuasiStaticSwimmer::QuasiStaticSwimmer(ChainBody body, WaveGait gait, PlaneLaw law, QsOptions options, CapLaw caps)
    : body_(body), gait_(gait), law_(law), options_(options), caps_(std::move(caps)) {
  if (body_.segments < 1) throw std::invalid_argument("the quasi-static swimmer needs at least one segment");
  if (!(body_.length_m > 0)) throw std::invalid_argument("the body length must be positive");
  if (!(gait_.frequency_hz > 0)) throw std::invalid_argument("the gait frequency must be positive");
  if (body_.elements_per_segment < 1) body_.elements_per_segment = 1;
  if (body_.elements_per_cap < 1) body_.elements_per_cap = 1;
  if (options_.steps_per_cycle < 4) options_.steps_per_cycle = 4;
  if (!(options_.memory_m >= 0) || !std::isfinite(options_.memory_m))
    throw std::invalid_argument("the memory's relaxation travel must be zero (none) or positive");
  if (options_.memory_cycles < 1) options_.memory_cycles = 1;
  if (!(law_.max_force_N_m() > 0)) throw std::invalid_argument("the RFT medium has no drag (all coefficients zero)");
}

void QuasiStaticSwimmer::shape(double t, std::vector<Eigen::Vector2d>& pos, std::vector<Eigen::Vector2d>& axis,
                               std::vector<double>& len) const {
  const int n = body_.segments;
  const double l = body_.length_m / n;
  std::vector<double> angles;
  gait_.joint_angles(n, t, angles);
  pos.clear();
  axis.clear();
  len.clear();
  // Chain in the head's frame: the head's front joint at the origin, the
  // head pointing to +x; heading_k = sum_{i <= k} beta_i (child relative to
  // parent, counter-clockwise), as chain_centerline builds it.
  std::vector<double> heading(n);
  double h = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k > 0) h += angles[k - 1];
    heading[k] = h;
  }
  Eigen::Vector2d p(0, 0), com(0, 0);
  double mean_heading = 0.0;
  const int m = body_.elements_per_segment;
  const double cap = 0.5 * body_.width_m;
  const int mc = body_.elements_per_cap;
  if (body_.end_caps && cap > 0) {
    const Eigen::Vector2d e(std::cos(heading[0]), std::sin(heading[0]));
    for (int j = 0; j < mc; ++j) {
      pos.push_back(p + e * (cap * (mc - j - 0.5) / mc));
      axis.push_back(e);
      len.push_back(cap / mc);
    }
  }
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d e(std::cos(heading[k]), std::sin(heading[k]));
    for (int j = 0; j < m; ++j) {
      pos.push_back(p - e * (l * (j + 0.5) / m));
      axis.push_back(e);
      len.push_back(l / m);
    }
    com += p - 0.5 * l * e;
    mean_heading += heading[k];
    p -= l * e;
  }
  if (body_.end_caps && cap > 0) {
    const Eigen::Vector2d e(std::cos(heading[n - 1]), std::sin(heading[n - 1]));
    for (int j = 0; j < mc; ++j) {
      pos.push_back(p - e * (cap * (j + 0.5) / mc));
      axis.push_back(e);
      len.push_back(cap / mc);
    }
  }
  com /= n;
  mean_heading /= n;
  // Body frame: origin at the centre of mass of the (equal-mass) segments,
  // x axis along their mean heading.
  const double c = std::cos(-mean_heading), s = std::sin(-mean_heading);
  for (size_t i = 0; i < pos.size(); ++i) {
    pos[i] = rotate(pos[i] - com, c, s);
    axis[i] = rotate(axis[i], c, s);
  }
}

BodyElements QuasiStaticSwimmer::elements(double t) const {
  BodyElements e;
  shape(t, e.position_m, e.axis, e.length_m);
  // Shape velocity by a central difference (error ~ (2 pi f dt)^2 ~ 1e-10).
  const double dt = 1e-5 / gait_.frequency_hz;
  std::vector<Eigen::Vector2d> pa, pb, ax;
  std::vector<double> ln;
  shape(t + dt, pa, ax, ln);
  shape(t - dt, pb, ax, ln);
  e.shape_velocity_m_s.resize(e.position_m.size());
  for (size_t i = 0; i < pa.size(); ++i) e.shape_velocity_m_s[i] = (pa[i] - pb[i]) / (2 * dt);
  // shape() puts the head's cap first, then each segment's elements head to
  // tail, and the tail's cap last.
  const size_t count = e.position_m.size();
  const size_t mc = body_.end_caps && body_.width_m > 0 ? static_cast<size_t>(body_.elements_per_cap) : 0;
  e.cap_side.assign(count, 0);
  e.segment.assign(count, body_.segments - 1);
  for (size_t j = 0; j < mc; ++j) {
    e.cap_side[j] = 1;
    e.cap_side[count - 1 - j] = -1;
  }
  for (size_t i = 0; i + mc < count; ++i)
    e.segment[i] = i < mc ? 0 : static_cast<int>((i - mc) / static_cast<size_t>(body_.elements_per_segment));
  return e;
}

Eigen::Vector2d QuasiStaticSwimmer::element_force(const BodyElements& e, size_t i, const Eigen::Vector2d& v,
                                                  const Relaxation& memory) const {
  if (e.cap_side[i] != 0 && !caps_.empty()) return caps_.force(v, e.cap_side[i] * e.axis[i], 0.0);
  const Eigen::Vector2d f = law_.force(v, e.axis[i], 0.0);
  if (!memory.before) return f;
  // The force relaxes toward the law's over the element's travel in the
  // step, exactly for a law held at its end-of-step value.
  const Eigen::Vector2d& t = e.axis[i];
  const Eigen::Vector2d n(-t.y(), t.x());
  const double kept = std::exp(-v.norm() * memory.dt_s / options_.memory_m);
  double along = f.dot(t), across = f.dot(n);
  across += (memory.before->element_across_N_m[i] - across) * kept;
  if (options_.memory_along) along += (memory.before->element_along_N_m[i] - along) * kept;
  return along * t + across * n;
}

Eigen::Vector3d QuasiStaticSwimmer::net_load(const BodyElements& e, const Eigen::Vector3d& q) const {
  return net_load(e, q, Relaxation{});
}

Eigen::Vector3d QuasiStaticSwimmer::net_load(const BodyElements& e, const Eigen::Vector3d& q,
                                             const Relaxation& memory) const {
  Eigen::Vector3d load = Eigen::Vector3d::Zero();
  const Eigen::Vector2d V(q.x(), q.y());
  const double om = q.z();
  for (size_t i = 0; i < e.position_m.size(); ++i) {
    const Eigen::Vector2d& r = e.position_m[i];
    const Eigen::Vector2d v = V + om * Eigen::Vector2d(-r.y(), r.x()) + e.shape_velocity_m_s[i];
    const Eigen::Vector2d f = element_force(e, i, v, memory) * e.length_m[i];
    load.x() += f.x();
    load.y() += f.y();
    load.z() += cross2(r, f);
  }
  return load;
}

QsInstant QuasiStaticSwimmer::solve_instant(double t, const Eigen::Vector3d& guess) const {
  return solve(t, guess, Relaxation{});
}

QsInstant QuasiStaticSwimmer::solve(double t, const Eigen::Vector3d& guess, const Relaxation& memory) const {
  const BodyElements e = elements(t);
  double total_len = 0.0;
  for (double l : e.length_m) total_len += l;
  // Scales: speeds in f L, forces in F0 L, torques in F0 L^2.
  const double U = gait_.frequency_hz * body_.length_m;
  const double L = body_.length_m;
  const double F0 = law_.max_force_N_m() * total_len;
  auto scaled_residual = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d q(x.x() * U, x.y() * U, x.z() * U / L);
    Eigen::Vector3d r = net_load(e, q, memory);
    return Eigen::Vector3d(r.x() / F0, r.y() / F0, r.z() / (F0 * L));
  };
  Eigen::Vector3d x(guess.x() / U, guess.y() / U, guess.z() * L / U);
  Eigen::Vector3d r = scaled_residual(x);
  QsInstant out;
  out.t_s = t;
  int it = 0;
  for (; it < options_.max_iterations && r.norm() > options_.tolerance; ++it) {
    // Jacobian by central differences: the law is smooth away from elements
    // at rest, and Newton with a line search copes with the rest.
    Eigen::Matrix3d J;
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d a = x, b = x;
      a[k] += h;
      b[k] -= h;
      J.col(k) = (scaled_residual(a) - scaled_residual(b)) / (2 * h);
    }
    Eigen::Vector3d dx = J.fullPivLu().solve(-r);
    if (!dx.allFinite()) dx = -r;  // degenerate Jacobian: a gradient-like step
    double step = 1.0, rn = r.norm();
    Eigen::Vector3d xn = x + dx, rnew = scaled_residual(xn);
    for (int ls = 0; ls < 40 && !(rnew.norm() < rn); ++ls) {
      step *= 0.5;
      xn = x + step * dx;
      rnew = scaled_residual(xn);
    }
    if (!(rnew.norm() < rn)) break;  // no descent: stop with what we have
    x = xn;
    r = rnew;
  }
  out.iterations = it;
  out.converged = r.norm() <= options_.tolerance * 10;
  out.velocity_m_s = Eigen::Vector2d(x.x() * U, x.y() * U);
  out.angular_velocity_rad_s = x.z() * U / L;
  const Eigen::Vector3d q(out.velocity_m_s.x(), out.velocity_m_s.y(), out.angular_velocity_rad_s);
  const Eigen::Vector3d load = net_load(e, q, memory);
  out.net_force_N = Eigen::Vector2d(load.x(), load.y()).norm();
  out.net_torque_N_m = std::abs(load.z());
  double scale = 0.0;
  out.segment_force_along_N.assign(body_.segments, 0.0);
  out.segment_force_across_N.assign(body_.segments, 0.0);
  out.element_across_N_m.assign(e.position_m.size(), 0.0);
  out.element_along_N_m.assign(e.position_m.size(), 0.0);
  for (size_t i = 0; i < e.position_m.size(); ++i) {
    const Eigen::Vector2d& rr = e.position_m[i];
    const Eigen::Vector2d v = q.head<2>() + q.z() * Eigen::Vector2d(-rr.y(), rr.x()) + e.shape_velocity_m_s[i];
    const Eigen::Vector2d f_per_m = element_force(e, i, v, memory);
    const Eigen::Vector2d f = f_per_m * e.length_m[i];
    scale += f.norm();
    // A segment's caps share its axis.
    const Eigen::Vector2d& t = e.axis[i];
    const Eigen::Vector2d n(-t.y(), t.x());
    out.segment_force_along_N[e.segment[i]] += f.dot(t);
    out.segment_force_across_N[e.segment[i]] += f.dot(n);
    out.element_across_N_m[i] = f_per_m.dot(n);
    out.element_along_N_m[i] = f_per_m.dot(t);
  }
  out.drag_scale_N = scale;
  return out;
}

QsResult QuasiStaticSwimmer::solve_cycle() const {
  const double T = 1.0 / gait_.frequency_hz;
  const int K = options_.steps_per_cycle;
  const double half = 0.5 * T / K;
  const bool memory = options_.memory_m > 0;
  std::vector<QsInstant> nodes(2 * K + 1);
  Eigen::Vector3d guess = Eigen::Vector3d::Zero();
  auto march = [&](int first) {
    for (int k = first; k <= 2 * K; ++k) {
      nodes[k] = solve(half * k, guess,
                       memory && k > 0 ? Relaxation{&nodes[k - 1], half} : Relaxation{});
      guess = Eigen::Vector3d(nodes[k].velocity_m_s.x(), nodes[k].velocity_m_s.y(), nodes[k].angular_velocity_rad_s);
    }
  };
  // With memory the first cycle starts from the law's own forces; each next
  // one from where the last ended (t = T is t = 0 of the periodic shape).
  march(0);
  QsResult res = measure_cycle(nodes);
  int solves = res.solves;
  for (int c = 2; memory && c <= options_.memory_cycles; ++c) {
    nodes[0] = nodes[2 * K];
    nodes[0].t_s = 0.0;
    march(1);
    QsResult next = measure_cycle(nodes);
    solves += next.solves - 1;
    next.cycles = c;
    const bool repeats = std::abs(next.wave_efficiency - res.wave_efficiency) < 1e-6;
    res = std::move(next);
    if (repeats) break;
  }
  res.solves = solves;
  return res;
}

// What one cycle's nodes give: the body's travel (RK4 on its pose), the
// wave it made and the forces it met.
QsResult QuasiStaticSwimmer::measure_cycle(const std::vector<QsInstant>& nodes) const {
  QsResult res;
  const double T = 1.0 / gait_.frequency_hz;
  const int K = options_.steps_per_cycle;
  const double dt = T / K;
  const double L = body_.length_m;
  Eigen::Vector2d X(0, 0);
  double theta = 0.0;
  for (const QsInstant& q : nodes) {
    res.solves += 1;
    res.max_iterations_used = std::max(res.max_iterations_used, q.iterations);
    res.converged = res.converged && q.converged;
    if (q.drag_scale_N > 0) {
      res.max_relative_force = std::max(res.max_relative_force, q.net_force_N / q.drag_scale_N);
      res.max_relative_torque = std::max(res.max_relative_torque, q.net_torque_N_m / (q.drag_scale_N * L));
    }
  }
  // RK4 on (X, theta): dX/dt = R(theta) V(t), dtheta/dt = Omega(t).
  auto rate = [&](const QsInstant& q, double th, Eigen::Vector2d& dX) {
    dX = rotate(q.velocity_m_s, std::cos(th), std::sin(th));
    return q.angular_velocity_rad_s;
  };
  double heading_sum = 0.0;
  for (int k = 0; k < K; ++k) {
    const QsInstant &a = nodes[2 * k], &b = nodes[2 * k + 1], &c = nodes[2 * k + 2];
    Eigen::Vector2d k1, k2, k3, k4;
    double w1 = rate(a, theta, k1);
    double w2 = rate(b, theta + 0.5 * dt * w1, k2);
    double w3 = rate(b, theta + 0.5 * dt * w2, k3);
    double w4 = rate(c, theta + dt * w3, k4);
    heading_sum += theta;
    X += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    theta += dt / 6.0 * (w1 + 2 * w2 + 2 * w3 + w4);
  }
  const double mean_heading = heading_sum / K;
  const Eigen::Vector2d fwd(std::cos(mean_heading), std::sin(mean_heading));
  const Eigen::Vector2d side(-fwd.y(), fwd.x());
  res.forward_speed_m_s = X.dot(fwd) / T;
  res.lateral_speed_m_s = X.dot(side) / T;
  res.rotation_per_cycle_rad = theta;
  // The body wave, measured as the swim summary measures it.
  std::vector<double> angles;
  double lam = 0.0, aol = 0.0;
  const int phases = 24;
  for (int k = 0; k < phases; ++k) {
    gait_.joint_angles(body_.segments, T * k / phases, angles);
    WaveShape w = measure_wave_shape(chain_centerline(angles, L / body_.segments, 16), gait_.wavelengths);
    lam += w.wavelength_m;
    aol += w.A_over_lambda();
  }
  res.wavelength_m = lam / phases;
  res.A_over_lambda = aol / phases;
  res.wave_speed_m_s = gait_.frequency_hz * res.wavelength_m;
  res.wave_efficiency = res.wave_speed_m_s > 0 ? res.forward_speed_m_s / res.wave_speed_m_s : 0.0;
  res.body_lengths_per_cycle = res.forward_speed_m_s * T / L;
  // Forces per segment over the 2K equally spaced nodes of [0, T).
  const int n = body_.segments;
  res.segment_force_along_N.assign(n, 0.0);
  res.segment_force_across_abs_N.assign(n, 0.0);
  for (int k = 0; k < 2 * K; ++k)
    for (int j = 0; j < n; ++j) {
      res.segment_force_along_N[j] += nodes[k].segment_force_along_N[j] / (2 * K);
      res.segment_force_across_abs_N[j] += std::abs(nodes[k].segment_force_across_N[j]) / (2 * K);
    }
  res.instants = nodes;
  return res;
}

}  // namespace scincus::rft
