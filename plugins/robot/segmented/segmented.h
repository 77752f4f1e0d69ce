#pragma once
// The limbless robot of docs/model.md §3: N rigid segments in a chain, head at +x,
// joined by N-1 actuated revolute joints with vertical axes.
#include <scincus/locomotion/robot.h>
#include <scincus/scincus.h>

namespace scincus::robot {

struct SegmentedParams {
  int segments = 7;
  double length_m = 0.48;   // overall, joint-to-joint segments of length_m / N
  double width_m = 0.028;
  double height_m = 0.054;
  double mass_kg = 0.83;    // spread evenly over the segments
  MotionMode motion = MotionMode::FreeHeave;
  Vec3 center_m = Vec3(0, 0, 0.027);  // centre of the straight body
  double yaw_rad = 0.0;               // heading of the head (0: +x)
  double max_torque_N_m = 50.0;       // per joint motor limit
  bool flat_ends = false;             // boxes joint to joint instead of half discs at the joints
};

SegmentedParams segmented_params_from(const ParamSet& params);
std::vector<ParamDecl> segmented_param_decls();

class SegmentedRobot : public RobotPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit SegmentedRobot(const SegmentedParams& params) : params_(params) {}
  void setup(World& world) override;

 private:
  SegmentedParams params_;
};

}  // namespace scincus::robot
