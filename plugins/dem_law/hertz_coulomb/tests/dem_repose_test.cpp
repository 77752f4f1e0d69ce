// The angle of repose of the study's beads (hertz_coulomb, mu_pp = 0.08 for
// grains and walls, no rolling resistance): a column 20 PD tall and 10 PD
// long, poured against the end wall of a channel 5 PD wide, is released when
// the channel is lengthened to 150 PD, and the slope of what it leaves is
// measured from its surface profile 0.5 s and 1 s later. Measured: flank
// 2.9 deg (history) and 3.3 deg (viscous) at 0.5 s, still spreading; at 1 s
// a monolayer covers the whole channel in both (1.0 deg): spheres with this
// little friction and free rolling hold no heap, whatever the tangential
// model. The test holds that claim (both flanks under 6 deg at 0.5 s, every
// bead kept in the channel).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "contact/dem/tests/dem_test_util.h"

using namespace demtest;
using scincus::dem::Engine;
using scincus::dem::HertzCoulomb;

namespace {

constexpr double kPd = 0.00587;
constexpr double kChannelY = 5 * kPd, kColumnX = 10 * kPd, kChannelX = 150 * kPd;

BedSpec column() {
  BedSpec s;
  s.container.hi[0] = kColumnX;
  s.container.hi[1] = kChannelY;
  s.container.hi[2] = 1;
  s.fill_depth = 20 * kPd;
  return s;
}

// Slope angle (degrees) of the heap's free surface: the top of the highest
// bead in each 1-PD bin along x, fitted by a line where it lies between 15%
// and 85% of the heap's height (the flank, without the crest or the toe).
double slope_deg(const ParticleArrays& q) {
  const int bins = static_cast<int>(kChannelX / kPd);
  std::vector<double> top(bins, 0.0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const int b = std::min(bins - 1, std::max(0, static_cast<int>(q.x[i] / kPd)));
    top[b] = std::max(top[b], q.z[i] + q.radius[i]);
  }
  const double h = *std::max_element(top.begin(), top.end());

  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  int n = 0;
  for (int b = 0; b < bins; ++b) {
    if (top[b] < 0.15 * h || top[b] > 0.85 * h) continue;
    const double x = (b + 0.5) * kPd;
    sx += x; sz += top[b]; sxx += x * x; sxz += x * top[b];
    ++n;
  }
  if (n < 3) return NAN;
  const double slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
  return std::atan(-slope) * 180 / M_PI;
}

struct Heap {
  double early_deg, late_deg;
  std::size_t count = 0, inside = 0;  // beads, and beads inside the channel at the end
};

Heap release_column(bool history) {
  HertzCoulomb::Params p;
  p.history = history;
  const SettledBed bed = settle_bed<HertzCoulomb>(column(), p, 30000);
  EngineConfig c;
  c.container = column().container;
  Engine<HertzCoulomb> e(c, p);
  scincus::StateReader in(bed.state.data(), bed.state.size(), "column");
  e.load_state(in);
  scincus::dem::Container wide = column().container;
  wide.hi[0] = kChannelX;  // the gate at x = 10 PD opens
  e.set_container(wide);
  e.run(50000);  // 0.5 s: the column has slumped
  Heap h;
  h.early_deg = slope_deg(e.particles());
  e.run(50000);
  const ParticleArrays q = e.particles();
  h.late_deg = slope_deg(q);
  h.count = q.size();
  for (std::size_t i = 0; i < q.size(); ++i)
    h.inside += q.x[i] > 0 && q.x[i] < kChannelX && q.y[i] > 0 && q.y[i] < kChannelY && q.z[i] > 0;
  return h;
}

}  // namespace

TEST(DemRepose, TheStudysBeadsHoldNoHeapWithEitherFrictionModel) {
  const Heap hist = release_column(true), visc = release_column(false);
  std::printf("angle of repose (mu 0.08): history %.2f then %.2f deg; viscous %.2f then %.2f deg (0.5 s apart)\n",
              hist.early_deg, hist.late_deg, visc.early_deg, visc.late_deg);
  for (const Heap& h : {hist, visc}) {
    ASSERT_TRUE(std::isfinite(h.early_deg));
    EXPECT_GT(h.early_deg, 0.5) << "a flank is there to measure";
    EXPECT_LT(h.early_deg, 6.0) << "no heap steeper than a few degrees";
    EXPECT_GE(h.early_deg, h.late_deg - 0.3) << "it does not steepen";
  }
  EXPECT_EQ(hist.count, visc.count);
  EXPECT_EQ(hist.inside, hist.count);
  EXPECT_EQ(visc.inside, visc.count);
}
