#pragma once
// The study's pair law (docs/model.md §1), for particle-particle, particle-wall and
// particle-body contacts:
//
//   F_n = k delta^(3/2) + G_n v_n delta^(1/2),  clamped at 0 (no attraction)
//   F_t = -min(mu F_n, gamma_t(delta) |v_t|) v_t / |v_t|
//
// delta: overlap (m); v_n: normal relative speed, positive while approaching;
// v_t: tangential relative velocity at the contact point. There is no
// tangential spring (no contact history). mu = mu_pp between particles and
// mu_bp between a particle and a body (walls: see the dem plugin's
// `wall_friction`).
//
// Regularisation of the sliding direction: gamma_t(delta) = gamma_t_coef *
// sqrt(delta), with gamma_t_coef = 50 kg m^-1/2 s^-1 = 10 G_n by default:
// exactly the tangential damping of the LAMMPS/LIGGGHTS benchmark decks
// (`tangential linear_nohistory 10 0.08`; bench/compare_peers), so benchmarks do
// the same physics. It is large (at the study's typical overlaps of 1e-5 to
// 1e-4 m, full Coulomb friction is reached above a slip of 3 to 30 mm/s) yet
// a factor 3-6 below the explicit stability bound gamma_t * 7 dt / m < 2 at
// dt = 1e-5 s.
//
// Friction lever arm: r - delta/2 (the contact point is the middle of the
// overlap), set by the engine for every law.
//
// `tangential: history` replaces the regularised friction with the standard
// DEM alternative (Cundall-Strack, as Hertz-Mindlin codes): an elastic
// tangential displacement xi per contact, F_t = -(k_t xi + gamma_th v_t),
// capped at mu F_n (sliding at exactly mu F_n against the slip), with
//   k_t      = kt_over_kn * 1.5 k sqrt(delta)   (1.5 k sqrt(delta) = dF_n/ddelta)
//   gamma_th = sqrt(kt_over_kn) * G_n sqrt(delta)  (the normal damping ratio)
// kt_over_kn = 2 (1 - nu) / (2 - nu) = 0.8235 for nu = 0.3 is Mindlin's
// stiffness ratio (what LIGGGHTS' hertz/mindlin uses). This is not the
// study's law (it has no tangential spring) but a different model of the same
// Coulomb limit, kept for comparison with LAMMPS/LIGGGHTS/Chrono results.
#include <cmath>
#include <cstdio>
#include <string>

namespace scincus::dem {

struct HertzCoulomb {
  static constexpr const char* kName = "hertz_coulomb";
  static constexpr bool kNeedsPairProperties = false;  // the law uses neither R_eff nor m_eff
  static constexpr bool kHasElasticEnergy = true;

  struct Params {
    double k = 2.0e5;            // kg s^-2 m^-1/2 (hardness)
    double G_n = 5.0;            // kg m^-1/2 s^-1 (viscoelastic constant)
    double mu_pp = 0.08;         // particle-particle friction
    double mu_bp = 0.27;         // particle-body friction
    double gamma_t_coef = 50.0;  // kg m^-1/2 s^-1: gamma_t = gamma_t_coef sqrt(delta)
    bool history = false;        // tangential: history (elastic xi per contact) instead of viscous
    double kt_over_kn = 0.8235294117647058;  // history: k_t / (dF_n/ddelta), Mindlin at nu = 0.3
  };

  static double mu_pp(const Params& p) { return p.mu_pp; }
  static bool history(const Params& p) { return p.history; }

  /// History model: tangential stiffness (N/m) and damping (kg/s) at overlap
  /// delta. Branch-free, evaluated in the SIMD loop.
  static inline void tangential_spring(const Params& p, double delta, double& kt, double& gamma_th) {
    const double sd = std::sqrt(delta);
    kt = p.kt_over_kn * 1.5 * p.k * sd;
    gamma_th = std::sqrt(p.kt_over_kn) * p.G_n * sd;
  }
  static double mu_bp(const Params& p) { return p.mu_bp; }

  /// Normal force (before the clamp at 0) and tangential damping coefficient.
  /// Branch-free: the engine evaluates it in a SIMD loop.
  static inline void normal(const Params& p, double delta, double vn, double /*r_eff*/,
                            double /*m_eff*/, double& fn, double& gamma_t) {
    const double sd = std::sqrt(delta);
    fn = sd * (p.k * delta + p.G_n * vn);  // k delta sqrt(delta): not pow(delta, 1.5)
    gamma_t = p.gamma_t_coef * sd;
  }

  /// Elastic energy stored at overlap delta: integral of k delta^1.5.
  static double elastic_energy(const Params& p, double delta, double /*r_eff*/) {
    return 0.4 * p.k * delta * delta * std::sqrt(delta);
  }

  /// Undamped head-on contact duration: m x'' = -k x^1.5 from approach speed v:
  /// delta_max = (5 m v^2 / (4 k))^(2/5), t_c = 2.94325 delta_max / v.
  static double contact_duration(const Params& p, double m_eff, double /*r_eff*/, double v) {
    const double dmax = std::pow(5.0 * m_eff * v * v / (4.0 * p.k), 0.4);
    return 2.9432574 * dmax / v;
  }

  // The viscous law's text is unchanged from before the history model, so
  // its bed cache keys stay valid; the history model's says so and names
  // its stiffness ratio instead of gamma_t_coef (which it does not use).
  static std::string describe(const Params& p) {
    char b[256];
    if (p.history)
      std::snprintf(b, sizeof b, "hertz_coulomb k=%.17g G_n=%.17g mu_pp=%.17g mu_bp=%.17g tangential=history kt_over_kn=%.17g",
                    p.k, p.G_n, p.mu_pp, p.mu_bp, p.kt_over_kn);
    else
      std::snprintf(b, sizeof b, "hertz_coulomb k=%.17g G_n=%.17g mu_pp=%.17g mu_bp=%.17g gamma_t_coef=%.17g",
                    p.k, p.G_n, p.mu_pp, p.mu_bp, p.gamma_t_coef);
    return b;
  }
  static std::string describe_without_bodies(const Params& p) {
    char b[256];
    if (p.history)
      std::snprintf(b, sizeof b, "hertz_coulomb k=%.17g G_n=%.17g mu_pp=%.17g tangential=history kt_over_kn=%.17g",
                    p.k, p.G_n, p.mu_pp, p.kt_over_kn);
    else
      std::snprintf(b, sizeof b, "hertz_coulomb k=%.17g G_n=%.17g mu_pp=%.17g gamma_t_coef=%.17g", p.k, p.G_n,
                    p.mu_pp, p.gamma_t_coef);
    return b;
  }
};

}  // namespace scincus::dem
