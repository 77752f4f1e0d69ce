#pragma once
// RFT medium files (media/*.yaml): the coefficients of the in-plane law and
// of the 3D surface law for one granular medium. Format: README.md of this
// plugin.
#include <string>
#include <vector>

#include "cap_law.h"
#include "rft_law.h"

namespace scincus::rft {

struct Medium {
  std::string path;
  std::string name;
  std::string description;
  bool has_plane = false;
  PlaneLaw plane;
  std::string plane_source;
  bool has_surface = false;
  SurfaceLaw surface;
  std::string surface_source;
  // The free end caps' own law (optional; with the plane law only).
  bool has_caps = false;
  CapLaw caps;
  std::string caps_source;
  // The drag data the in-plane fit came from (optional).
  std::vector<double> measured_psi_deg, measured_f_par_N_m, measured_f_perp_N_m;
};

/// Reads a medium file; throws std::runtime_error naming the file, line and
/// key on a malformed file.
Medium load_medium(const std::string& path);

}  // namespace scincus::rft
