// The "dem_law" plugin linear_spring: Engine<LinearSpring> for the dem plugin.
#include <scincus/scincus.h>

#include "linear_spring.h"
#include "scincus/dem/engine.h"

SCINCUS_PLUGIN_LIBRARY(linear_spring) {
  using namespace scincus;
  using dem::LinearSpring;
  const LinearSpring::Params d;
  PluginInfo info{
      "dem_law", LinearSpring::kName, "1.0", "linear spring-dashpot normal force with regularised Coulomb friction",
      {
          real_param("k_n", d.k_n, "N/m", "normal stiffness: F_n = k_n delta + gamma_n v_n").above(0),
          real_param("gamma_n", d.gamma_n, "kg s^-1", "normal damping").at_least(0),
          real_param("gamma_t", d.gamma_t, "kg s^-1", "friction regularisation: F_t = -min(mu F_n, gamma_t |v_t|)")
              .at_least(0),
          real_param("mu_pp", d.mu_pp, "1", "particle-particle Coulomb friction").range(0, 10),
          real_param("mu_bp", d.mu_bp, "1", "particle-body Coulomb friction").range(0, 10),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
        LinearSpring::Params q;
        q.k_n = p.real("k_n");
        q.gamma_n = p.real("gamma_n");
        q.gamma_t = p.real("gamma_t");
        q.mu_pp = p.real("mu_pp");
        q.mu_bp = p.real("mu_bp");
        return std::make_unique<dem::LawPluginT<LinearSpring>>(q);
      }};
  info.outputs = {};  // a pair law writes nothing: the dem plugin reports for it
  registry.add(std::move(info));
}
