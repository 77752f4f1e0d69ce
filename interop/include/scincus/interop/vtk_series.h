#pragma once
// A run's frames as VTK files in one folder, particles and bodies apart
// (ParaView draws particles as glyphs, bodies as surfaces):
//
//   DIR/<base>_NNNNNN.vtp          particles of frame NNNNNN (particles_polydata)
//   DIR/<base>.pvd                 their collection: open this in ParaView
//   DIR/<base>_bodies_NNNNNN.vtp   the bodies' surfaces (bodies_polydata), when there are bodies
//   DIR/<base>_bodies.pvd          their collection
//
// Each .vtp is complete before the .pvd that lists it is rewritten.
#include <string>
#include <vector>

#include "scincus/interop/body_mesh.h"
#include "scincus/interop/particle_frame.h"
#include "scincus/interop/pvd.h"

namespace scincus::interop {

class VtkSeriesWriter {
 public:
  /// `dir` must exist.
  VtkSeriesWriter(const std::string& dir, const std::string& base);

  /// Continues a series written before: keeps its first `frames` frames
  /// (the files on disk and their .pvd entries); the next frame is number
  /// `frames`.
  void resume(std::size_t frames);

  /// Writes the next frame. Throws std::runtime_error when a file cannot be written.
  void write(const ParticleFrame& particles, const std::vector<BodyGeometry>& bodies);

  std::size_t frames() const { return frames_; }
  const std::string& particles_pvd() const { return particles_.path(); }
  const std::string& bodies_pvd() const { return bodies_.path(); }

 private:
  std::string dir_, base_;
  PvdCollection particles_, bodies_;
  std::size_t frames_ = 0;
};

}  // namespace scincus::interop
