#pragma once
// The drag of a free end cap (the half disc at the robot's head front and its
// tail back, docs/model.md §3), apart from the in-plane law of the body's
// straight parts. A lone rod dragged along its axis meets most of its drag on
// its caps (docs/results.md, "RFT"): the straight part's law, given to a cap
// per unit of its length, misses that.
//
// The law is a table from the DEM: at angles psi between the velocity and the
// axis, the force on one cap per unit of its length (w/2), along the axis for
// the cap that leads (moves out of the body) and for the one that trails, and
// across it (the same for both: at psi = 90 deg neither leads). The DEM bed
// measures each cap's share of a lone rod's drag (`sensor/drag_force`).
#include <Eigen/Core>
#include <vector>

namespace scincus::rft {

struct CapLaw {
  std::vector<double> psi_deg;             // ascending, from 0 to 90
  std::vector<double> leading_f_par_N_m;   // opposing the velocity's part along the axis, on the leading cap
  std::vector<double> trailing_f_par_N_m;  // the same on the trailing cap
  std::vector<double> f_perp_N_m;          // opposing the velocity's part across the axis, on either cap

  bool empty() const { return psi_deg.empty(); }

  /// (leading F_par, trailing F_par, F_perp) at psi in [0, pi/2], linear in
  /// psi between the table's angles (N/m).
  Eigen::Vector3d table_at(double psi_rad) const;

  /// Force per unit length of one cap (N/m) whose outward direction (out of
  /// the body through the cap) is `outward`, moving with `velocity` in the
  /// plane; the ramp below `regularization_m_s` is the plane law's.
  Eigen::Vector2d force(const Eigen::Vector2d& velocity, const Eigen::Vector2d& outward,
                        double regularization_m_s) const;

  /// Gives `share` of the two caps' axial force to the leading one at every
  /// angle (the split a lone rod's total cannot tell by itself).
  void split_axial(double share);

  /// The largest force per unit length either cap gets at any angle (N/m).
  double max_force_N_m() const;
};

}  // namespace scincus::rft
