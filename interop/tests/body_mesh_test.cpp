// Body surfaces: closed, outward-wound meshes of the right volume, placed
// and turned by the body's pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "scincus/interop/body_mesh.h"

namespace {

using namespace scincus::interop;

struct MeshFacts {
  double volume = 0;  // divergence theorem: positive when wound outward
  double centroid[3] = {0, 0, 0};
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  bool closed = true;  // each directed edge once, and its reverse once
};

MeshFacts facts(const TriangleMesh& m) {
  MeshFacts f;
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
    const double* a = &m.points[3 * m.triangles[t]];
    const double* b = &m.points[3 * m.triangles[t + 1]];
    const double* c = &m.points[3 * m.triangles[t + 2]];
    const double v =
        (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) /
        6.0;
    f.volume += v;
    for (int k = 0; k < 3; ++k) f.centroid[k] += v * (a[k] + b[k] + c[k]) / 4.0;
    for (int e = 0; e < 3; ++e) ++edges[{m.triangles[t + e], m.triangles[t + (e + 1) % 3]}];
  }
  for (int k = 0; k < 3; ++k) f.centroid[k] /= f.volume;
  for (const auto& [e, n] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (n != 1 || back == edges.end() || back->second != 1) f.closed = false;
  }
  for (std::size_t p = 0; p < m.points.size(); p += 3)
    for (int k = 0; k < 3; ++k) {
      f.lo[k] = std::min(f.lo[k], m.points[p + k]);
      f.hi[k] = std::max(f.hi[k], m.points[p + k]);
    }
  return f;
}

BodyGeometry placed(BodyShape shape, double x, double y, double z) {
  BodyGeometry b;
  b.shape = shape;
  b.position_m[0] = x;
  b.position_m[1] = y;
  b.position_m[2] = z;
  return b;
}

TEST(BodyMesh, SegmentPrismIsAClosedStadiumPrism) {
  BodyGeometry b = placed(BodyShape::SegmentPrism, 0.3, -0.1, 0.05);
  b.length_m = 0.48 / 7;
  b.width_m = 0.028;
  b.height_m = 0.054;
  TriangleMesh m;
  append_body_surface(b, 4, m);
  const MeshFacts f = facts(m);
  EXPECT_TRUE(f.closed);
  // the half discs are polygons of kPrismArcSegments sides: their area is
  // (n/2) r^2 sin(pi/n) each, n = 2 * kPrismArcSegments for the whole disc
  const double r = 0.5 * b.width_m, n = 2 * kPrismArcSegments;
  const double area = b.length_m * b.width_m + 0.5 * n * r * r * std::sin(2 * M_PI / n);
  EXPECT_NEAR(f.volume, area * b.height_m, 1e-12);
  EXPECT_NEAR(f.centroid[0], 0.3, 1e-12);
  EXPECT_NEAR(f.centroid[1], -0.1, 1e-12);
  EXPECT_NEAR(f.centroid[2], 0.05, 1e-12);
  EXPECT_NEAR(f.hi[0] - f.lo[0], b.length_m + b.width_m, 1e-12);  // along body x
  EXPECT_NEAR(f.hi[2] - f.lo[2], b.height_m, 1e-12);
  for (std::int32_t k : m.triangle_body) EXPECT_EQ(k, 4);
  EXPECT_EQ(m.triangles.size() / 3, 4u * 2 * (kPrismArcSegments + 1));

  // turned 90 degrees about z: its length lies along y
  const double s = std::sqrt(0.5);
  b.orientation_wxyz[0] = s;
  b.orientation_wxyz[3] = s;
  TriangleMesh turned;
  append_body_surface(b, 0, turned);
  const MeshFacts g = facts(turned);
  EXPECT_NEAR(g.hi[1] - g.lo[1], b.length_m + b.width_m, 1e-12);
  EXPECT_NEAR(g.hi[0] - g.lo[0], b.width_m, 1e-12);
  EXPECT_NEAR(g.volume, f.volume, 1e-12);
}

TEST(BodyMesh, BoxAndSphere) {
  BodyGeometry box = placed(BodyShape::Box, 1, 2, 3);
  box.half_extents_m[0] = 0.1;
  box.half_extents_m[1] = 0.2;
  box.half_extents_m[2] = 0.3;
  TriangleMesh m;
  append_body_surface(box, 0, m);
  MeshFacts f = facts(m);
  EXPECT_TRUE(f.closed);
  EXPECT_NEAR(f.volume, 0.2 * 0.4 * 0.6, 1e-12);
  EXPECT_EQ(m.triangles.size(), 36u);
  EXPECT_NEAR(f.centroid[2], 3, 1e-12);

  BodyGeometry ball = placed(BodyShape::Sphere, 0, 0, 1);
  ball.radius_m = 0.03175;
  TriangleMesh s;
  append_body_surface(ball, 0, s);
  f = facts(s);
  EXPECT_TRUE(f.closed);
  const double exact = 4.0 / 3.0 * M_PI * std::pow(ball.radius_m, 3);
  EXPECT_LT(f.volume, exact);  // inscribed
  EXPECT_GT(f.volume, 0.95 * exact);
  EXPECT_NEAR(f.centroid[2], 1, 1e-12);
}

TEST(BodyMesh, BodiesPieceTagsEachTriangleAndNamesTheBodies) {
  BodyGeometry a = placed(BodyShape::Box, 0, 0, 0), b = placed(BodyShape::Sphere, 1, 0, 0);
  a.name = "segment_1";
  a.half_extents_m[0] = a.half_extents_m[1] = a.half_extents_m[2] = 0.01;
  b.name = "ball";
  b.radius_m = 0.02;
  const VtkPolyData d = bodies_polydata({a, b}, 0.5);
  EXPECT_EQ(d.time_s, 0.5);
  EXPECT_FALSE(d.vertex_per_point);
  ASSERT_EQ(d.cell_data.size(), 1u);
  EXPECT_EQ(d.cell_data[0].name, "body_index");
  EXPECT_EQ(d.cell_data[0].tuples, d.triangles.size() / 3);
  std::vector<std::int32_t> index(d.cell_data[0].tuples);
  std::memcpy(index.data(), d.cell_data[0].bytes.data(), index.size() * 4);
  EXPECT_EQ(index.front(), 0);
  EXPECT_EQ(index.back(), 1);
  EXPECT_EQ(std::count(index.begin(), index.end(), 0), 12);
  ASSERT_EQ(d.field_data.size(), 1u);
  EXPECT_EQ(d.field_data[0].name, "body_name");
  EXPECT_EQ(std::string(d.field_data[0].bytes.begin(), d.field_data[0].bytes.end()),
            std::string("segment_1\0ball\0", 15));
}

}  // namespace
