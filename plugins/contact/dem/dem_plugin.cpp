// Registers the `dem` contact plugin: the scene side (dem.cpp) around the
// law plugin's own engine, Engine<Law>.
#include <scincus/scincus.h>

#include "scincus/dem/dem_contact.h"

SCINCUS_PLUGIN_LIBRARY(dem) {
  using namespace scincus;
  PluginInfo info{kind::kContact, "dem", "1.0", "granular bed of spheres (DEM), coupled to every body of the world",
                  contact::dem_param_decls(),
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return contact::make_dem_contact(p); }};
  info.outputs = contact::dem_output_decls();
  registry.add(std::move(info));
}
