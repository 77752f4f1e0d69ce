// How a body enters the bed at the start (contacts.dem.insertion), counted
// exactly on an explicit lattice around a sphere intruder: `remove` takes
// every bead that overlaps the sphere (centre closer than R + r), `grow` only
// those whose centre is inside it (closer than R), and starts the sphere
// shrunk by the deepest overlap left.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "test_util.h"

namespace {

using namespace scincus::test;

const double kSpacing = 0.006, kBeadR = 0.0025, kSphereD = 0.0635;
const double kCx = 0.0603, kCy = 0.0598, kCz = 0.0611;  // off the lattice's symmetry

struct Counts {
  int overlapping = 0, centre_inside = 0;
  double deepest_left_m = 0;  // deepest overlap among the beads whose centre is outside
};

Counts count_lattice() {
  Counts c;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k) {
        const double x = 0.003 + i * kSpacing, y = 0.003 + j * kSpacing, z = 0.003 + k * kSpacing;
        const double d = std::sqrt((x - kCx) * (x - kCx) + (y - kCy) * (y - kCy) + (z - kCz) * (z - kCz)) - 0.5 * kSphereD;
        if (d < kBeadR) ++c.overlapping;
        if (d < 0) ++c.centre_inside;
        else c.deepest_left_m = std::max(c.deepest_left_m, kBeadR - d);
      }
  return c;
}

std::string lattice_scene(const std::string& insertion) {
  std::ostringstream s;
  s.precision(17);
  s << "name: insertion_lattice\n"
       "world: {dt_s: 5.0e-6, duration_s: 5.0e-6, gravity_m_s2: [0, 0, 0]}\n"
       "robot: {type: sphere_intruder, position_m: ["
    << kCx << ", " << kCy << ", 0], surface_z_m: " << kCz - 0.5 * kSphereD
    << ", release_height_m: 0}\n"
       "contacts:\n"
       "  dem:\n"
       "    units: m\n"
       "    container: [0.12, 0.12, 0.12]\n"
       "    insertion: "
    << insertion << "\n    particles:\n";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 20; ++k)
        s << "      - {position_m: [" << 0.003 + i * kSpacing << ", " << 0.003 + j * kSpacing << ", "
          << 0.003 + k * kSpacing << "], diameter_m: " << 2 * kBeadR << "}\n";
  return s.str();
}

}  // namespace

TEST(DemInsertion, RemovedBeadsAreExactlyTheOverlappingOrTheCentreInsideOnes) {
  const Counts want = count_lattice();
  ASSERT_GT(want.overlapping, want.centre_inside + 100);  // the two rules differ by a whole shell
  const std::string dir = make_temp_dir("insertion");
  for (const std::string insertion : {"remove", "grow"}) {
    write_text(dir + "/" + insertion + ".yaml", lattice_scene(insertion));
    const CommandResult r =
        run_scincus("run '" + dir + "/" + insertion + ".yaml' --out '" + dir + "/" + insertion + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string summary = read_text(dir + "/" + insertion + "/summary.json");
    const double removed = json_number(summary, "dem_particles_removed_for_bodies");
    EXPECT_EQ(json_number(summary, "particles"), 8000 - removed);
    if (insertion == "remove") {
      EXPECT_EQ(removed, want.overlapping);
    } else {
      EXPECT_EQ(removed, want.centre_inside);
      EXPECT_NEAR(json_number(summary, "dem_body_inset_start_m"), want.deepest_left_m, 1e-12);
    }
  }
}
