#pragma once
// Body surfaces as closed triangle meshes in the world frame, for files
// (the bodies' .vtp). Shapes as the kernel's (kernel/include/scincus/body.h):
// a sphere, a box, and the robot segment's prism (a rectangle `length_m`
// x `width_m` in plan closed by half discs of diameter `width_m` at both
// ends, `height_m` tall along body z). Triangles wind counter-clockwise
// seen from outside (outward normals).
#include <cstdint>
#include <string>
#include <vector>

#include "scincus/interop/vtk_polydata.h"

namespace scincus::interop {

enum class BodyShape { Sphere = 0, Box = 1, SegmentPrism = 2 };  // scincus::ShapeKind order

/// A body's shape and where it is (centre of mass, orientation body -> world).
struct BodyGeometry {
  std::string name;
  BodyShape shape = BodyShape::Sphere;
  double radius_m = 0;                             // sphere
  double half_extents_m[3] = {0, 0, 0};            // box
  double length_m = 0, width_m = 0, height_m = 0;  // segment prism
  double position_m[3] = {0, 0, 0};
  double orientation_wxyz[4] = {1, 0, 0, 0};  // unit quaternion
};

struct TriangleMesh {
  std::vector<double> points;               // x, y, z per point (m, world frame)
  std::vector<std::int32_t> triangles;      // 3 point indices each
  std::vector<std::int32_t> triangle_body;  // the body index of each triangle
};

/// Sides of a half disc of the prism, and segments of a sphere's equator.
constexpr int kPrismArcSegments = 12;
constexpr int kSphereSlices = 24, kSphereStacks = 12;

/// Adds the body's surface to `mesh`, its triangles tagged `body_index`.
void append_body_surface(const BodyGeometry& body, std::int32_t body_index, TriangleMesh& mesh);

/// Every body as one piece: triangles with cell data `body_index` (Int32),
/// the names in FieldData `body_name` (String, one per body: body k is
/// body_name[k]), the time as TimeValue.
VtkPolyData bodies_polydata(const std::vector<BodyGeometry>& bodies, double time_s);

}  // namespace scincus::interop
