// ParaView collections and the series writer: every frame listed with its
// exact time, the collection valid after each frame, and a resumed series
// keeping what came before its checkpoint.
#include <gtest/gtest.h>

#include "scincus/interop/pvd.h"
#include "scincus/interop/vtk_series.h"
#include "test_util.h"
#include "vtp_reader.h"

namespace {

using namespace scincus::interop;
using scincus::test::file_exists;
using scincus::test::read_text;

ParticleFrame frame(double t, int n) {
  ParticleFrame f;
  f.time_s = t;
  for (int i = 0; i < n; ++i) {
    f.x.push_back(i * 0.01);
    f.y.push_back(0);
    f.z.push_back(t);
    f.radius.push_back(0.003);
    f.id.push_back(i);
  }
  return f;
}

TEST(Pvd, TextRoundTripsTimesExactly) {
  const std::vector<PvdCollection::Entry> e = {{0, "a_000000.vtp"}, {0.1, "a_000001.vtp"}, {1.0 / 3, "a&b.vtp"}};
  const std::string text = PvdCollection::text(e);
  EXPECT_NE(text.find("type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("file=\"a&amp;b.vtp\""), std::string::npos);
  const auto back = PvdCollection::parse(text);
  ASSERT_EQ(back.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].time_s, e[k].time_s);
    EXPECT_EQ(back[k].file, e[k].file);
  }
}

TEST(Pvd, SeriesListsEachFrameAsWrittenAndResumes) {
  const std::string dir = scincus::test::make_temp_dir("pvd");
  BodyGeometry body;
  body.name = "ball";
  body.radius_m = 0.01;
  {
    VtkSeriesWriter w(dir, "bed");
    for (int k = 0; k < 4; ++k) {
      w.write(frame(0.01 * k, 3), {body});
      // after each frame the collection is complete and lists it
      const auto e = PvdCollection::parse(read_text(dir + "/bed.pvd"));
      ASSERT_EQ(e.size(), static_cast<std::size_t>(k + 1));
      EXPECT_EQ(e.back().time_s, 0.01 * k);
      EXPECT_TRUE(file_exists(dir + "/" + e.back().file)) << e.back().file;
      EXPECT_EQ(PvdCollection::parse(read_text(dir + "/bed_bodies.pvd")).size(), static_cast<std::size_t>(k + 1));
    }
    EXPECT_EQ(w.frames(), 4u);
    EXPECT_TRUE(file_exists(dir + "/bed_000003.vtp"));
    EXPECT_TRUE(file_exists(dir + "/bed_bodies_000003.vtp"));
  }
  // A run resumed from a checkpoint taken after frame 2: frames 2 and 3 are written again.
  VtkSeriesWriter again(dir, "bed");
  again.resume(2);
  EXPECT_EQ(again.frames(), 2u);
  again.write(frame(0.5, 3), {body});
  const auto e = PvdCollection::parse(read_text(dir + "/bed.pvd"));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[1].time_s, 0.01);
  EXPECT_EQ(e[2].time_s, 0.5);
  EXPECT_EQ(e[2].file, "bed_000002.vtp");
  EXPECT_EQ(PvdCollection::parse(read_text(dir + "/bed_bodies.pvd")).size(), 3u);
  scincus::test::VtpFile v;
  std::string why;
  ASSERT_TRUE(scincus::test::read_vtp(dir + "/bed_000002.vtp", v, &why)) << why;
  EXPECT_EQ(v.values<double>("FieldData", "TimeValue"), (std::vector<double>{0.5}));

  // no bodies: no bodies files
  const std::string lone = scincus::test::make_temp_dir("pvd_lone");
  VtkSeriesWriter w(lone, "bed");
  w.write(frame(0, 2), {});
  EXPECT_TRUE(file_exists(lone + "/bed.pvd"));
  EXPECT_FALSE(file_exists(lone + "/bed_bodies.pvd"));
}

}  // namespace
