#pragma once
// Reads a LAMMPS `atom_style sphere` data file (as written by write_data,
// SI units): header box bounds, `Atoms # sphere` lines
// `id type diameter density x y z [ix iy iz]`, optional `Velocities` lines
// `id vx vy vz wx wy wz`. Used by the benchmarks to load the LAMMPS/LIGGGHTS decks' beds.
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contact/dem/include/scincus/dem/types.h"

namespace bench {

struct LammpsBed {
  scincus::dem::ParticleArrays particles;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double density = 0;
};

inline LammpsBed read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  LammpsBed bed;
  std::string line, section;
  std::map<long, std::size_t> index;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    std::string body = line.substr(0, hash);
    std::istringstream ls(body);
    std::string first;
    if (!(ls >> first)) continue;
    if (first == "Atoms" || first == "Velocities" || first == "Masses" || first == "Bonds") {
      section = first;
      continue;
    }
    if (section.empty()) {
      double a, b;
      std::istringstream hs(body);
      std::string w1, w2;
      if (hs >> a >> b >> w1 >> w2) {
        if (w1 == "xlo") { bed.lo[0] = a; bed.hi[0] = b; }
        if (w1 == "ylo") { bed.lo[1] = a; bed.hi[1] = b; }
        if (w1 == "zlo") { bed.lo[2] = a; bed.hi[2] = b; }
      }
      continue;
    }
    std::istringstream ds(body);
    if (section == "Atoms") {
      long id, type;
      double d, rho, x, y, z;
      if (!(ds >> id >> type >> d >> rho >> x >> y >> z)) continue;
      index[id] = bed.particles.size();
      bed.particles.push(x, y, z, 0.5 * d);
      bed.density = rho;
    } else if (section == "Velocities") {
      long id;
      double v[6];
      if (!(ds >> id >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5])) continue;
      auto it = index.find(id);
      if (it == index.end()) continue;
      const std::size_t i = it->second;
      auto& p = bed.particles;
      p.vx[i] = v[0]; p.vy[i] = v[1]; p.vz[i] = v[2]; p.wx[i] = v[3]; p.wy[i] = v[4]; p.wz[i] = v[5];
    }
  }
  if (bed.particles.size() == 0) throw std::runtime_error(path + ": no atoms read");
  return bed;
}

/// The bed repeated nx x ny times side by side in x and y (the copies do
/// not overlap: each keeps its particles' distance from its walls), with the
/// container's walls on all six faces around the whole.
inline scincus::dem::ParticleArrays tile_bed(const LammpsBed& bed, int nx, int ny, scincus::dem::Container& container) {
  for (int k = 0; k < 3; ++k) { container.lo[k] = bed.lo[k]; container.hi[k] = bed.hi[k]; }
  container.lid = true;
  const double Lx = bed.hi[0] - bed.lo[0], Ly = bed.hi[1] - bed.lo[1];
  scincus::dem::ParticleArrays parts;
  const scincus::dem::ParticleArrays& b = bed.particles;
  for (int tx = 0; tx < nx; ++tx)
    for (int ty = 0; ty < ny; ++ty)
      for (std::size_t i = 0; i < b.size(); ++i)
        parts.push(b.x[i] + tx * Lx, b.y[i] + ty * Ly, b.z[i], b.radius[i], b.vx[i], b.vy[i], b.vz[i], b.wx[i],
                   b.wy[i], b.wz[i]);
  container.hi[0] = bed.lo[0] + nx * Lx;
  container.hi[1] = bed.lo[1] + ny * Ly;
  return parts;
}

}  // namespace bench
