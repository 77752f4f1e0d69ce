// LAMMPS-style dumps: each frame's header items in LAMMPS' order, the atom
// count and one line per particle, size classes as types, and a resumed
// dump cut back to its checkpoint's frames.
#include <gtest/gtest.h>

#include <sstream>

#include "scincus/interop/lammps_dump.h"
#include "test_util.h"

namespace {

using namespace scincus::interop;

ParticleFrame frame(double t, int n, bool velocities) {
  ParticleFrame f;
  f.time_s = t;
  for (int i = 0; i < n; ++i) {
    f.x.push_back(0.05 + 0.01 * i);
    f.y.push_back(0.02);
    f.z.push_back(0.01 + 0.001 * i);
    f.radius.push_back(i % 3 == 0 ? 0.002965 : 0.002905);
    f.id.push_back(n - 1 - i);
    if (velocities) {
      f.vx.push_back(0.5);
      f.vy.push_back(-i);
      f.vz.push_back(0);
    } else {
      f.speed.push_back(0.25 * i);
    }
  }
  return f;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

TEST(LammpsDump, FrameHeaderAndAtoms) {
  DumpBox box;
  box.lo[0] = 0;
  box.hi[0] = 0.2;
  box.lo[1] = 0;
  box.hi[1] = 0.04;
  box.lo[2] = 0;
  box.hi[2] = 1000;  // an open top: the particles' extent is written
  box.wall_lo[0] = box.wall_hi[0] = box.wall_lo[1] = box.wall_hi[1] = box.wall_lo[2] = true;
  const ParticleFrame f = frame(0.03, 7, true);
  const auto l = lines(LammpsDumpWriter::frame_text(f, &box, 3));
  ASSERT_EQ(l.size(), 11u + 7);
  EXPECT_EQ(l[0], "ITEM: TIMESTEP");
  EXPECT_EQ(l[1], "3");
  EXPECT_EQ(l[2], "ITEM: TIME");
  EXPECT_EQ(std::stod(l[3]), 0.03);
  EXPECT_EQ(l[4], "ITEM: NUMBER OF ATOMS");
  EXPECT_EQ(l[5], "7");
  EXPECT_EQ(l[6], "ITEM: BOX BOUNDS ff ff fs");
  EXPECT_EQ(l[7], "0 0.2");
  EXPECT_EQ(l[8], "0 0.04");
  double zlo, zhi;
  std::istringstream(l[9]) >> zlo >> zhi;
  EXPECT_EQ(zlo, 0);
  EXPECT_NEAR(zhi, 0.01 + 0.006 + 0.002965, 1e-12);  // highest particle top (particle 6: the larger size)
  EXPECT_EQ(l[10], "ITEM: ATOMS id type radius x y z vx vy vz");
  for (int i = 0; i < 7; ++i) {
    std::istringstream a(l[11 + i]);
    int id, type;
    double r, x, y, z, vx, vy, vz;
    a >> id >> type >> r >> x >> y >> z >> vx >> vy >> vz;
    ASSERT_FALSE(a.fail()) << l[11 + i];
    EXPECT_EQ(id, 6 - i);
    EXPECT_EQ(type, i % 3 == 0 ? 2 : 1);  // the larger beads are class 2
    EXPECT_EQ(r, f.radius[i]);
    EXPECT_NEAR(x, f.x[i], 1e-10);  // 9 significant digits
    EXPECT_NEAR(z, f.z[i], 1e-10);
    EXPECT_EQ(vy, -i);
  }
  // without velocities the speed is the column; without a box every bound is the extent
  const auto s = lines(LammpsDumpWriter::frame_text(frame(0, 2, false), nullptr, 0));
  EXPECT_EQ(s[6], "ITEM: BOX BOUNDS ss ss ss");
  EXPECT_EQ(s[10], "ITEM: ATOMS id type radius x y z speed");
}

TEST(LammpsDump, SizeClassesAreRanksOfDistinctRadii) {
  EXPECT_EQ(size_class_types({0.003, 0.001, 0.002, 0.001 * (1 + 1e-7), 0.003}),
            (std::vector<std::int32_t>{3, 1, 2, 1, 3}));
  std::vector<double> many;
  for (int i = 0; i < kMaxSizeClasses + 1; ++i) many.push_back(0.001 * (1 + 0.01 * i));
  EXPECT_EQ(size_class_types(many), std::vector<std::int32_t>(many.size(), 1));
}

TEST(LammpsDump, FileAppendsFramesAndResumeCutsBack) {
  const std::string path = scincus::test::make_temp_dir("dump") + "/bed.lammpstrj";
  {
    LammpsDumpWriter w;
    w.open(path);
    for (int k = 0; k < 4; ++k) w.write(frame(0.1 * k, 5, true), nullptr);
    EXPECT_EQ(w.frames(), 4u);
    // flushed as written: the file holds every frame while still open
    const std::string text = scincus::test::read_text(path);
    std::size_t n = 0;
    for (std::size_t at = 0; (at = text.find("ITEM: TIMESTEP", at)) != std::string::npos; ++at) ++n;
    EXPECT_EQ(n, 4u);
  }
  LammpsDumpWriter w;
  w.open(path, 2);  // a checkpoint after two frames
  EXPECT_EQ(w.frames(), 2u);
  w.write(frame(7, 5, true), nullptr);
  w.close();
  const auto l = lines(scincus::test::read_text(path));
  ASSERT_EQ(l.size(), 3u * (11 + 5));
  EXPECT_EQ(l[16 + 3], "0.10000000000000001");  // frame 1 kept as it was
  EXPECT_EQ(l[32 + 1], "2");
  EXPECT_EQ(std::stod(l[32 + 3]), 7);
}

}  // namespace
