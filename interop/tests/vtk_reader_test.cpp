// The files as VTK itself reads them (python3 + vtkXMLPolyDataReader,
// interop/tests/read_vtk.py): particles, bodies and both collections.
// Skipped without a python3 that imports vtk (Debian: python3-vtk9).
#include <gtest/gtest.h>

#include "python_vtk.h"
#include "scincus/interop/vtk_series.h"

namespace {

using namespace scincus::interop;

TEST(VtkReader, ParaViewReaderOpensParticlesBodiesAndCollections) {
  SCINCUS_SKIP_WITHOUT_PYTHON_VTK();
  const std::string dir = scincus::test::make_temp_dir("vtk_reader");
  BodyGeometry head, tail;
  head.name = "segment_1";
  head.shape = tail.shape = BodyShape::SegmentPrism;
  head.length_m = tail.length_m = 0.07;
  head.width_m = tail.width_m = 0.028;
  head.height_m = tail.height_m = 0.054;
  tail.name = "segment_2";
  tail.position_m[0] = -0.07;
  const double times[3] = {0, 0.02, 0.04};
  {
    VtkSeriesWriter w(dir, "dem");
    for (int k = 0; k < 3; ++k) {
      ParticleFrame f;
      f.time_s = times[k];
      for (int i = 0; i < 50; ++i) {
        f.x.push_back(0.001 * i);
        f.y.push_back(0.5 + k);
        f.z.push_back(-0.25 * i);
        f.radius.push_back(0.003);
        f.id.push_back(49 - i);
        for (auto* v : {&f.vx, &f.vy, &f.vz, &f.wx, &f.wy, &f.wz, &f.fx, &f.fy, &f.fz}) v->push_back(i);
        f.contact_count.push_back(i % 7);
      }
      w.write(f, {head, tail});
    }
  }
  const auto r = scincus::test::read_with_vtk(dir + "/dem.pvd", 7);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(r.frames(), 3) << r.output;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(std::stod(r.frame_value(k, "time")), times[k]) << r.output;
    EXPECT_EQ(std::stod(r.frame_value(k, "time_value")), times[k]) << r.output;
    EXPECT_EQ(r.frame_value(k, "points"), "50");
    EXPECT_EQ(r.frame_value(k, "cells"), "50");
    EXPECT_EQ(r.components(k, "point", "id"), 1);
    EXPECT_EQ(r.components(k, "point", "radius"), 1);
    EXPECT_EQ(r.components(k, "point", "velocity"), 3);
    EXPECT_EQ(r.components(k, "point", "angular_velocity"), 3);
    EXPECT_EQ(r.components(k, "point", "force"), 3);
    EXPECT_EQ(r.components(k, "point", "contact_count"), 1);
    EXPECT_EQ(r.components(k, "field", "TimeValue"), 1);
    // the particle with id 7 is point 42
    const auto p = r.of("position", k);
    ASSERT_EQ(p.size(), 1u) << r.output;
    EXPECT_EQ(std::stod(p[0][3]), 0.042);
    EXPECT_EQ(std::stod(p[0][4]), 0.5 + k);
    EXPECT_EQ(std::stod(p[0][5]), -0.25 * 42);
  }
  const auto b = scincus::test::read_with_vtk(dir + "/dem_bodies.pvd");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  ASSERT_EQ(b.frames(), 3);
  const int triangles_per_prism = 4 * 2 * (kPrismArcSegments + 1);
  EXPECT_EQ(b.frame_value(2, "cells"), std::to_string(2 * triangles_per_prism)) << b.output;
  EXPECT_EQ(std::stod(b.frame_value(2, "time_value")), 0.04);
  EXPECT_EQ(b.components(2, "cell", "body_index"), 1);
  const auto names = b.of("strings", 2);
  ASSERT_EQ(names.size(), 1u) << b.output;
  EXPECT_EQ(names[0][2], "body_name");
  EXPECT_EQ(names[0][3], "segment_1|segment_2");
}

}  // namespace
