// Inputs the fuzzers (fuzz/) found, or that review found in the same code,
// each fed through the fuzz target's own path (fuzz/harness.h): each must now
// give a clean error, and no file outside the run may be touched.
// fuzz/tests/make_inputs.py writes the hand-made ones.
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>

#include "../../fuzz/harness.h"
#include "test_util.h"

namespace {

using scincus::fuzz::FuzzInvariant;

const std::string kInputs = std::string(SCINCUS_SOURCE_DIR) + "/fuzz/tests/inputs/";

std::string input(const std::string& name) {
  std::string bytes = scincus::fuzz::read_bytes(kInputs + name);
  EXPECT_FALSE(bytes.empty()) << "missing input " << kInputs + name;
  return bytes;
}

struct Scratch {
  std::string dir = scincus::test::make_temp_dir("fuzzreg");
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

// ---------------------------------------------------------------- bed cache

TEST(FuzzRegressionBedCache, ParticleCountThatWrapsTheSizeCheckIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::bed_cache_input(input("bed_cache_count_overflow.bin"), s.dir));
  EXPECT_EQ(why, "size mismatch");
}

TEST(FuzzRegressionBedCache, NanPouredCountIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::bed_cache_input(input("bed_cache_nan_poured.bin"), s.dir));
  EXPECT_NE(why.find("corrupted"), std::string::npos) << why;
}

TEST(FuzzRegressionBedCache, EmptyBedReadsWithoutCopyingFromNull) {
  Scratch s;
  std::string why = "not run";
  ASSERT_NO_THROW(why = scincus::fuzz::bed_cache_input(input("bed_cache_empty.bin"), s.dir));
  EXPECT_EQ(why, "");
}

TEST(FuzzRegressionBedCache, KeyLengthThatWrapsIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::bed_cache_input(input("bed_cache_key_length_wrap.bin"), s.dir));
  EXPECT_EQ(why, "truncated");
}

// ---------------------------------------------------------------- checkpoints

TEST(FuzzRegressionCheckpoint, SeriesNameOutsideTheRunIsRefusedAndNothingIsCut) {
  Scratch s;
  // The harness's world writes into s.dir/run; the checkpoint names
  // series/../victim.txt, i.e. s.dir/run/victim.txt.
  std::filesystem::create_directories(s.dir + "/run/series");
  scincus::test::write_text(s.dir + "/run/victim.txt", "precious\n");
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_series_traversal.bin"), s.dir));
  EXPECT_NE(why.find("not a file name"), std::string::npos) << why;
  EXPECT_EQ(scincus::test::read_text(s.dir + "/run/victim.txt"), "precious\n");
}

TEST(FuzzRegressionCheckpoint, SeriesLongerThanItsFileIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_series_grows.bin"), s.dir));
  EXPECT_NE(why.find("is shorter"), std::string::npos) << why;
  // The file was not padded to the claimed length.
  struct stat st;
  ASSERT_EQ(stat((s.dir + "/run/series/com.csv").c_str(), &st), 0);
  EXPECT_LT(st.st_size, 1 << 20);
}

TEST(FuzzRegressionCheckpoint, UnknownMotionModeIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_bad_motion.bin"), s.dir));
  EXPECT_NE(why.find("motion mode 7"), std::string::npos) << why;
}

TEST(FuzzRegressionCheckpoint, BoolByteOtherThanZeroOrOneIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_bad_bool.bin"), s.dir));
  EXPECT_NE(why.find("where a bool belongs"), std::string::npos) << why;
}

TEST(FuzzRegressionCheckpoint, NonFiniteBodyStateIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_nan_body.bin"), s.dir));
  EXPECT_NE(why.find("is not finite"), std::string::npos) << why;
}

TEST(FuzzRegressionCheckpoint, NegativeStepIsRefused) {
  Scratch s;
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::checkpoint_input(input("checkpoint_negative_step.bin"), s.dir));
  EXPECT_NE(why.find("clock is not a time"), std::string::npos) << why;
}

// fuzz_checkpoint: an empty vector in a plugin's state: StateReader::vector
// resized it to 0 and memcpy'd into its null data() (UBSan: "null pointer
// passed as argument 1"). Any plugin saving an empty vector hit this.
TEST(FuzzRegressionCheckpoint, EmptyVectorInAPluginStateReadsBack) {
  Scratch s;
  EXPECT_NO_THROW(scincus::fuzz::checkpoint_input(input("checkpoint_empty_vector.bin"), s.dir));
  scincus::StateWriter out;
  out.vector(std::vector<double>{});
  out.vector(std::vector<std::int32_t>{4});
  scincus::StateReader in(out.buffer().data(), out.buffer().size(), "test");
  std::vector<double> a{1.0};
  std::vector<std::int32_t> b;
  in.vector(a);
  in.vector(b);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(b, std::vector<std::int32_t>{4});
  EXPECT_TRUE(in.at_end());
}

TEST(FuzzRegressionCheckpoint, StateReaderRefusesABoolByteOfTwo) {
  const char bytes[1] = {2};
  scincus::StateReader in(bytes, 1, "test");
  EXPECT_THROW(in.value<bool>(), scincus::InputError);
  const char ok[2] = {0, 1};
  scincus::StateReader good(ok, 2, "test");
  EXPECT_FALSE(good.value<bool>());
  EXPECT_TRUE(good.value<bool>());
}

// ---------------------------------------------------------------- scenes

std::string scene_error(const std::string& name) {
  std::string why;
  EXPECT_NO_THROW(why = scincus::fuzz::scene_input(input(name), scincus::default_registry()));
  return why;
}

// fuzz_scene: `--set robot.segments=5` where `robot:` is a scalar threw
// YAML::BadSubscript out of Scene::set (exit 1, "internal error").
TEST(FuzzRegressionScene, SetInsideAScalarIsAnInputError) {
  std::string why = scene_error("scene_set_inside_scalar.yaml");
  EXPECT_NE(why.find("--set robot.segments=5"), std::string::npos) << why;
  EXPECT_NE(why.find("'robot' is a value, not a mapping"), std::string::npos) << why;
}

// ---------------------------------------------------------------- DEM engine state

TEST(FuzzRegressionDemState, ParticleFarOutsideTheGridStepsWithoutOverflow) {
  // Positions ~1e43 m apart: the cell index was converted to an integer
  // before it was clamped (undefined behaviour; UBSan stops on it). Now the
  // grid places them and the state is refused for its particle order.
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::dem_state_input(input("dem_state_far_particle.bin")));
  EXPECT_NE(why.find("particle order"), std::string::npos) << why;
}

TEST(FuzzRegressionDemState, TheEnginesOwnStatesAreAcceptedAndSaveBackTheSame) {
  Scratch s;
  scincus::fuzz::write_dem_state_seeds(s.dir);
  for (const char* seed : {"fresh", "stepped"}) {
    std::string why = "not run";
    EXPECT_NO_THROW(why = scincus::fuzz::dem_state_input(scincus::fuzz::read_bytes(s.dir + "/" + seed))) << seed;
    EXPECT_EQ(why, "") << seed;
  }
  // one byte short: refused cleanly
  const std::string cut = scincus::fuzz::read_bytes(s.dir + "/stepped");
  std::string why;
  ASSERT_NO_THROW(why = scincus::fuzz::dem_state_input(cut.substr(0, cut.size() - 1)));
  EXPECT_NE(why.find("corrupt"), std::string::npos) << why;
}

// ---------------------------------------------------------------- all saved inputs

// Every saved input, whatever it was found in, goes through its target's
// path without an exception other than the documented clean error (the
// harness returns that), and without a broken invariant.
TEST(FuzzRegressionReplay, EverySavedInputGivesACleanResult) {
  std::vector<std::string> names;
  DIR* d = opendir(kInputs.c_str());
  ASSERT_NE(d, nullptr);
  while (dirent* e = readdir(d))
    if (e->d_name[0] != '.') names.push_back(e->d_name);
  closedir(d);
  std::sort(names.begin(), names.end());
  ASSERT_FALSE(names.empty());
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    Scratch s;
    std::string bytes = input(name);
    if (name.rfind("bed_cache_", 0) == 0) {
      EXPECT_NO_THROW(scincus::fuzz::bed_cache_input(bytes, s.dir));
    } else if (name.rfind("checkpoint_", 0) == 0) {
      EXPECT_NO_THROW(scincus::fuzz::checkpoint_input(bytes, s.dir));
    } else if (name.rfind("dem_state_", 0) == 0) {
      EXPECT_NO_THROW(scincus::fuzz::dem_state_input(bytes));
    } else if (name.rfind("scene_", 0) == 0) {
      EXPECT_NO_THROW(scincus::fuzz::scene_input(bytes, scincus::default_registry()));
    } else if (name.rfind("expression_", 0) == 0) {
      EXPECT_NO_THROW(scincus::fuzz::expression_input(bytes));
    } else if (name.rfind("lua_", 0) == 0) {
      // The saved scripts check their own outcome (each error is the clean
      // one) and end normally when it is.
      int code = -1;
      EXPECT_NO_THROW(code = scincus::fuzz::lua_input(bytes, s.dir, 20.0));
      EXPECT_EQ(code, 0);
    } else {
      ADD_FAILURE() << "input of no known target (name it bed_cache_*, checkpoint_*, dem_state_*, scene_*, expression_*, lua_*)";
    }
  }
}

}  // namespace
