// The bed cache key (bed_key): every field that changes a poured bed changes
// the key, the thread count (round-off only) does not, and the law's part
// follows its description: k, G_n, mu_pp, the friction model each key the
// bed, mu_bp only when the walls use it.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "dem_test_util.h"

using namespace scincus::dem;

namespace {

std::string law_text(const HertzCoulomb::Params& p, bool wall_friction_body) {
  EngineConfig c;
  c.wall_friction_body = wall_friction_body;
  return Engine<HertzCoulomb>(c, p).bed_law_description();
}

BedSpec base_spec() {
  BedSpec s;
  s.law = law_text(HertzCoulomb::Params{}, false);
  return s;
}

}  // namespace

TEST(DemBedKey, EveryFieldOfTheBedChangesTheKey) {
  const std::vector<std::pair<const char*, std::function<void(BedSpec&)>>> changes = {
      {"density", [](BedSpec& s) { s.density = 1500; }},
      {"diameter", [](BedSpec& s) { s.diameters[0] = 0.0058; }},
      {"fraction", [](BedSpec& s) { s.fractions = {0.4, 0.6}; }},
      {"fill depth", [](BedSpec& s) { s.fill_depth = 0.1; }},
      {"container length", [](BedSpec& s) { s.container.hi[0] = 1.1; }},
      {"container origin", [](BedSpec& s) { s.container.lo[1] = 0.01; }},
      {"side walls", [](BedSpec& s) { s.container.side_y = false; }},
      {"gravity", [](BedSpec& s) { s.gravity = 9.8; }},
      {"seed", [](BedSpec& s) { s.seed = 2; }},
      {"preparation step", [](BedSpec& s) { s.prep_dt = 5e-6; }},
      {"settling criterion", [](BedSpec& s) { s.settle_ke_ratio = 1e-5; }},
      {"relaxation", [](BedSpec& s) { s.relax_s = 0.05; }},
      {"k", [](BedSpec& s) { HertzCoulomb::Params p; p.k = 1.6e6; s.law = law_text(p, false); }},
      {"G_n", [](BedSpec& s) { HertzCoulomb::Params p; p.G_n = 0.5; s.law = law_text(p, false); }},
      {"mu_pp", [](BedSpec& s) { HertzCoulomb::Params p; p.mu_pp = 0.3; s.law = law_text(p, false); }},
      {"gamma_t_coef", [](BedSpec& s) { HertzCoulomb::Params p; p.gamma_t_coef = 200; s.law = law_text(p, false); }},
      {"history", [](BedSpec& s) { HertzCoulomb::Params p; p.history = true; s.law = law_text(p, false); }},
      {"mu_bp with body walls", [](BedSpec& s) { HertzCoulomb::Params p; p.mu_bp = 0.5; s.law = law_text(p, true); }},
  };
  const std::string base = bed_key(base_spec());
  std::set<std::string> keys{base};
  for (const auto& [what, change] : changes) {
    BedSpec s = base_spec();
    change(s);
    const std::string k = bed_key(s);
    EXPECT_NE(k, base) << what;
    keys.insert(k);
  }
  EXPECT_EQ(keys.size(), changes.size() + 1) << "two changes gave the same key";
}

TEST(DemBedKey, ThreadCountAndBodyOnlyFrictionDoNotChangeIt) {
  const std::string base = bed_key(base_spec());
  BedSpec threads = base_spec();
  threads.threads = 2;
  EXPECT_EQ(bed_key(threads), base);
  BedSpec mu_bp = base_spec();
  HertzCoulomb::Params p;
  p.mu_bp = 0.6;  // the walls use mu_pp: a bed is poured without bodies
  mu_bp.law = law_text(p, false);
  EXPECT_EQ(bed_key(mu_bp), base);
}
