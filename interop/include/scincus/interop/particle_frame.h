#pragma once
// One instant of a granular bed, as the files take it: what every writer of
// particles (the dem plugin's snapshots, `scincus export`) fills in.
#include <cstdint>
#include <string>
#include <vector>

#include "scincus/interop/vtk_polydata.h"

namespace scincus::interop {

/// Particles of one frame, one entry per particle in each array that is
/// present (an empty optional array is left out of the files).
struct ParticleFrame {
  double time_s = 0;
  std::vector<double> x, y, z, radius;  // m
  std::vector<std::int32_t> id;         // the particle's stable number
  // optional
  std::vector<double> vx, vy, vz;           // m/s
  std::vector<double> wx, wy, wz;           // rad/s
  std::vector<double> fx, fy, fz;           // N: total contact force on the particle
  std::vector<std::int32_t> contact_count;  // surfaces touched (particles, walls, bodies)
  std::vector<double> speed;                // m/s (where only the speed is known)
  std::size_t size() const { return x.size(); }
};

/// The frame as a VTK piece: points at the centres, one vertex cell each;
/// point data `id` (Int32), `radius` (Float32, m), and when present
/// `velocity` (3, m/s), `angular_velocity` (3, rad/s), `force` (3, N),
/// `contact_count` (Int32), `speed` (m/s), all Float32 but the ids and
/// counts; positions Float64; TimeValue. Throws std::invalid_argument on
/// arrays of unequal length.
VtkPolyData particles_polydata(const ParticleFrame& frame);

/// Bytes per particle of particles_polydata's file for a frame with every
/// optional array but `speed` (points, cells and point data; the XML
/// header aside): 80.
constexpr int kVtpBytesPerParticle = 24 + 4 + 4 + 4 + 4 + 12 + 12 + 12 + 4;

/// LAMMPS-style particle types: 1 + the rank of the particle's radius among
/// the frame's distinct radii (its size class: 1 the smallest; radii within
/// a relative 1e-5 are one class), or 1 for every particle when there are
/// more than kMaxSizeClasses distinct radii (a continuous size distribution).
constexpr int kMaxSizeClasses = 16;
std::vector<std::int32_t> size_class_types(const std::vector<double>& radius);

}  // namespace scincus::interop
