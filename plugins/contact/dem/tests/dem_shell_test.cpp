// The shell packing estimator (body_shell.h) against a simple cubic lattice,
// whose solid fraction is pi/6 everywhere on average, and against the same
// lattice with a cavity dug around the body.
#include <gtest/gtest.h>

#include <cmath>

#include "contact/dem/include/scincus/dem/body_shell.h"
#include "dem_test_util.h"

using namespace scincus::dem;

namespace {

const double kR = 0.003;  // bead radius (m); lattice spacing 2 kR

Container open_box() {
  Container c;
  for (int k = 0; k < 3; ++k) { c.lo[k] = -1; c.hi[k] = 1; }
  return c;
}

BodyState box_body() {
  BodyState b;
  b.shape = 1;
  b.half[0] = 0.035; b.half[1] = 0.014; b.half[2] = 0.027;
  return b;
}

// Cubic lattice filling [-0.1, 0.1]^3, skipping beads that overlap the body
// grown by `cavity_m` (signed distance < r + cavity).
ParticleArrays lattice(const BodyState& b, double cavity_m) {
  ParticleArrays p;
  for (double x = -0.1; x <= 0.1; x += 2 * kR)
    for (double y = -0.1; y <= 0.1; y += 2 * kR)
      for (double z = -0.1; z <= 0.1; z += 2 * kR) {
        double n[3];
        const double q[3] = {x + 1e-4, y + 2e-4, z + 3e-4};  // off the body's symmetry planes
        if (detail::shape_distance(b, q, n) < kR + cavity_m) continue;
        p.push(q[0], q[1], q[2], kR);
      }
  return p;
}

}  // namespace

TEST(DemShell, LatticeAroundABodyHasTheLatticeSolidFraction) {
  // A shell 4 lattice periods thick away from the body (the beads touching
  // the body removed, as any start must): pi/6 = 0.5236 on average.
  BodyState b = box_body();
  const ParticleArrays p = lattice(b, 0.0);
  BodyState outer = b;
  for (double& h : outer.half) h += 2 * kR;  // the shell starts one bead diameter out
  const ShellPacking s = body_shell_packing(outer, p, open_box(), 1.0, 8 * kR, kR / 6);
  EXPECT_GT(s.points, 100000);
  EXPECT_NEAR(s.solid_fraction, M_PI / 6, 0.015);
}

TEST(DemShell, CavityAroundTheBodyLowersTheShellFraction) {
  BodyState b = box_body();
  // next to a flat face a lattice of beads that do not overlap the body
  // leaves a layer of points in no bead; a cavity of one more diameter
  // empties the one-diameter shell completely
  const ShellPacking touching = body_shell_packing(b, lattice(b, 0.0), open_box(), 1.0, 2 * kR, kR / 6);
  const ShellPacking cavity = body_shell_packing(b, lattice(b, 2 * kR), open_box(), 1.0, 2 * kR, kR / 6);
  EXPECT_GT(touching.solid_fraction, 0.2);
  EXPECT_LT(touching.solid_fraction, M_PI / 6);
  EXPECT_EQ(cavity.solid_fraction, 0.0);
  // points above the bed's surface are not bed: a surface at the body's top
  // halves the shell's points
  const ShellPacking half = body_shell_packing(b, lattice(b, 0.0), open_box(), 0.0, 2 * kR, kR / 6);
  EXPECT_NEAR(static_cast<double>(half.points) / touching.points, 0.5, 0.02);
}
