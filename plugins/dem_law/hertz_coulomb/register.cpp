// The "dem_law" plugin hertz_coulomb: Engine<HertzCoulomb> for the dem plugin.
#include <scincus/scincus.h>

#include "hertz_coulomb.h"
#include "scincus/dem/engine.h"

SCINCUS_PLUGIN_LIBRARY(hertz_coulomb) {
  using namespace scincus;
  using dem::HertzCoulomb;
  const HertzCoulomb::Params d;
  PluginInfo info{
      "dem_law", HertzCoulomb::kName, "1.0",
      "Hertz normal force with viscoelastic damping and regularised Coulomb friction (docs/model.md §1)",
      {
          real_param("k", d.k, "kg s^-2 m^-1/2", "hardness: F_n = k delta^1.5 + G_n v_n delta^0.5").above(0),
          real_param("G_n", d.G_n, "kg m^-1/2 s^-1", "viscoelastic damping constant").at_least(0),
          real_param("mu_pp", d.mu_pp, "1", "particle-particle Coulomb friction").range(0, 10),
          real_param("mu_bp", d.mu_bp, "1", "particle-body Coulomb friction").range(0, 10),
          real_param("gamma_t_coef", d.gamma_t_coef, "kg m^-1/2 s^-1",
                     "friction regularisation: F_t = -min(mu F_n, gamma_t_coef sqrt(delta) |v_t|) (10 G_n, as LAMMPS and LIGGGHTS)")
              .at_least(0),
          choice_param("tangential", "viscous", {"viscous", "history"},
                       "friction model: viscous = the regularised Coulomb law above (the study's); history = "
                       "elastic tangential spring per contact capped at mu F_n (Cundall-Strack, as Hertz-Mindlin codes)"),
          real_param("kt_over_kn", d.kt_over_kn, "1",
                     "history: tangential stiffness over the normal contact stiffness 1.5 k sqrt(delta) "
                     "(Mindlin's 2(1-nu)/(2-nu), nu = 0.3)")
              .range(1e-3, 10),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
        HertzCoulomb::Params q;
        q.k = p.real("k");
        q.G_n = p.real("G_n");
        q.mu_pp = p.real("mu_pp");
        q.mu_bp = p.real("mu_bp");
        q.gamma_t_coef = p.real("gamma_t_coef");
        q.history = p.choice("tangential") == "history";
        q.kt_over_kn = p.real("kt_over_kn");
        return std::make_unique<dem::LawPluginT<HertzCoulomb>>(q);
      }};
  info.outputs = {};  // a pair law writes nothing: the dem plugin reports for it
  registry.add(std::move(info));
}
