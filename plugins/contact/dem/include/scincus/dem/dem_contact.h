#pragma once
// The `dem` contact plugin's scene side (container, bed preparation and
// cache, bodies and their insertion, time-step check, snapshots, summary)
// around an engine that steps the bed: the law plugin's own Engine<Law>, or
// another engine with the same contract (the lammps_bed plugin's LAMMPS).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scincus/dem/types.h"
#include "scincus/output.h"
#include "scincus/param.h"
#include "scincus/plugin.h"

namespace scincus {
class World;
}

namespace scincus::contact {

/// What a plugin built on the dem scene side changes in it.
struct DemEngineHooks {
  /// The engine that steps the run, from the run's engine settings and the
  /// `law:` parameters; empty: the law plugin's Engine<Law>. A bed to pour
  /// is then poured (or loaded from the bed cache) by the law's own engine
  /// and handed to this one with set_particles.
  std::function<std::unique_ptr<dem::EngineBase>(World& world, const dem::EngineConfig& config, const ParamSet& law)>
      make_engine;
  /// Around the bed preparation, also when it throws (lammps_bed: the first
  /// MPI process prepares and caches the bed while the others wait, then
  /// load it from the cache).
  std::function<void()> before_prepare, after_prepare;
  bool checkpoints = true;  // false: a checkpointed run is refused, naming the plugin
  // The engine's view costs work (lammps_bed: a gather from every process):
  // the BedView service is refreshed after a step only when some plugin has
  // looked it up (World::service_sought), not for nothing.
  bool view_on_demand = false;
  std::string engine_name;  // non-empty: the summary's "dem_engine"
};

std::unique_ptr<PluginBase> make_dem_contact(const ParamSet& params, DemEngineHooks hooks = {});
/// The dem plugin's parameters and outputs, for plugins built on it.
std::vector<ParamDecl> dem_param_decls();
std::vector<OutputDecl> dem_output_decls();

}  // namespace scincus::contact
