// `scincus export`: a run with the snapshots sensor (240 beads beside a
// dragged rod, 0.01 s at 500 Hz) converted to VTK (.vtp + .pvd, particles
// and bodies) and to a LAMMPS dump: one frame per snapshot at the
// snapshot's time, the snapshot's particles; bad input exits 2 with a reason.
#include <gtest/gtest.h>

#include <sstream>

#include "interop/tests/python_vtk.h"
#include "interop/tests/vtp_reader.h"
#include "scincus/interop/pvd.h"
#include "sensor/snapshots/snapshot_format.h"
#include "test_util.h"

namespace {

using scincus::interop::PvdCollection;
using scincus::test::read_text;
using scincus::test::run_scincus;

// A run made once for the tests of this file.
const std::string& snapshot_run() {
  static const std::string out = [] {
    const std::string dir = scincus::test::make_temp_dir("export");
    std::ostringstream y;
    y.precision(17);
    y << "name: export_bed\nworld:\n  dt_s: 1.0e-5\n  duration_s: 0.01\n"
         "robot: {type: rod, psi_deg: 0, speed_m_s: 0.05, center_m: [0.2, 0.08, 0.06]}\n"
         "contacts:\n  dem:\n    units: m\n    container: [0.32, 0.16, 0]\n    particles:\n";
    const double r = 0.00293, s = 2 * r - 2e-5;
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 8; ++i)
          y << "      - {position_m: [" << 0.01 + i * s << ", " << 0.02 + j * s << ", " << r - 2e-5 + k * s
            << "], diameter_m: " << (i % 2 ? 2 * r : 2 * r + 1e-4) << "}\n";
    y << "sensors:\n  snapshots: {rate_hz: 500, encoding: float32}\n";
    scincus::test::write_text(dir + "/scene.yaml", y.str());
    const auto c = run_scincus("run " + dir + "/scene.yaml --quiet --out " + dir + "/out");
    EXPECT_EQ(c.exit_code, 0) << c.output;
    return dir + "/out";
  }();
  return out;
}

std::vector<scincus::snapshots::Frame> snapshot_frames(const std::string& run) {
  scincus::snapshots::Reader reader;
  std::string why;
  std::vector<scincus::snapshots::Frame> frames;
  if (!reader.open(run + "/snapshots/snapshots.scsnap", &why)) {
    ADD_FAILURE() << why;
    return frames;
  }
  scincus::snapshots::Frame f;
  while (reader.next(f, &why)) frames.push_back(f);
  EXPECT_EQ(why, "");
  return frames;
}

TEST(Export, VtkHasOneFramePerSnapshotAtItsTime) {
  const std::string run = snapshot_run();
  const auto snaps = snapshot_frames(run);
  ASSERT_EQ(static_cast<double>(snaps.size()),
            scincus::test::json_number(read_text(run + "/summary.json"), "snapshots_frames"));
  ASSERT_GE(snaps.size(), 5u);
  const auto c = run_scincus("export " + run + " --to vtk");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto frames = PvdCollection::parse(read_text(run + "/vtk/snapshots.pvd"));
  const auto bodies = PvdCollection::parse(read_text(run + "/vtk/snapshots_bodies.pvd"));
  ASSERT_EQ(frames.size(), snaps.size());
  ASSERT_EQ(bodies.size(), snaps.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    EXPECT_EQ(frames[f].time_s, snaps[f].t);
    EXPECT_EQ(bodies[f].time_s, snaps[f].t);
    scincus::test::VtpFile v;
    std::string why;
    ASSERT_TRUE(scincus::test::read_vtp(run + "/vtk/" + frames[f].file, v, &why)) << why;
    EXPECT_EQ(v.points, 240);
    EXPECT_EQ(v.values<double>("FieldData", "TimeValue"), (std::vector<double>{snaps[f].t}));
    const auto p = v.values<double>("Points", "");
    const auto speed = v.values<float>("PointData", "speed"), radius = v.values<float>("PointData", "radius");
    ASSERT_EQ(p.size(), 720u);
    ASSERT_EQ(speed.size(), 240u);
    for (int i = 0; i < 240; i += 37) {
      EXPECT_EQ(p[3 * i], snaps[f].x[i]);
      EXPECT_EQ(p[3 * i + 2], snaps[f].z[i]);
      EXPECT_EQ(speed[i], snaps[f].speed[i]);
      EXPECT_EQ(radius[i], snaps[f].r[i]);
    }
    EXPECT_EQ(v.values<std::int32_t>("PointData", "id")[239], 239);
    scincus::test::VtpFile b;
    ASSERT_TRUE(scincus::test::read_vtp(run + "/vtk/" + bodies[f].file, b, &why)) << why;
    EXPECT_GT(b.polys, 0);
    EXPECT_EQ(b.strings("FieldData", "body_name"), (std::vector<std::string>{"rod"}));
  }
}

TEST(Export, LammpsDumpHasEveryFrame) {
  const std::string run = snapshot_run();
  const auto snaps = snapshot_frames(run);
  const std::string out = scincus::test::make_temp_dir("export_dump");
  const auto c = run_scincus("export " + run + " --to lammps-dump --out " + out + "/dump");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  std::istringstream in(read_text(out + "/dump/snapshots.lammpstrj"));
  std::string line;
  std::vector<double> times;
  std::vector<int> types;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIME" && std::getline(in, line)) times.push_back(std::stod(line));
    if (line == "ITEM: NUMBER OF ATOMS" && std::getline(in, line)) {
      EXPECT_EQ(line, "240");
    }
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      EXPECT_EQ(line, "ITEM: ATOMS id type radius x y z speed");
      types.clear();
    } else if (line.rfind("ITEM:", 0) != 0 && line.find(' ') != std::string::npos && times.size() > 0) {
      std::istringstream a(line);
      int id, type;
      a >> id >> type;
      types.push_back(type);
    }
  }
  ASSERT_EQ(times.size(), snaps.size());
  for (std::size_t f = 0; f < snaps.size(); ++f) EXPECT_EQ(times[f], snaps[f].t);
  // two sizes of bead, alternating: types 1 (the smaller) and 2
  ASSERT_GE(types.size(), 2u);
  EXPECT_EQ(types[0], 2);
  EXPECT_EQ(types[1], 1);
}

TEST(Export, BadInputExitsTwoWithTheReason) {
  const std::string run = snapshot_run();
  const std::string empty = scincus::test::make_temp_dir("export_empty");
  struct Case {
    std::string args, says;
  };
  for (const Case& k :
       {Case{"export " + empty + "/nothing --to vtk", "no such run directory"},
        Case{"export " + empty + " --to vtk", "no snapshots"},
        Case{"export " + run + " --to xyz", "--to: xyz not in {vtk,lammps-dump}"},
        Case{"export " + run, "--to is required"},
        Case{"export " + run + " --to vtk --frames 3", "were not expected"},
        Case{"export --to vtk", "run_dir is required"}}) {
    const auto c = run_scincus(k.args);
    EXPECT_EQ(c.exit_code, 2) << k.args << "\n" << c.output;
    EXPECT_NE(c.output.find(k.says), std::string::npos) << k.args << "\n" << c.output;
  }
  // a snapshot file cut in the middle of a frame: what precedes it is converted, the damage reported
  const std::string cut = scincus::test::make_temp_dir("export_cut");
  const std::string bytes = read_text(run + "/snapshots/snapshots.scsnap");
  std::system(("mkdir -p " + cut + "/snapshots").c_str());
  scincus::test::write_text(cut + "/snapshots/snapshots.scsnap", bytes.substr(0, bytes.size() - 100));
  const auto c = run_scincus("export " + cut + " --to vtk");
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_NE(c.output.find("truncated"), std::string::npos) << c.output;
  EXPECT_EQ(PvdCollection::parse(read_text(cut + "/vtk/snapshots.pvd")).size(), snapshot_frames(run).size() - 1);
}

TEST(Export, VtkReaderOpensTheExport) {
  SCINCUS_SKIP_WITHOUT_PYTHON_VTK();
  const std::string run = snapshot_run();
  const std::string out = scincus::test::make_temp_dir("export_py");
  ASSERT_EQ(run_scincus("export " + run + " --to vtk --quiet --out " + out).exit_code, 0);
  const auto snaps = snapshot_frames(run);
  const auto p = scincus::test::read_with_vtk(out + "/snapshots.pvd", 100);
  ASSERT_EQ(p.exit_code, 0) << p.output;
  ASSERT_EQ(p.frames(), static_cast<int>(snaps.size()));
  for (int f = 0; f < p.frames(); ++f) {
    EXPECT_EQ(std::stod(p.frame_value(f, "time_value")), snaps[f].t);
    EXPECT_EQ(p.frame_value(f, "points"), "240");
    EXPECT_EQ(p.components(f, "point", "speed"), 1);
    const auto at = p.of("position", f);
    ASSERT_EQ(at.size(), 1u) << p.output;
    EXPECT_EQ(std::stod(at[0][5]), snaps[f].z[100]);
  }
  const auto b = scincus::test::read_with_vtk(out + "/snapshots_bodies.pvd");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_EQ(b.frames(), static_cast<int>(snaps.size()));
}

}  // namespace
