#include "cap_law.h"

#include <algorithm>
#include <cmath>

#include "rft_law.h"

namespace scincus::rft {

Eigen::Vector3d CapLaw::table_at(double psi_rad) const {
  const double psi = std::clamp(psi_rad * 180.0 / kPi, psi_deg.front(), psi_deg.back());
  size_t k = 1;
  while (k + 1 < psi_deg.size() && psi_deg[k] < psi) ++k;
  const double u = (psi - psi_deg[k - 1]) / (psi_deg[k] - psi_deg[k - 1]);
  auto at = [&](const std::vector<double>& f) { return f[k - 1] + u * (f[k] - f[k - 1]); };
  return Eigen::Vector3d(at(leading_f_par_N_m), at(trailing_f_par_N_m), at(f_perp_N_m));
}

Eigen::Vector2d CapLaw::force(const Eigen::Vector2d& v, const Eigen::Vector2d& outward, double reg) const {
  const AxisMotion m = axis_motion(v, outward);
  if (!(m.speed > 0) || empty()) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d f = table_at(m.psi);
  // The cap leads when it moves out of the body. Broadside (c = 0) the
  // leading row applies; there the DEM's tables squeeze both caps inward
  // (leading F_par > 0, trailing < 0), so the force changes by their
  // difference only as c changes sign.
  const double fp = m.c >= 0 ? f.x() : -f.y();
  const double fn = f.z() * (m.s >= 0 ? 1.0 : -1.0);
  return -speed_ramp(m.speed, reg) * (fp * m.t + fn * m.n);
}

void CapLaw::split_axial(double share) {
  for (size_t k = 0; k < psi_deg.size(); ++k) {
    const double total = leading_f_par_N_m[k] + trailing_f_par_N_m[k];
    leading_f_par_N_m[k] = share * total;
    trailing_f_par_N_m[k] = (1.0 - share) * total;
  }
}

double CapLaw::max_force_N_m() const {
  double best = 0.0;
  for (size_t k = 0; k < psi_deg.size(); ++k)
    best = std::max({best, std::hypot(leading_f_par_N_m[k], f_perp_N_m[k]),
                     std::hypot(trailing_f_par_N_m[k], f_perp_N_m[k])});
  return best;
}

}  // namespace scincus::rft
