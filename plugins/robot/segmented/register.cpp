#include "segmented.h"

SCINCUS_PLUGIN_LIBRARY(segmented) {
  using namespace scincus;
  PluginInfo info{kind::kRobot, "segmented", "1.0",
                  "limbless chain of N vertical-prism segments with actuated yaw joints (docs/model.md §3)",
                  robot::segmented_param_decls(),
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<robot::SegmentedRobot>(robot::segmented_params_from(p));
                  }};
  info.outputs = {};  // writes nothing itself: the sensors measure the chain
  registry.add(std::move(info));
}
