#pragma once
// The quasi-static RFT swimmer (docs/model.md §7): a planar chain of N equal rigid
// segments (or, as N grows, a smooth body) whose joint angles follow the
// travelling wave of docs/model.md §4, in a medium with the in-plane RFT law.
// Granular swimming is noninertial (the drag is far larger than the body's
// inertial forces), so at every instant of the cycle the body's rigid motion
// (velocity V and angular velocity Omega in the plane) is the one that makes
// the net resistive force and torque zero. The solver finds it by Newton
// iteration on these 3 unknowns, integrates the body's position and heading
// over the cycle (RK4), and reports the forward speed and the wave efficiency
// eta = v_x / (f lambda) measured as the swim summary measures them.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cap_law.h"
#include "rft_law.h"

namespace scincus::rft {

/// The body: N segments of length L/N joined at joints on the centreline,
/// each cut into `elements_per_segment` elements; with `end_caps`, the
/// half discs at the head and the tail (w/2 each, docs/model.md §3) are elements
/// too (the discs at the joints overlap their neighbours and add nothing).
struct ChainBody {
  int segments = 7;
  double length_m = 0.48;
  double width_m = 0.028;
  bool end_caps = true;
  int elements_per_segment = 8;
  int elements_per_cap = 2;
};

/// beta(i, t) = sign * beta0 * xi * sin(2 pi xi i / N - 2 pi f t), i = 1..N-1.
struct WaveGait {
  double amplitude_rad = 1.0;  // beta0
  double wavelengths = 1.0;    // xi
  double frequency_hz = 1.0;
  bool mirrored = false;       // sign = -1: the mirror image of the gait
  void joint_angles(int segments, double t_s, std::vector<double>& angles_rad) const;
};

struct QsOptions {
  int steps_per_cycle = 32;    // RK4 steps over one cycle (eta converged to ~1e-4)
  double tolerance = 1e-9;     // on the net force / (F0 L) and torque / (F0 L^2)
  int max_iterations = 60;
  // The bed's memory (docs/results.md, "What a swimming segment meets"): with
  // memory_m > 0 the force across each segment element does not follow the
  // law at once but relaxes toward it over the element's own travel,
  // dF/ds = (F_law - F) / memory_m (the force along, and the free caps when
  // the medium gives them a law of their own, keep no memory). The cycle is then marched from the law's own forces
  // until it repeats (eta changing by under 1e-6 from one cycle to the next,
  // at most memory_cycles cycles).
  double memory_m = 0.0;
  bool memory_along = false;   // the force along each element relaxes too (the same travel)
  int memory_cycles = 40;
};

/// One instant of the cycle, in the body frame (origin at the centre of mass
/// of the segments, x axis along their mean heading).
struct QsInstant {
  double t_s = 0.0;
  Eigen::Vector2d velocity_m_s = Eigen::Vector2d::Zero();  // of the centre of mass, body frame
  double angular_velocity_rad_s = 0.0;
  double net_force_N = 0.0;     // |F| left at the solution
  double net_torque_N_m = 0.0;  // |T| about the centre of mass left at the solution
  double drag_scale_N = 0.0;    // sum over elements of |f| dl: what "zero" is measured against
  // The medium's force on each segment (head first; its caps included) along
  // its axis (positive toward the head) and across it (positive to its left).
  std::vector<double> segment_force_along_N, segment_force_across_N;
  // With memory: each element's force across (and along) its axis per unit
  // length at this instant (the state the next instant relaxes from).
  std::vector<double> element_across_N_m, element_along_N_m;
  int iterations = 0;
  bool converged = false;
};

struct QsResult {
  double forward_speed_m_s = 0.0;  // centre-of-mass travel per cycle along the mean heading / period
  double lateral_speed_m_s = 0.0;  // across it (zero by symmetry for a symmetric gait)
  double rotation_per_cycle_rad = 0.0;
  double wavelength_m = 0.0;       // head-to-tail extent / xi, averaged over the cycle
  double A_over_lambda = 0.0;      // of the prescribed shape, averaged over the cycle
  double wave_speed_m_s = 0.0;     // f lambda
  double wave_efficiency = 0.0;    // forward speed / wave speed
  double body_lengths_per_cycle = 0.0;
  double max_relative_force = 0.0;   // max over instants of |F| / drag scale
  double max_relative_torque = 0.0;  // max over instants of |T| / (drag scale * L)
  bool converged = true;
  int cycles = 1;                  // cycles marched (with memory: until the cycle repeats)
  int solves = 0;
  int max_iterations_used = 0;
  // The medium's force on each segment (head first), as sensor/segment_forces
  // measures it in a DEM bed, averaged over the cycle's instants: along the
  // segment's axis (positive toward the head) and the magnitude across it.
  std::vector<double> segment_force_along_N;
  std::vector<double> segment_force_across_abs_N;
  std::vector<QsInstant> instants;   // the RK4 nodes, in time order
};

/// Element geometry in the body frame at one instant.
struct BodyElements {
  std::vector<Eigen::Vector2d> position_m;   // element centres
  std::vector<Eigen::Vector2d> axis;         // unit tangents (toward the head)
  std::vector<Eigen::Vector2d> shape_velocity_m_s;  // d/dt of position in the body frame
  std::vector<double> length_m;
  std::vector<int> cap_side;  // +1: the head's front cap, -1: the tail's back cap, 0: a segment's element
  std::vector<int> segment;   // the segment each element belongs to (0: the head; caps to their segment)
};

class QuasiStaticSwimmer {
 public:
  /// `caps`, when not empty, is the law of the head's and tail's free caps
  /// (the plane law acts on every other element).
  QuasiStaticSwimmer(ChainBody body, WaveGait gait, PlaneLaw law, QsOptions options = {}, CapLaw caps = {});

  /// Elements at time t in the body frame.
  BodyElements elements(double t_s) const;
  /// Net force (x, y) and torque (z) on the body at time t for a rigid body
  /// motion (V, Omega) in the body frame.
  Eigen::Vector3d net_load(const BodyElements& e, const Eigen::Vector3d& motion) const;
  /// The rigid motion (Vx, Vy, Omega) making the net load zero at time t.
  QsInstant solve_instant(double t_s, const Eigen::Vector3d& guess) const;
  /// One cycle.
  QsResult solve_cycle() const;

  const ChainBody& body() const { return body_; }
  const WaveGait& gait() const { return gait_; }

 private:
  void shape(double t_s, std::vector<Eigen::Vector2d>& pos, std::vector<Eigen::Vector2d>& axis,
             std::vector<double>& len) const;
  ChainBody body_;
  WaveGait gait_;
  PlaneLaw law_;
  QsOptions options_;
  CapLaw caps_;
  // The force across relaxed from `across_before` over `dt_s` (with memory).
  struct Relaxation {
    const QsInstant* before = nullptr;
    double dt_s = 0.0;
  };
  QsInstant solve(double t_s, const Eigen::Vector3d& guess, const Relaxation& memory) const;
  QsResult measure_cycle(const std::vector<QsInstant>& nodes) const;
  /// The force per unit length on element i moving with v.
  Eigen::Vector2d element_force(const BodyElements& e, size_t i, const Eigen::Vector2d& v,
                                const Relaxation& memory) const;
  Eigen::Vector3d net_load(const BodyElements& e, const Eigen::Vector3d& motion, const Relaxation& memory) const;
};

}  // namespace scincus::rft
