#pragma once
// Shared helpers of the DEM tests: an independent high-accuracy integration
// of a head-on contact (RK4, tiny step) and small engine set-ups.
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "contact/dem/include/scincus/dem/bed.h"
#include "contact/dem/include/scincus/dem/engine.h"
#include "dem_law/hertz_coulomb/hertz_coulomb.h"
#include "dem_law/linear_spring/linear_spring.h"

namespace demtest {

using namespace scincus::dem;

struct Rk4Result {
  double restitution;
  double duration_s;
};

/// m x'' = -F(x, x') for the overlap x from x = 0, x' = v0 until x returns to
/// 0; F clamped at >= 0. The crossing is found by bisection on a final step.
inline Rk4Result rk4_head_on(const std::function<double(double, double)>& force, double m, double v0,
                             double h) {
  auto acc = [&](double x, double v) { return x > 0 ? -std::max(0.0, force(x, v)) / m : 0.0; };
  auto step = [&](double& x, double& v, double dt) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  };
  double x = 0, v = v0, t = 0;
  step(x, v, h);
  t += h;
  while (true) {
    double xn = x, vn = v;
    step(xn, vn, h);
    if (xn <= 0) {
      double lo = 0, hi = h;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        double xm = x, vm = v;
        step(xm, vm, mid);
        if (xm > 0) lo = mid; else hi = mid;
      }
      double xe = x, ve = v;
      step(xe, ve, hi);
      return {-ve / v0, t + hi};
    }
    x = xn;
    v = vn;
    t += h;
  }
}

inline EngineConfig open_config(double dt) {
  EngineConfig c;
  c.container.lo[0] = c.container.lo[1] = c.container.lo[2] = -1;
  c.container.hi[0] = c.container.hi[1] = c.container.hi[2] = 1;
  c.container.floor = c.container.side_x = c.container.side_y = c.container.lid = false;
  c.gravity[0] = c.gravity[1] = c.gravity[2] = 0;
  c.dt = dt;
  c.threads = 1;
  return c;
}

inline double mass(double r) { return sphere_mass(1060, r); }

/// A bed poured and settled for `steps` on one thread, kept as a saved
/// engine state to load at any thread count (pouring is chaotic and would
/// amplify round-off), with its top (highest particle surface) and time.
struct SettledBed {
  std::string state;
  double top_m = 0, t0_s = 0;
};

template <class Law>
SettledBed settle_bed(const BedSpec& spec, const typename Law::Params& params, int steps) {
  EngineConfig c;
  c.container = spec.container;
  Engine<Law> e(c, params);
  e.set_particles(pour(spec));
  e.run(steps);
  SettledBed b;
  const ParticleArrays q = e.particles();
  for (std::size_t i = 0; i < q.size(); ++i) b.top_m = std::max(b.top_m, q.z[i] + q.radius[i]);
  b.t0_s = e.time_s();
  scincus::StateWriter out;
  e.save_state(out);
  b.state = out.buffer();
  return b;
}

}  // namespace demtest
