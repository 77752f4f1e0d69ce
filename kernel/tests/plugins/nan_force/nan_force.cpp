#include <scincus/scincus.h>

#include <cmath>

namespace {
class NanForce : public scincus::ContactPlugin {
 public:
  explicit NanForce(const scincus::ParamSet& p) : after_s_(p.real("after_s")), max_dt_s_(p.real("max_dt_s")) {}
  double max_stable_dt_s(const scincus::World&) const override { return max_dt_s_; }
  void apply_forces(scincus::World& world) override {
    if (world.time_s() < after_s_ || world.body_count() == 0) return;
    world.add_central_force(world.body(0), scincus::Vec3(NAN, 0, 0));
  }

 private:
  double after_s_;
  double max_dt_s_;
};
}  // namespace

SCINCUS_PLUGIN_LIBRARY(test_nan_force) {
  using namespace scincus;
  registry.add(PluginInfo{kind::kContact, "nan_force", "1.0", "test: pushes with NaN after after_s",
                          {real_param("after_s", 0.01, "s", "time of the first NaN force"),
                           real_param("max_dt_s", 1.0, "s", "the time step limit it reports")},
                          [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                            return std::make_unique<NanForce>(p);
                          }});
}
