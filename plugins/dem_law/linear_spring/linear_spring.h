#pragma once
// Linear spring-dashpot with regularised Coulomb friction (the second law,
// proving the law mechanism; a common DEM baseline):
//
//   F_n = k_n delta + gamma_n v_n,  clamped at 0
//   F_t = -min(mu F_n, gamma_t |v_t|) v_t / |v_t|
//
// Defaults give the study's small pair (m_eff = 5.44e-5 kg) about the Hertz
// law's contact time at 0.5 m/s (t_c = pi sqrt(m_eff / k_n) = 5.2e-4 s) and a
// restitution near 0.85 (zeta = gamma_n / (2 sqrt(m_eff k_n)) = 0.052).
// No tangential spring. Lever arm r - delta/2 (engine).
#include <cmath>
#include <cstdio>
#include <string>

namespace scincus::dem {

struct LinearSpring {
  static constexpr const char* kName = "linear_spring";
  static constexpr bool kNeedsPairProperties = false;
  static constexpr bool kHasElasticEnergy = true;

  struct Params {
    double k_n = 2000.0;    // N/m
    double gamma_n = 0.034; // kg/s
    double gamma_t = 0.5;   // kg/s, sliding-direction regularisation
    double mu_pp = 0.08;
    double mu_bp = 0.27;
  };

  static double mu_pp(const Params& p) { return p.mu_pp; }
  static double mu_bp(const Params& p) { return p.mu_bp; }

  static inline void normal(const Params& p, double delta, double vn, double, double, double& fn,
                            double& gamma_t) {
    fn = p.k_n * delta + p.gamma_n * vn;
    gamma_t = p.gamma_t;
  }

  static double elastic_energy(const Params& p, double delta, double) { return 0.5 * p.k_n * delta * delta; }

  /// Undamped half period pi sqrt(m/k) (independent of speed).
  static double contact_duration(const Params& p, double m_eff, double, double) {
    return M_PI * std::sqrt(m_eff / p.k_n);
  }

  static std::string describe(const Params& p) {
    char b[256];
    std::snprintf(b, sizeof b, "linear_spring k_n=%.17g gamma_n=%.17g gamma_t=%.17g mu_pp=%.17g mu_bp=%.17g",
                  p.k_n, p.gamma_n, p.gamma_t, p.mu_pp, p.mu_bp);
    return b;
  }
  static std::string describe_without_bodies(const Params& p) {
    char b[256];
    std::snprintf(b, sizeof b, "linear_spring k_n=%.17g gamma_n=%.17g gamma_t=%.17g mu_pp=%.17g", p.k_n, p.gamma_n,
                  p.gamma_t, p.mu_pp);
    return b;
  }
};

}  // namespace scincus::dem
