#include "scincus/interop/vtk_series.h"

#include <cstdio>

namespace scincus::interop {

VtkSeriesWriter::VtkSeriesWriter(const std::string& dir, const std::string& base)
    : dir_(dir), base_(base), particles_(dir + "/" + base + ".pvd"), bodies_(dir + "/" + base + "_bodies.pvd") {}

void VtkSeriesWriter::resume(std::size_t frames) {
  frames_ = particles_.keep_existing(frames);
  bodies_.keep_existing(frames_);
}

void VtkSeriesWriter::write(const ParticleFrame& particles, const std::vector<BodyGeometry>& bodies) {
  char number[16];
  std::snprintf(number, sizeof number, "%06zu", frames_);
  const std::string file = base_ + "_" + number + ".vtp";
  write_vtp(dir_ + "/" + file, particles_polydata(particles));
  particles_.add(particles.time_s, file);
  if (!bodies.empty()) {
    const std::string body_file = base_ + "_bodies_" + number + ".vtp";
    write_vtp(dir_ + "/" + body_file, bodies_polydata(bodies, particles.time_s));
    bodies_.add(particles.time_s, body_file);
  }
  ++frames_;
}

}  // namespace scincus::interop
