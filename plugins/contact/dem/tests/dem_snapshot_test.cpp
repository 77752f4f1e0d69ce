// The dem plugin's snapshots (snapshot_interval_s, snapshot_final,
// snapshot_format): a lattice of 240 beads resting on the floor beside a
// dragged rod, 0.01 s. Frames and their times in the .pvd collections, the
// binary .vtp files (read back by interop/tests/vtp_reader.h): positions,
// contact counts and contact forces against the lattice's own numbers, the
// body's surface; the LAMMPS dump; a resumed run's series equal to the
// uninterrupted one's, file for file; and VTK's own reader on the files.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "interop/tests/python_vtk.h"
#include "interop/tests/vtp_reader.h"
#include "scincus/interop/body_mesh.h"
#include "scincus/interop/pvd.h"
#include "test_util.h"

namespace {

using scincus::interop::PvdCollection;
using scincus::test::read_text;
using scincus::test::read_vtp;
using scincus::test::run_scincus;
using scincus::test::VtpFile;

// Lattice of kNx x kNy x kNz beads of radius kR at spacing 2 kR - kOverlap,
// its bottom layer kOverlap into the floor: every touching pair and the
// floor overlap by kOverlap. Particle (i, j, k) has id (k kNy + j) kNx + i.
constexpr int kNx = 8, kNy = 6, kNz = 5;
constexpr double kR = 0.00293, kOverlap = 2e-5;

std::string lattice_scene(const std::string& dem_extra, const std::string& sensors = "") {
  std::ostringstream y;
  y.precision(17);  // positions round-trip exactly
  y << "name: snapshot_bed\nworld:\n  dt_s: 1.0e-5\n  duration_s: 0.01\n"
       "robot: {type: rod, psi_deg: 0, speed_m_s: 0.05, center_m: [0.2, 0.08, 0.06]}\n"
       "contacts:\n  dem:\n    units: m\n    container: [0.32, 0.16, 0]\n"
    << dem_extra << "    particles:\n";
  const double s = 2 * kR - kOverlap;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i)
        y << "      - {position_m: [" << 0.01 + i * s << ", " << 0.02 + j * s << ", " << kR - kOverlap + k * s
          << "], diameter_m: " << 2 * kR << "}\n";
  y << sensors;
  return y.str();
}

struct LatticeRun {
  std::string dir, out;
};

LatticeRun run_lattice(const std::string& tag, const std::string& dem_extra, const std::string& args = "") {
  LatticeRun r;
  r.dir = scincus::test::make_temp_dir(tag);
  r.out = r.dir + "/out";
  scincus::test::write_text(r.dir + "/scene.yaml", lattice_scene(dem_extra));
  const auto c = run_scincus("run " + r.dir + "/scene.yaml --quiet --out " + r.out + " " + args);
  EXPECT_EQ(c.exit_code, 0) << c.output;
  return r;
}

const std::string kEveryFormat =
    "    snapshot_interval_s: 0.002\n    snapshot_final: true\n    snapshot_format: both\n";

TEST(DemSnapshots, VtkFramesCarryPositionsContactsAndTheBody) {
  const LatticeRun r = run_lattice("dem_snap", kEveryFormat);
  // frames at 0, 2, 4, 6, 8 ms and the end (due then, and the final one: written once)
  const auto frames = PvdCollection::parse(read_text(r.out + "/vtk/dem.pvd"));
  const auto body_frames = PvdCollection::parse(read_text(r.out + "/vtk/dem_bodies.pvd"));
  ASSERT_EQ(frames.size(), 6u);
  ASSERT_EQ(body_frames.size(), 6u);
  double body_x0 = 0;
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(frames[f].time_s, 0.002 * f, 1e-12);
    EXPECT_EQ(body_frames[f].time_s, frames[f].time_s);
    VtpFile v;
    std::string why;
    ASSERT_TRUE(read_vtp(r.out + "/vtk/" + frames[f].file, v, &why)) << frames[f].file << ": " << why;
    EXPECT_EQ(v.points, kNx * kNy * kNz);
    EXPECT_EQ(v.verts, kNx * kNy * kNz);
    EXPECT_EQ(v.values<double>("FieldData", "TimeValue"), (std::vector<double>{frames[f].time_s}));
    for (const char* name : {"id", "radius", "velocity", "angular_velocity", "force", "contact_count"})
      EXPECT_NE(v.find("PointData", name), nullptr) << name;
    const auto id = v.values<std::int32_t>("PointData", "id");
    for (int i = 0; i < static_cast<int>(id.size()); ++i) ASSERT_EQ(id[i], i);  // in id order

    VtpFile b;
    ASSERT_TRUE(read_vtp(r.out + "/vtk/" + body_frames[f].file, b, &why)) << why;
    EXPECT_EQ(b.polys, 4 * 2 * (scincus::interop::kPrismArcSegments + 1));
    EXPECT_EQ(b.strings("FieldData", "body_name"), (std::vector<std::string>{"rod"}));
    // the rod is dragged along x at 0.05 m/s: its surface moves with it
    const auto p = b.values<double>("Points", "");
    double x = 0;
    for (std::size_t k = 0; k < p.size(); k += 3) x += p[k] / (p.size() / 3);
    if (f == 0) body_x0 = x;
    EXPECT_NEAR(x - body_x0, 0.05 * frames[f].time_s, 1e-9);

    if (f != 0) continue;
    // At t = 0 (at rest): each bead touches its lattice neighbours and, in
    // the bottom layer, the floor; pair forces cancel in the sum, which is
    // the floor's push on the bottom layer, kNx kNy k delta^1.5 (Hertz, k = 2e5).
    const auto count = v.values<std::int32_t>("PointData", "contact_count");
    const auto force = v.values<float>("PointData", "force");
    const auto pos = v.values<double>("Points", "");
    const double hertz = 2e5 * std::pow(kOverlap, 1.5);
    double sum[3] = {0, 0, 0};
    for (int k = 0; k < kNz; ++k)
      for (int j = 0; j < kNy; ++j)
        for (int i = 0; i < kNx; ++i) {
          const int n = (k * kNy + j) * kNx + i;
          const int expected = (i > 0) + (i < kNx - 1) + (j > 0) + (j < kNy - 1) + (k > 0) + (k < kNz - 1) + (k == 0);
          EXPECT_EQ(count[n], expected) << "bead " << i << "," << j << "," << k;
          for (int c = 0; c < 3; ++c) sum[c] += force[3 * n + c];
          EXPECT_NEAR(pos[3 * n + 2], kR - kOverlap + k * (2 * kR - kOverlap), 1e-15);
        }
    EXPECT_NEAR(sum[2], kNx * kNy * hertz, 1e-5 * kNx * kNy * hertz);
    EXPECT_NEAR(sum[0], 0, 1e-6);
    EXPECT_NEAR(sum[1], 0, 1e-6);
    // a bead of the top layer inside the lattice: pushed up by the one below only
    const int top = ((kNz - 1) * kNy + 2) * kNx + 3;
    EXPECT_NEAR(force[3 * top + 2], hertz, 1e-6 * hertz);
    EXPECT_NEAR(force[3 * top], 0, 1e-9);
  }

  // The same frames as a LAMMPS dump, one file.
  const std::string dump = read_text(r.out + "/dump/dem.lammpstrj");
  std::istringstream in(dump);
  std::string line;
  int timesteps = 0, atom_lines = 0;
  std::vector<double> times;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIMESTEP") ++timesteps;
    if (line == "ITEM: TIME" && std::getline(in, line)) times.push_back(std::stod(line));
    if (line == "ITEM: NUMBER OF ATOMS" && std::getline(in, line)) {
      EXPECT_EQ(line, "240");
    }
    if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      EXPECT_EQ(line, "ITEM: BOX BOUNDS ff ff fs");
    }
    if (line == "ITEM: ATOMS id type radius x y z vx vy vz")
      atom_lines = 0;
    else if (line.rfind("ITEM:", 0) != 0)
      ++atom_lines;
  }
  EXPECT_EQ(timesteps, 6);
  ASSERT_EQ(times.size(), 6u);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(times[f], frames[f].time_s);
  EXPECT_EQ(atom_lines, 240);  // after the last header
}

TEST(DemSnapshots, FormatChoiceAndFinalOnly) {
  const LatticeRun vtk = run_lattice("dem_snap_vtk", "    snapshot_interval_s: 0.004\n");
  EXPECT_EQ(PvdCollection::parse(read_text(vtk.out + "/vtk/dem.pvd")).size(), 3u);  // 0, 4, 8 ms
  EXPECT_FALSE(scincus::test::file_exists(vtk.out + "/dump"));
  const LatticeRun dump = run_lattice("dem_snap_dump", "    snapshot_final: true\n    snapshot_format: lammps_dump\n");
  EXPECT_FALSE(scincus::test::file_exists(dump.out + "/vtk"));
  const std::string text = read_text(dump.out + "/dump/dem.lammpstrj");
  const std::string head = "ITEM: TIME\n";
  ASSERT_EQ(text.rfind(head, 0), 0u) << text.substr(0, 80);
  EXPECT_NEAR(std::stod(text.substr(head.size())), 0.01, 1e-12);  // the end state only
  EXPECT_NE(text.find("ITEM: TIMESTEP\n0\n"), std::string::npos);
  EXPECT_EQ(text.find("ITEM: TIMESTEP", text.find("ITEM: TIMESTEP") + 1), std::string::npos);
}

TEST(DemSnapshots, ResumedRunContinuesTheSeriesFileForFile) {
  const LatticeRun whole = run_lattice("dem_snap_whole", kEveryFormat);
  // stopped at 5 ms (it writes its end state as the final frame then), resumed
  LatticeRun split;
  split.dir = scincus::test::make_temp_dir("dem_snap_split");
  split.out = split.dir + "/out";
  scincus::test::write_text(split.dir + "/scene.yaml", lattice_scene(kEveryFormat));
  auto c = run_scincus("run " + split.dir + "/scene.yaml --quiet --out " + split.out +
                       " --checkpoint-every 0.003 --stop-at 0.005");
  ASSERT_EQ(c.exit_code, 3) << c.output;
  EXPECT_EQ(PvdCollection::parse(read_text(split.out + "/vtk/dem.pvd")).size(), 4u);  // 0, 2, 4, 5 ms
  c = run_scincus("run --resume " + split.out + " --quiet");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  for (const char* pvd : {"dem.pvd", "dem_bodies.pvd"}) {
    const std::string a = read_text(whole.out + "/vtk/" + pvd);
    EXPECT_EQ(a, read_text(split.out + "/vtk/" + pvd)) << pvd;
    for (const auto& e : PvdCollection::parse(a))
      EXPECT_TRUE(read_text(whole.out + "/vtk/" + e.file) == read_text(split.out + "/vtk/" + e.file)) << e.file;
  }
  EXPECT_TRUE(read_text(whole.out + "/dump/dem.lammpstrj") == read_text(split.out + "/dump/dem.lammpstrj"));
}

TEST(DemSnapshots, VtkReaderOpensTheFiles) {
  SCINCUS_SKIP_WITHOUT_PYTHON_VTK();
  const LatticeRun r = run_lattice("dem_snap_py", "    snapshot_interval_s: 0.005\n");
  const auto p = scincus::test::read_with_vtk(r.out + "/vtk/dem.pvd", 17);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  ASSERT_EQ(p.frames(), 3) << p.output;  // 0, 5, 10 ms
  for (int f = 0; f < 3; ++f) {
    EXPECT_NEAR(std::stod(p.frame_value(f, "time_value")), 0.005 * f, 1e-12) << p.output;
    EXPECT_EQ(p.frame_value(f, "time"), p.frame_value(f, "time_value"));
    EXPECT_EQ(p.frame_value(f, "points"), "240");
    EXPECT_EQ(p.components(f, "point", "force"), 3);
    EXPECT_EQ(p.components(f, "point", "contact_count"), 1);
  }
  const auto at = p.of("position", 0);
  ASSERT_EQ(at.size(), 1u) << p.output;
  EXPECT_NEAR(std::stod(at[0][3]), 0.01 + 1 * (2 * kR - kOverlap), 1e-15);  // bead 17 = (1, 2, 0)
  EXPECT_NEAR(std::stod(at[0][4]), 0.02 + 2 * (2 * kR - kOverlap), 1e-15);
  const auto b = scincus::test::read_with_vtk(r.out + "/vtk/dem_bodies.pvd");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(b.frames(), 3);
  EXPECT_EQ(b.components(2, "cell", "body_index"), 1);
}

}  // namespace
