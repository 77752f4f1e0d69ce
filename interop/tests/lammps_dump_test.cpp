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
  EXPECT_EQ(l[0], "ITEM: TIME");
  EXPECT_EQ(std::stod(l[1]), 0.03);
  EXPECT_EQ(l[2], "ITEM: TIMESTEP");
  EXPECT_EQ(l[3], "3");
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
    EXPECT_EQ(id, 6 - i + 1);  // LAMMPS numbers atoms from 1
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
  EXPECT_EQ(l[16 + 1], "0.10000000000000001");  // frame 1 kept as it was
  EXPECT_EQ(l[32 + 3], "2");
  EXPECT_EQ(std::stod(l[32 + 1]), 7);
}

// LAMMPS itself reads a frame back (read_dump), with Debian's `lmp` when it
// is installed (setup.sh installs it for the lammps_bed plugin): the ids,
// positions and velocities it holds afterwards are the frame's.
TEST(LammpsDump, LammpsReadDumpReadsAFrame) {
  if (scincus::test::run_command("command -v lmp").exit_code != 0) GTEST_SKIP() << "lmp (Debian's lammps) not installed";
  const std::string dir = scincus::test::make_temp_dir("dump_lmp");
  const ParticleFrame f = frame(0.25, 6, true);
  {
    LammpsDumpWriter w;
    w.open(dir + "/bed.lammpstrj");
    w.write(frame(0.0, 6, true), nullptr);
    w.write(f, nullptr);
  }
  scincus::test::write_text(dir + "/in.read", R"(units si
atom_style sphere
atom_modify map array
boundary s s s
region b block 0 0.2 0 0.1 0 0.1
create_box 2 b
read_dump bed.lammpstrj 1 x y z vx vy vz add keep box yes
write_dump all custom back.txt id x y z vx vy vz modify sort id format float %.9g
)");
  const auto r = scincus::test::run_command("cd '" + dir + "' && lmp -in in.read -log none -screen none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto l = lines(scincus::test::read_text(dir + "/back.txt"));
  ASSERT_EQ(l.size(), 9u + 6);
  for (int k = 0; k < 6; ++k) {
    std::istringstream a(l[9 + k]);
    int id;
    double x, y, z, vx, vy, vz;
    a >> id >> x >> y >> z >> vx >> vy >> vz;
    ASSERT_FALSE(a.fail()) << l[9 + k];
    const int i = 6 - id;  // the frame's particle i has id 5 - i, LAMMPS id 6 - i
    ASSERT_GE(i, 0);
    EXPECT_NEAR(x, f.x[i], 1e-10);
    EXPECT_NEAR(z, f.z[i], 1e-10);
    EXPECT_EQ(vy, f.vy[i]);
  }
  scincus::test::run_command("rm -rf '" + dir + "'");
}

}  // namespace
