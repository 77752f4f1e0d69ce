// A rigid flat floor (docs/model.md §6.7): a static Bullet plane under the robot,
// Coulomb friction, optionally anisotropic in each body's own frame.
#include <scincus/scincus.h>

namespace scincus::contact {

class RigidFloor : public ContactPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit RigidFloor(const ParamSet& p)
      : height_m_(p.real("height_m")), friction_(p.real("friction")),
        forward_to_lateral_(p.real("forward_to_lateral")) {}

  void setup(World& world) override {
    RigidPlaneDesc plane;
    plane.normal = Vec3::UnitZ();
    plane.offset_m = height_m_;
    plane.friction = friction_;
    // Along a segment's own x axis (the body axis) friction is scaled by the
    // ratio; across it, it is `friction`.
    plane.anisotropic_friction = Vec3(forward_to_lateral_, 1.0, 1.0);
    world.add_rigid_plane(plane);
  }
  // The multibody solver applies floor contacts itself.
  void apply_forces(World&) override {}

 private:
  double height_m_, friction_, forward_to_lateral_;
};

}  // namespace scincus::contact

SCINCUS_PLUGIN_LIBRARY(rigid_floor) {
  using namespace scincus;
  PluginInfo info{
      kind::kContact, "rigid_floor", "1.0", "static rigid plane z = height_m with Coulomb friction (Bullet)",
      {
          real_param("height_m", 0.0, "m", "height of the floor surface"),
          real_param("friction", 0.3, "1", "Coulomb friction coefficient (lateral one if anisotropic)").range(0, 10),
          real_param("forward_to_lateral", 1.0, "1",
                     "ratio of friction along the body axis to across it (1: isotropic; a snake: 0.1)")
              .above(0).range(0, 100),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<contact::RigidFloor>(p); }};
  info.outputs = {};  // writes nothing: the multibody solver applies its contacts
  registry.add(std::move(info));
}
