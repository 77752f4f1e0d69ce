#include "scincus/interop/body_mesh.h"

#include <cmath>

namespace scincus::interop {

namespace {

struct Placed {
  const BodyGeometry& b;
  double m[9];  // rotation body -> world, row-major
  explicit Placed(const BodyGeometry& body) : b(body) {
    const double* q = body.orientation_wxyz;
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const double w = n > 0 ? q[0] / n : 1, x = n > 0 ? q[1] / n : 0, y = n > 0 ? q[2] / n : 0, z = n > 0 ? q[3] / n : 0;
    m[0] = 1 - 2 * (y * y + z * z);
    m[1] = 2 * (x * y - w * z);
    m[2] = 2 * (x * z + w * y);
    m[3] = 2 * (x * y + w * z);
    m[4] = 1 - 2 * (x * x + z * z);
    m[5] = 2 * (y * z - w * x);
    m[6] = 2 * (x * z - w * y);
    m[7] = 2 * (y * z + w * x);
    m[8] = 1 - 2 * (x * x + y * y);
  }
  // Adds a point given in the body frame; returns its index.
  std::int32_t point(TriangleMesh& mesh, double x, double y, double z) const {
    const std::int32_t k = static_cast<std::int32_t>(mesh.points.size() / 3);
    for (int r = 0; r < 3; ++r)
      mesh.points.push_back(b.position_m[r] + m[3 * r] * x + m[3 * r + 1] * y + m[3 * r + 2] * z);
    return k;
  }
};

void triangle(TriangleMesh& mesh, std::int32_t body, std::int32_t a, std::int32_t b, std::int32_t c) {
  mesh.triangles.insert(mesh.triangles.end(), {a, b, c});
  mesh.triangle_body.push_back(body);
}

}  // namespace

void append_body_surface(const BodyGeometry& body, std::int32_t index, TriangleMesh& mesh) {
  const Placed p(body);
  if (body.shape == BodyShape::SegmentPrism) {
    // Outline counter-clockwise seen from +z: the front half disc (x = +L/2)
    // from -90 to 90 degrees, then the back one from 90 to 270.
    const double hl = 0.5 * body.length_m, r = 0.5 * body.width_m, hh = 0.5 * body.height_m;
    std::vector<double> ox, oy;
    for (int end = 0; end < 2; ++end)
      for (int i = 0; i <= kPrismArcSegments; ++i) {
        const double a = (end == 0 ? -0.5 : 0.5) * M_PI + M_PI * i / kPrismArcSegments;
        ox.push_back((end == 0 ? hl : -hl) + r * std::cos(a));
        oy.push_back(r * std::sin(a));
      }
    const int n = static_cast<int>(ox.size());
    const std::int32_t top = p.point(mesh, 0, 0, hh), bottom = p.point(mesh, 0, 0, -hh);
    std::vector<std::int32_t> t(n), u(n);
    for (int i = 0; i < n; ++i) {
      t[i] = p.point(mesh, ox[i], oy[i], hh);
      u[i] = p.point(mesh, ox[i], oy[i], -hh);
    }
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      triangle(mesh, index, top, t[i], t[j]);
      triangle(mesh, index, bottom, u[j], u[i]);
      triangle(mesh, index, u[i], u[j], t[j]);
      triangle(mesh, index, u[i], t[j], t[i]);
    }
  } else if (body.shape == BodyShape::Box) {
    const double* h = body.half_extents_m;
    std::int32_t c[8];  // corner k: x, y, z signs from bits 0, 1, 2
    for (int k = 0; k < 8; ++k)
      c[k] = p.point(mesh, (k & 1 ? 1 : -1) * h[0], (k & 2 ? 1 : -1) * h[1], (k & 4 ? 1 : -1) * h[2]);
    // faces as quads, counter-clockwise seen from outside
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      triangle(mesh, index, c[q[0]], c[q[1]], c[q[2]]);
      triangle(mesh, index, c[q[0]], c[q[2]], c[q[3]]);
    }
  } else {  // sphere: poles and kSphereStacks - 1 rings
    const double r = body.radius_m;
    const std::int32_t north = p.point(mesh, 0, 0, r);
    std::vector<std::int32_t> ring;
    for (int j = 1; j < kSphereStacks; ++j)
      for (int i = 0; i < kSphereSlices; ++i) {
        const double th = M_PI * j / kSphereStacks, ph = 2 * M_PI * i / kSphereSlices;
        ring.push_back(
            p.point(mesh, r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)));
      }
    const std::int32_t south = p.point(mesh, 0, 0, -r);
    auto at = [&](int j, int i) { return ring[(j - 1) * kSphereSlices + (i % kSphereSlices)]; };
    for (int i = 0; i < kSphereSlices; ++i) {
      triangle(mesh, index, north, at(1, i), at(1, i + 1));
      triangle(mesh, index, south, at(kSphereStacks - 1, i + 1), at(kSphereStacks - 1, i));
      for (int j = 1; j + 1 < kSphereStacks; ++j) {
        triangle(mesh, index, at(j, i), at(j + 1, i), at(j + 1, i + 1));
        triangle(mesh, index, at(j, i), at(j + 1, i + 1), at(j, i + 1));
      }
    }
  }
}

VtkPolyData bodies_polydata(const std::vector<BodyGeometry>& bodies, double time_s) {
  TriangleMesh mesh;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    append_body_surface(bodies[k], static_cast<std::int32_t>(k), mesh);
    names.push_back(bodies[k].name);
  }
  VtkPolyData d;
  d.time_s = time_s;
  d.points = std::move(mesh.points);
  d.triangles = std::move(mesh.triangles);
  d.cell_data.push_back(vtk_int32("body_index", 1, mesh.triangle_body));
  d.field_data.push_back(vtk_strings("body_name", names));
  return d;
}

}  // namespace scincus::interop
