// The VTK PolyData writer, read back by a reader of its own (vtp_reader.h):
// the XML's declarations, each appended block's UInt64 byte count and
// offset, and the values, bit for bit.
#include <gtest/gtest.h>

#include <dirent.h>
#include <cmath>
#include <cstring>

#include "scincus/interop/particle_frame.h"
#include "scincus/interop/vtk_polydata.h"
#include "test_util.h"
#include "vtp_reader.h"

namespace {

using namespace scincus::interop;
using scincus::test::read_vtp;
using scincus::test::VtpFile;

ParticleFrame five_particles() {
  ParticleFrame f;
  f.time_s = 0.125;
  for (int i = 0; i < 5; ++i) {
    f.x.push_back(0.1 + 0.01 * i);
    f.y.push_back(0.2 - 0.003 * i);
    f.z.push_back(1.0 / 3.0 + i);  // not exact in float: Float64 keeps it
    f.radius.push_back(i % 2 ? 0.0029 : 0.00296);
    f.id.push_back(10 * i + 7);
    f.vx.push_back(i);
    f.vy.push_back(-i);
    f.vz.push_back(0.5 * i);
    f.wx.push_back(1);
    f.wy.push_back(2);
    f.wz.push_back(3 * i);
    f.fx.push_back(0.25 * i);
    f.fy.push_back(0);
    f.fz.push_back(-1e-3 * i);
    f.contact_count.push_back(i + 1);
  }
  return f;
}

TEST(VtkPolyData, ParticlesReadBackFromTheAppendedBlock) {
  const std::string dir = scincus::test::make_temp_dir("vtp");
  const std::string path = dir + "/p.vtp";
  const ParticleFrame f = five_particles();
  write_vtp(path, particles_polydata(f));
  VtpFile v;
  std::string why;
  ASSERT_TRUE(read_vtp(path, v, &why)) << why;
  EXPECT_NE(v.root_attributes.find("type=\"PolyData\""), std::string::npos) << v.root_attributes;
  EXPECT_NE(v.root_attributes.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(v.root_attributes.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(v.points, 5);
  EXPECT_EQ(v.verts, 5);
  EXPECT_EQ(v.polys, 0);

  // Blocks follow each other in the order declared, each a UInt64 count then
  // its bytes, with nothing between them and nothing after the last.
  std::uint64_t expected_offset = 0;
  for (const auto& a : v.arrays) {
    EXPECT_EQ(a.offset, expected_offset) << a.section << "/" << a.name;
    const std::size_t value_bytes = a.type == "Float64" ? 8 : 4;
    if (a.type != "String") {
      EXPECT_EQ(a.block_bytes, static_cast<std::uint64_t>(a.components * value_bytes * a.tuples))
          << a.section << "/" << a.name;
    }
    expected_offset += 8 + a.block_bytes;
  }
  EXPECT_EQ(expected_offset, v.appended_bytes);

  const auto time = v.values<double>("FieldData", "TimeValue");
  ASSERT_EQ(time.size(), 1u);
  EXPECT_EQ(time[0], 0.125);
  ASSERT_NE(v.find("FieldData", "TimeValue"), nullptr);
  EXPECT_EQ(v.find("FieldData", "TimeValue")->type, "Float64");
  EXPECT_EQ(v.find("FieldData", "TimeValue")->tuples, 1);

  const auto points = v.values<double>("Points", "");
  ASSERT_EQ(points.size(), 15u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(points[3 * i], f.x[i]);
    EXPECT_EQ(points[3 * i + 1], f.y[i]);
    EXPECT_EQ(points[3 * i + 2], f.z[i]);
  }
  EXPECT_EQ(v.values<std::int32_t>("PointData", "id"), f.id);
  EXPECT_EQ(v.values<std::int32_t>("PointData", "contact_count"), f.contact_count);
  const auto radius = v.values<float>("PointData", "radius");
  ASSERT_EQ(radius.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(radius[i], static_cast<float>(f.radius[i]));
  for (const char* name : {"velocity", "angular_velocity", "force"}) {
    const auto* a = v.find("PointData", name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->type, "Float32");
    EXPECT_EQ(a->components, 3);
  }
  const auto vel = v.values<float>("PointData", "velocity"), force = v.values<float>("PointData", "force");
  ASSERT_EQ(vel.size(), 15u);
  ASSERT_EQ(force.size(), 15u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(vel[3 * i], static_cast<float>(f.vx[i]));
    EXPECT_EQ(vel[3 * i + 1], static_cast<float>(f.vy[i]));
    EXPECT_EQ(vel[3 * i + 2], static_cast<float>(f.vz[i]));
    EXPECT_EQ(force[3 * i + 2], static_cast<float>(f.fz[i]));
  }
  // one vertex cell per point: connectivity 0..4, end offsets 1..5
  EXPECT_EQ(v.values<std::int32_t>("Verts", "connectivity"), (std::vector<std::int32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(v.values<std::int32_t>("Verts", "offsets"), (std::vector<std::int32_t>{1, 2, 3, 4, 5}));

  // the file's size: the header plus the documented bytes per particle
  EXPECT_EQ(v.appended_bytes, 5u * kVtpBytesPerParticle + 8u * 10 + 8);  // 10 blocks' counts, TimeValue

  // written through a temporary file that is gone
  DIR* d = opendir(dir.c_str());
  int entries = 0;
  while (dirent* e = readdir(d)) entries += e->d_name[0] != '.';
  closedir(d);
  EXPECT_EQ(entries, 1);
}

TEST(VtkPolyData, TrianglesCellDataAndStrings) {
  VtkPolyData d;
  d.time_s = 2.5;
  d.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  d.triangles = {0, 2, 1, 0, 1, 3};
  d.cell_data.push_back(vtk_int32("body_index", 1, {0, 1}));
  d.field_data.push_back(vtk_strings("body_name", {"head", "tail & fin"}));
  const std::string path = scincus::test::make_temp_dir("vtp_tri") + "/t.vtp";
  write_vtp(path, d);
  VtpFile v;
  std::string why;
  ASSERT_TRUE(read_vtp(path, v, &why)) << why;
  EXPECT_EQ(v.points, 4);
  EXPECT_EQ(v.verts, 0);
  EXPECT_EQ(v.polys, 2);
  EXPECT_EQ(v.values<std::int32_t>("Polys", "connectivity"), d.triangles);
  EXPECT_EQ(v.values<std::int32_t>("Polys", "offsets"), (std::vector<std::int32_t>{3, 6}));
  EXPECT_EQ(v.values<std::int32_t>("CellData", "body_index"), (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(v.strings("FieldData", "body_name"), (std::vector<std::string>{"head", "tail & fin"}));
  EXPECT_EQ(v.values<double>("FieldData", "TimeValue"), (std::vector<double>{2.5}));
}

TEST(VtkPolyData, ArraysThatDoNotFitThePieceAreRefused) {
  VtkPolyData d;
  d.points = {0, 0, 0, 1, 1, 1};
  d.vertex_per_point = true;
  d.point_data.push_back(vtk_float64("radius", 1, {1, 2, 3}));
  EXPECT_THROW(encode_vtp(d), std::invalid_argument);
  d.point_data.clear();
  d.cell_data.push_back(vtk_int32("n", 1, {1}));
  EXPECT_THROW(encode_vtp(d), std::invalid_argument);
  d.cell_data.clear();
  d.triangles = {0, 1, 2};  // point 2 does not exist
  EXPECT_THROW(encode_vtp(d), std::invalid_argument);
  EXPECT_THROW(vtk_float64("v", 3, {1, 2}), std::invalid_argument);
  ParticleFrame f = five_particles();
  f.fy.pop_back();
  EXPECT_THROW(particles_polydata(f), std::invalid_argument);
}

TEST(VtkPolyData, UnwritableFolderNamesThePath) {
  try {
    write_vtp("/nonexistent_folder_for_scincus/x.vtp", particles_polydata(five_particles()));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_folder_for_scincus/x.vtp"), std::string::npos) << e.what();
  }
}

}  // namespace
