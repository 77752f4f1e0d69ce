// A sensor with state (how many steps it saw) that neither saves it nor says
// it supports checkpoints: a resumed run would restart its count at zero, so
// the kernel must refuse to checkpoint a scene that holds it. Every instance
// writes the same summary key: two of them in one scene must be an error.
#include <scincus/scincus.h>

namespace {
class CountingSensor : public scincus::SensorPlugin {
 public:
  void sample(scincus::World&) override { ++samples_; }
  void finish(scincus::World& world) override { world.summary().set("samples_counted", samples_); }

 private:
  long long samples_ = 0;
};
}  // namespace

SCINCUS_PLUGIN_LIBRARY(test_counting_sensor) {
  using namespace scincus;
  registry.add(PluginInfo{kind::kSensor, "counting_sensor", "1.0", "test: counts steps, keeps no checkpoint", {},
                          [](const ParamSet&) -> std::unique_ptr<PluginBase> {
                            return std::make_unique<CountingSensor>();
                          }});
}
