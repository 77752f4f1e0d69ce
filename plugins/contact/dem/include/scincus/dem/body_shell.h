#pragma once
// Packing of the bed right around a body: the solid fraction of the shell
// between the body's surface and `thickness` outside it, so a start can be
// checked for a cavity (a buried body with a void around it) against the
// bed's own packing fraction.
//
// Estimator: a regular grid of sample points (spacing `spacing_m`, body
// frame) over the shell, clipped to the bed (inside the container, below
// `surface_z_m`); the fraction of those points inside some particle. Exact in
// the limit of a fine grid, deterministic, and free of the bias that counting
// particle centres has next to a wall (no centre comes closer than r).
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine.h"
#include "types.h"

namespace scincus::dem {

struct ShellPacking {
  double solid_fraction = NAN;
  long long points = 0;  // sample points in the shell and the bed
};

inline ShellPacking body_shell_packing(const BodyState& b, const ParticleArrays& p, const Container& c,
                                       double surface_z_m, double thickness_m, double spacing_m) {
  ShellPacking out;
  double m[9];
  detail::quat_to_matrix(b.q, m);
  auto to_body = [&](const double w[3], double l[3]) {
    const double rel[3] = {w[0] - b.pos[0], w[1] - b.pos[1], w[2] - b.pos[2]};
    l[0] = m[0] * rel[0] + m[3] * rel[1] + m[6] * rel[2];
    l[1] = m[1] * rel[0] + m[4] * rel[1] + m[7] * rel[2];
    l[2] = m[2] * rel[0] + m[5] * rel[1] + m[8] * rel[2];
  };
  // The particles that can reach into the shell, in the body frame, binned
  // in cells of 2 r_max for the point queries.
  double rmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  std::vector<double> lx, ly, lz, lr;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double w[3] = {p.x[i], p.y[i], p.z[i]};
    double l[3], n[3];
    to_body(w, l);
    if (detail::shape_distance(b, l, n) + b.inset > thickness_m + p.radius[i]) continue;
    lx.push_back(l[0]); ly.push_back(l[1]); lz.push_back(l[2]); lr.push_back(p.radius[i]);
  }
  // body-frame half extents of the shell's box
  double half[3];
  if (b.shape == 0) {
    half[0] = half[1] = half[2] = b.radius;
  } else if (b.shape == 1) {
    for (int k = 0; k < 3; ++k) half[k] = b.half[k];
  } else {
    half[0] = 0.5 * (b.length + b.width); half[1] = 0.5 * b.width; half[2] = 0.5 * b.height;
  }
  for (double& h : half) h += thickness_m;
  const double cell = std::max(2 * rmax, spacing_m);
  int nc[3];
  for (int k = 0; k < 3; ++k) nc[k] = std::max(1, static_cast<int>(std::ceil(2 * half[k] / cell)));
  auto cell_of = [&](const double l[3], int k) {
    return std::clamp(static_cast<int>(std::floor((l[k] + half[k]) / cell)), 0, nc[k] - 1);
  };
  std::vector<int> start(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2] + 1, 0), order(lx.size());
  auto index = [&](int a, int bb, int cc) { return (static_cast<std::size_t>(a) * nc[1] + bb) * nc[2] + cc; };
  std::vector<std::size_t> home(lx.size());
  for (std::size_t i = 0; i < lx.size(); ++i) {
    const double l[3] = {lx[i], ly[i], lz[i]};
    home[i] = index(cell_of(l, 0), cell_of(l, 1), cell_of(l, 2));
    ++start[home[i] + 1];
  }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < lx.size(); ++i) order[fill[home[i]]++] = static_cast<int>(i);
  }
  long long inside = 0;
  const int np[3] = {static_cast<int>(2 * half[0] / spacing_m), static_cast<int>(2 * half[1] / spacing_m),
                     static_cast<int>(2 * half[2] / spacing_m)};
  for (int a = 0; a < np[0]; ++a)
    for (int bb = 0; bb < np[1]; ++bb)
      for (int cc = 0; cc < np[2]; ++cc) {
        const double l[3] = {-half[0] + (a + 0.5) * spacing_m, -half[1] + (bb + 0.5) * spacing_m,
                             -half[2] + (cc + 0.5) * spacing_m};
        double n[3];
        const double d = detail::shape_distance(b, l, n) + b.inset;
        if (!(d > 0 && d <= thickness_m)) continue;
        // world position: inside the container and under the bed's surface
        const double w[3] = {b.pos[0] + m[0] * l[0] + m[1] * l[1] + m[2] * l[2],
                             b.pos[1] + m[3] * l[0] + m[4] * l[1] + m[5] * l[2],
                             b.pos[2] + m[6] * l[0] + m[7] * l[1] + m[8] * l[2]};
        if (w[2] > surface_z_m || (c.floor && w[2] < c.lo[2])) continue;
        if (c.side_x && (w[0] < c.lo[0] || w[0] > c.hi[0])) continue;
        if (c.side_y && (w[1] < c.lo[1] || w[1] > c.hi[1])) continue;
        ++out.points;
        const int ca = cell_of(l, 0), cb = cell_of(l, 1), ccc = cell_of(l, 2);
        bool hit = false;
        for (int x = std::max(0, ca - 1); x <= std::min(nc[0] - 1, ca + 1) && !hit; ++x)
          for (int y = std::max(0, cb - 1); y <= std::min(nc[1] - 1, cb + 1) && !hit; ++y)
            for (int z = std::max(0, ccc - 1); z <= std::min(nc[2] - 1, ccc + 1) && !hit; ++z) {
              const std::size_t k = index(x, y, z);
              for (int e = start[k]; e < start[k + 1]; ++e) {
                const int i = order[e];
                const double dx = l[0] - lx[i], dy = l[1] - ly[i], dz = l[2] - lz[i];
                if (dx * dx + dy * dy + dz * dz < lr[i] * lr[i]) { hit = true; break; }
              }
            }
        if (hit) ++inside;
      }
  if (out.points > 0) out.solid_fraction = static_cast<double>(inside) / out.points;
  return out;
}

}  // namespace scincus::dem
