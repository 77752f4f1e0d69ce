#pragma once
// The `rft` contact plugin: resistive forces on World bodies (the
// `rft_prediction` sensor, plugins/sensor/rft_prediction, uses the same laws).
#include <scincus/scincus.h>

#include <string>
#include <vector>

#include "medium_param.h"
#include "quasi_static.h"

namespace scincus::rft {

std::vector<ParamDecl> contact_param_decls();

/// One RFT element of a body, in the body's own frame.
struct BodyElement {
  Vec3 position_m = Vec3::Zero();
  Vec3 axis = Vec3::UnitX();     // plane law: the element's axis
  Vec3 normal = Vec3::UnitZ();   // surface law: outward normal
  double size = 0.0;             // plane law: length (m); surface law: area (m^2)
  int cap_side = 0;              // plane law: +1 on the front cap (body +x), -1 on the back cap, 0 elsewhere
};

/// Elements of a body for the plane law: its axis (body x) cut into pieces
/// of at most `element_length_m`, with an end cap of width/2 at each end that
/// is not a joint (`cap_front`, `cap_back`). Spheres have no axis: none.
std::vector<BodyElement> plane_elements(const Shape& shape, double element_length_m, bool cap_front, bool cap_back);
/// Surface elements of a body for the 3D law (outward normals, areas), at
/// most `element_length_m` on a side.
std::vector<BodyElement> surface_elements(const Shape& shape, double element_length_m);
/// Vertical extent of a shape (for immersion of the plane law).
double shape_height_m(const Shape& shape);

class RftContact : public ContactPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit RftContact(const ParamSet& p);
  void setup(World& world) override;
  double max_stable_dt_s(const World& world) const override;
  void apply_forces(World& world) override;
  void finish(World& world) override;
  void save_state(StateWriter& out) const override { out.value(max_force_N_); }
  void load_state(StateReader& in) override { in.value(max_force_N_); }

 private:
  struct BodyModel {
    BodyHandle handle;
    std::vector<BodyElement> elements;
    double height_m = 0.0;
  };
  void body_wrench(const BodyModel& m, const Pose& pose, const Vec3& v0, const Vec3& w, Vec3& force,
                   Vec3& torque) const;
  ParamSet p_;
  Medium medium_;
  bool surface_ = false;
  bool implicit_ = false;
  double surface_z_m_ = 0.0;
  double regularization_m_s_ = 0.0;
  bool depth_linear_ = false;
  std::vector<BodyModel> bodies_;
  double max_force_N_ = 0.0;  // largest force on one body so far (summary)
};

}  // namespace scincus::rft
