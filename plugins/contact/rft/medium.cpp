#include "medium.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace scincus::rft {

namespace {
[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& key,
                       const std::string& what) {
  std::string where = path;
  if (node && node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  throw std::runtime_error(where + ": " + key + ": " + what);
}

double number(const std::string& path, const YAML::Node& map, const std::string& key, bool required,
              double fallback) {
  const YAML::Node v = map[key];
  if (!v) {
    if (required) fail(path, map, key, "missing (a number is required)");
    return fallback;
  }
  try {
    double x = v.as<double>();
    if (!std::isfinite(x)) fail(path, v, key, "must be a finite number");
    return x;
  } catch (const YAML::Exception&) {
    fail(path, v, key, "must be a number");
  }
}

std::vector<double> numbers(const std::string& path, const YAML::Node& map, const std::string& key) {
  const YAML::Node v = map[key];
  std::vector<double> out;
  if (!v) return out;
  if (!v.IsSequence()) fail(path, v, key, "must be a list of numbers");
  try {
    for (const auto& x : v) out.push_back(x.as<double>());
  } catch (const YAML::Exception&) {
    fail(path, v, key, "must be a list of numbers");
  }
  return out;
}

std::string text(const YAML::Node& map, const std::string& key) {
  const YAML::Node v = map[key];
  return v && v.IsScalar() ? v.as<std::string>() : std::string();
}
}  // namespace

Medium load_medium(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot read the RFT medium file");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": an RFT medium file is a YAML mapping");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "format" && k != "name" && k != "description" && k != "plane" && k != "surface" && k != "measured" &&
        k != "caps")
      fail(path, kv.first, k, "unknown key (expected format, name, description, plane, surface, caps, measured)");
  }
  const std::string format = text(root, "format");
  if (!format.empty() && format != "scincus-rft-medium-1")
    fail(path, root["format"], "format", "unknown format '" + format + "' (expected scincus-rft-medium-1)");
  Medium m;
  m.path = path;
  m.name = text(root, "name");
  m.description = text(root, "description");
  if (const YAML::Node p = root["plane"]) {
    if (!p.IsMap()) fail(path, p, "plane", "must be a mapping");
    const std::string form = p["form"] ? p["form"].as<std::string>() : "maladen2009";
    if (form != "maladen2009") fail(path, p["form"], "plane.form", "unknown law '" + form + "' (expected maladen2009)");
    m.has_plane = true;
    m.plane.C_S_N_m = number(path, p, "C_S_N_m", true, 0);
    m.plane.C_F_N_m = number(path, p, "C_F_N_m", true, 0);
    m.plane.C_L_N_m = number(path, p, "C_L_N_m", true, 0);
    m.plane.gamma = number(path, p, "gamma", true, 0);
    m.plane.reference_depth_m = number(path, p, "reference_depth_m", false, 0);
    if (m.plane.gamma < 0) fail(path, p["gamma"], "plane.gamma", "must be >= 0");
    if (m.plane.reference_depth_m < 0) fail(path, p["reference_depth_m"], "plane.reference_depth_m", "must be >= 0");
    m.plane_source = text(p, "source");
  }
  if (const YAML::Node s = root["surface"]) {
    if (!s.IsMap()) fail(path, s, "surface", "must be a mapping");
    m.has_surface = true;
    m.surface.zeta = number(path, s, "zeta", true, 1);
    if (!(m.surface.zeta >= 0)) fail(path, s["zeta"], "surface.zeta", "must be >= 0");
    m.surface_source = text(s, "source");
    if (const YAML::Node c = s["coefficients_N_cm3"]) {
      // Replaces the generic fit: every coefficient not listed is 0.
      Li2013Coefficients k;
      for (const auto& kv : c) {
        const std::string name = kv.first.as<std::string>();
        double* table = nullptr;
        int m_idx = 0, n_idx = 0;
        std::string rest = name.size() > 1 ? name.substr(1) : "";
        char letter = name.empty() ? '?' : name[0];
        if (letter == 'A') table = &k.A[0][0];
        else if (letter == 'B') table = &k.B[0][0];
        else if (letter == 'C') table = &k.C[0][0];
        else if (letter == 'D') table = &k.D[0][0];
        bool ok = table != nullptr;
        if (ok) {
          if (rest == "00") { m_idx = 0; n_idx = 0; }
          else if (rest == "10") { m_idx = 1; n_idx = 0; }
          else if (rest == "-10") { m_idx = -1; n_idx = 0; }
          else if (rest == "01") { m_idx = 0; n_idx = 1; }
          else if (rest == "11") { m_idx = 1; n_idx = 1; }
          else if (rest == "-11") { m_idx = -1; n_idx = 1; }
          else ok = false;
        }
        if (!ok) fail(path, kv.first, "surface.coefficients_N_cm3." + name,
                      "unknown coefficient (A, B, C or D with mn in 00, 10, -10, 01, 11, -11)");
        table[(m_idx + 1) * 2 + n_idx] = number(path, c, name, true, 0);
      }
      m.surface.coefficients = k;
    }
  }
  if (const YAML::Node c = root["caps"]) {
    if (!c.IsMap()) fail(path, c, "caps", "must be a mapping");
    if (!m.has_plane) fail(path, c, "caps", "the end caps' law completes a `plane` law, and the medium has none");
    for (const auto& kv : c) {
      const std::string k = kv.first.as<std::string>();
      if (k != "psi_deg" && k != "leading_f_par_N_m" && k != "trailing_f_par_N_m" && k != "f_perp_N_m" &&
          k != "source")
        fail(path, kv.first, "caps." + k,
             "unknown key (expected psi_deg, leading_f_par_N_m, trailing_f_par_N_m, f_perp_N_m, source)");
    }
    CapLaw& law = m.caps;
    law.psi_deg = numbers(path, c, "psi_deg");
    law.leading_f_par_N_m = numbers(path, c, "leading_f_par_N_m");
    law.trailing_f_par_N_m = numbers(path, c, "trailing_f_par_N_m");
    law.f_perp_N_m = numbers(path, c, "f_perp_N_m");
    const auto& psi = law.psi_deg;
    if (psi.size() < 2) fail(path, c, "caps.psi_deg", "needs at least two angles, from 0 to 90 deg");
    if (law.leading_f_par_N_m.size() != psi.size() || law.trailing_f_par_N_m.size() != psi.size() ||
        law.f_perp_N_m.size() != psi.size())
      fail(path, c, "caps", "psi_deg, leading_f_par_N_m, trailing_f_par_N_m and f_perp_N_m must have the same length");
    if (psi.front() != 0.0 || psi.back() != 90.0)
      fail(path, c["psi_deg"], "caps.psi_deg", "must run from 0 to 90 deg (the law is not extrapolated)");
    for (size_t k = 1; k < psi.size(); ++k)
      if (!(psi[k] > psi[k - 1])) fail(path, c["psi_deg"], "caps.psi_deg", "must be strictly ascending");
    for (size_t k = 0; k < psi.size(); ++k)
      if (!std::isfinite(law.leading_f_par_N_m[k]) || !std::isfinite(law.trailing_f_par_N_m[k]) ||
          !std::isfinite(law.f_perp_N_m[k]))
        fail(path, c, "caps", "forces must be finite numbers");
    m.caps_source = text(c, "source");
    m.has_caps = true;
  }
  if (const YAML::Node d = root["measured"]) {
    m.measured_psi_deg = numbers(path, d, "psi_deg");
    m.measured_f_par_N_m = numbers(path, d, "f_par_N_m");
    m.measured_f_perp_N_m = numbers(path, d, "f_perp_N_m");
    if (m.measured_f_par_N_m.size() != m.measured_psi_deg.size() ||
        m.measured_f_perp_N_m.size() != m.measured_psi_deg.size())
      fail(path, d, "measured", "psi_deg, f_par_N_m and f_perp_N_m must have the same length");
  }
  if (!m.has_plane && !m.has_surface) throw std::runtime_error(path + ": the medium has neither `plane` nor `surface`");
  return m;
}

}  // namespace scincus::rft
