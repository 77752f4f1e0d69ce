// The `lammps_bed` contact plugin: the dem plugin's bed, bodies and outputs
// (dem_contact.h) with the particles stepped by LAMMPS over the run's MPI
// processes (lammps_engine.h).
#include <mpi.h>
#include <scincus/scincus.h>

#include "lammps_engine.h"
#include "scincus/dem/dem_contact.h"

namespace scincus::contact {
namespace {

std::unique_ptr<PluginBase> make_lammps_bed(const ParamSet& p) {
  const ParamSet& law = p.plugin("law");
  if (law.type_name != dem::HertzCoulomb::kName)
    throw p.error("law", "lammps_bed expresses the study's law only (hertz_coulomb: LAMMPS pair granular hertz with "
                         "viscoelastic damping); '" + law.type_name + "' has no LAMMPS counterpart here (use the dem "
                         "plugin for it)");
  if (law.choice("tangential") != "viscous")
    throw p.error("law", "lammps_bed: tangential: history is not mapped to LAMMPS yet (its contact springs would need "
                         "LAMMPS's tangential linear_history and a body-contact history of their own): use "
                         "tangential: viscous, or the dem plugin");
  if (p.real("sleep_speed_m_s") > 0)
    throw p.error("sleep_speed_m_s", "sleeping particles are the dem engine's: lammps_bed steps every particle");
  dem::HertzCoulomb::Params q;
  q.k = law.real("k");
  q.G_n = law.real("G_n");
  q.mu_pp = law.real("mu_pp");
  q.mu_bp = law.real("mu_bp");
  q.gamma_t_coef = law.real("gamma_t_coef");
  if (!(q.G_n > 0))
    throw p.error("law", "lammps_bed: G_n = 0 cannot be mapped (LAMMPS's friction damping is a multiple of G_n)");
  DemEngineHooks hooks;
  hooks.engine_name = "lammps " + std::to_string(LammpsEngine::library_version()) + ", " +
                      std::to_string(LammpsEngine::mpi_size()) + " MPI process(es)";
  hooks.checkpoints = false;
  hooks.view_on_demand = true;
  const std::string slip_key = p.path + ".slip_velocity";
  hooks.make_engine = [q, law, slip_key](World& world, const dem::EngineConfig& config, const ParamSet&) {
    // LAMMPS takes the rolling part of the slip from the full radii: the
    // dem plugin's law with slip_velocity: full_radius, not its default.
    if (!config.slip_at_full_radius) {
      const std::string w = slip_key + ": LAMMPS computes the slip with the full radii (slip_velocity: full_radius); "
                                       "this run's bed differs from the dem plugin's default contact_point law by that";
      world.log(World::LogLevel::Warning, "lammps_bed", w);
      world.summary().add_warning(w);
    }
    LammpsBedConfig c;
    c.engine = config;
    c.law = q;
    // LAMMPS's own log (its errors end the process: their message is there)
    if (LammpsEngine::mpi_rank() == 0 && !world.output_dir().empty()) c.log_path = world.output_path("lammps.log");
    c.make_reference_engine = [law, config]() {
      std::unique_ptr<PluginBase> holder = default_registry().create("dem_law", law);
      auto* plugin = static_cast<dem::LawPlugin*>(holder.get());
      return plugin->make_engine(config);  // the engine owns nothing of the law plugin
    };
    return std::unique_ptr<dem::EngineBase>(new LammpsEngine(std::move(c)));
  };
  // The first process prepares (or loads) the bed and caches it; the others
  // wait for it, then load the same bed from the cache.
  hooks.before_prepare = [] {
    if (LammpsEngine::mpi_rank() > 0) MPI_Barrier(MPI_COMM_WORLD);
  };
  hooks.after_prepare = [] {
    if (LammpsEngine::mpi_rank() == 0 && LammpsEngine::mpi_size() > 1) MPI_Barrier(MPI_COMM_WORLD);
  };
  return make_dem_contact(p, std::move(hooks));
}

}  // namespace
}  // namespace scincus::contact

SCINCUS_PLUGIN_LIBRARY(lammps_bed) {
  using namespace scincus;
  PluginInfo info{kind::kContact, "lammps_bed", "1.0",
                  "the dem plugin's granular bed stepped by LAMMPS over MPI processes (mpirun -np N scincus run)",
                  contact::dem_param_decls(), &contact::make_lammps_bed};
  info.outputs = contact::dem_output_decls();
  info.outputs.push_back(summary_key("dem_engine", "", "the LAMMPS version and the number of MPI processes"));
  info.multi_process = true;
  registry.add(std::move(info));
}
