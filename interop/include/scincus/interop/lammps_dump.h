#pragma once
// LAMMPS-style text dumps (`dump custom`), which OVITO opens as a trajectory
// (and LAMMPS' own tools read). One file holds every frame, appended and
// flushed as it is written:
//
//   ITEM: TIME
//   0.03                                simulated time (s)
//   ITEM: TIMESTEP
//   3                                   the frame's number (0, 1, ...)
//   ITEM: NUMBER OF ATOMS
//   1200
//   ITEM: BOX BOUNDS ff ff fs           per axis: f a container wall, s the particles' extent
//   0 0.5                               xlo xhi (m)
//   0 0.2
//   0 0.0831
//   ITEM: ATOMS id type radius x y z vx vy vz
//   ...                                 one line per particle (SI units)
//
// The columns are `id type radius x y z` (id: the particle's id + 1, as
// LAMMPS numbers atoms from 1) then `vx vy vz` when the frame has
// velocities, else `speed` when it has that; type is size_class_types().
#include <cstdio>
#include <string>

#include "scincus/interop/particle_frame.h"

namespace scincus::interop {

/// The box written with a frame: on each side of each axis a wall (its
/// position is the bound, flag f) or none (the particles' extent, flag s).
struct DumpBox {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  bool wall_lo[3] = {false, false, false}, wall_hi[3] = {false, false, false};
};

class LammpsDumpWriter {
 public:
  LammpsDumpWriter() = default;
  LammpsDumpWriter(const LammpsDumpWriter&) = delete;
  LammpsDumpWriter& operator=(const LammpsDumpWriter&) = delete;
  ~LammpsDumpWriter() { close(); }

  /// Opens `path` for frames: a new file, or, with keep_frames > 0, the
  /// file's first keep_frames frames kept (a resumed run; what followed
  /// them is cut off). Throws std::runtime_error when it cannot.
  void open(const std::string& path, std::size_t keep_frames = 0);

  /// Appends a frame and flushes it. `box` null: every bound is the
  /// particles' extent.
  void write(const ParticleFrame& frame, const DumpBox* box);

  void close();
  std::size_t frames() const { return frames_; }

  /// The text of one frame (numbered `index`).
  static std::string frame_text(const ParticleFrame& frame, const DumpBox* box, std::size_t index);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::size_t frames_ = 0;
};

/// Bytes per particle of a dump line with velocities, about (id, type,
/// radius and position to 9 significant digits, velocity to 6): 74 for a
/// bed at rest, ~100 for moving beads.
constexpr int kDumpBytesPerParticle = 100;

}  // namespace scincus::interop
