#include "scincus/interop/particle_frame.h"

#include <algorithm>
#include <stdexcept>

namespace scincus::interop {

VtkPolyData particles_polydata(const ParticleFrame& f) {
  const std::size_t n = f.size();
  auto check = [&](std::size_t size, const char* what, bool optional) {
    if (size != n && !(optional && size == 0))
      throw std::invalid_argument(std::string("particle frame: ") + what + " has " + std::to_string(size) +
                                  " entries for " + std::to_string(n) + " particles");
  };
  check(f.y.size(), "y", false);
  check(f.z.size(), "z", false);
  check(f.radius.size(), "radius", false);
  check(f.id.size(), "id", false);
  for (const auto* v : {&f.vx, &f.vy, &f.vz, &f.wx, &f.wy, &f.wz, &f.fx, &f.fy, &f.fz, &f.speed})
    check(v->size(), "an optional array", true);
  check(f.contact_count.size(), "contact_count", true);
  VtkPolyData d;
  d.time_s = f.time_s;
  d.points.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    d.points[3 * i] = f.x[i];
    d.points[3 * i + 1] = f.y[i];
    d.points[3 * i + 2] = f.z[i];
  }
  d.vertex_per_point = true;
  d.point_data.push_back(vtk_int32("id", 1, f.id));
  d.point_data.push_back(vtk_float32("radius", 1, f.radius));
  if (!f.vx.empty()) d.point_data.push_back(vtk_vectors("velocity", VtkType::Float32, f.vx, f.vy, f.vz));
  if (!f.wx.empty()) d.point_data.push_back(vtk_vectors("angular_velocity", VtkType::Float32, f.wx, f.wy, f.wz));
  if (!f.fx.empty()) d.point_data.push_back(vtk_vectors("force", VtkType::Float32, f.fx, f.fy, f.fz));
  if (!f.contact_count.empty()) d.point_data.push_back(vtk_int32("contact_count", 1, f.contact_count));
  if (!f.speed.empty()) d.point_data.push_back(vtk_float32("speed", 1, f.speed));
  return d;
}

std::vector<std::int32_t> size_class_types(const std::vector<double>& radius) {
  std::vector<double> distinct(radius);
  std::sort(distinct.begin(), distinct.end());
  std::vector<double> classes;  // the smallest radius of each class
  for (double r : distinct)
    if (classes.empty() || r > classes.back() * (1 + 1e-5)) classes.push_back(r);
  std::vector<std::int32_t> type(radius.size(), 1);
  if (classes.size() > static_cast<std::size_t>(kMaxSizeClasses)) return type;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    // the last class whose smallest radius is not above this one
    const auto it = std::upper_bound(classes.begin(), classes.end(), radius[i]);
    type[i] = static_cast<std::int32_t>(std::max<std::ptrdiff_t>(1, it - classes.begin()));
  }
  return type;
}

}  // namespace scincus::interop
