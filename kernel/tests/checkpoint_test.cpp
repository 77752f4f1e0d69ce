// Checkpoints: a resumed run equals the uninterrupted one bit for bit; a
// signal leaves a resumable directory; damaged checkpoints are refused.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_util.h"

namespace {

using scincus::test::read_text;
using scincus::test::run_command;
using scincus::test::run_scincus;

// A robot swimming in empty space: no rigid contacts, so the whole state is
// the World's bodies and the plugins' own (what a checkpoint holds).
const char* kScene =
    "world: {dt_s: 1.0e-3, duration_s: DURATION, gravity_m_s2: [0, 0, 0]}\n"
    "robot: {type: segmented, segments: 5, motion: fixed_depth}\n"
    "gait: {type: traveling_wave, frequency_hz: 1.0}\n"
    "sensors: {com_tracker: {}, joint_torque: {}, swim_summary: {}, markers: {}}\n";

std::string scene_file(const std::string& dir, const std::string& duration) {
  std::string text = kScene;
  text.replace(text.find("DURATION"), 8, duration);
  scincus::test::write_text(dir + "/s.yaml", text);
  return dir + "/s.yaml";
}

void expect_same_outputs(const std::string& a, const std::string& b) {
  for (const char* s : {"com_tracker", "joint_torque", "swim_summary", "markers"}) {
    std::string x = read_text(a + "/series/" + s + ".csv");
    EXPECT_GT(x.size(), 100u) << s;
    EXPECT_TRUE(x == read_text(b + "/series/" + s + ".csv")) << s << " differs";
  }
  EXPECT_EQ(scincus::test::summary_without_machine_figures(read_text(a + "/summary.json")),
            scincus::test::summary_without_machine_figures(read_text(b + "/summary.json")));
}

TEST(Checkpoint, ResumedRunEqualsUninterruptedBitForBit) {
  std::string dir = scincus::test::make_temp_dir("ckpt");
  std::string scene = scene_file(dir, "2.0");
  ASSERT_EQ(run_scincus("run " + scene + " --quiet --out " + dir + "/whole").exit_code, 0);
  auto r = run_scincus("run " + scene + " --quiet --out " + dir + "/split --checkpoint-every 0.25 --stop-at 1.3");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("resume with `scincus run --resume " + dir + "/split`"), std::string::npos) << r.output;
  EXPECT_NE(read_text(dir + "/split/summary.json").find("\"status\": \"interrupted\""), std::string::npos);
  r = run_scincus("run --resume " + dir + "/split --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(dir + "/whole", dir + "/split");
}

// A resumed run given no interval keeps the one its first part was started
// with: its checkpoint moves on past where it was resumed, so a second stop
// loses no more than the first would have.
TEST(Checkpoint, ResumedRunKeepsCheckpointingAtItsInterval) {
  std::string dir = scincus::test::make_temp_dir("ckpt_every");
  std::string scene = scene_file(dir, "2.0");
  auto r = run_scincus("run " + scene + " --quiet --out " + dir + "/run --checkpoint-every 0.25 --stop-at 0.6");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(read_text(dir + "/run/checkpoint_every_s"), "0.25\n");
  const std::string at_stop = read_text(dir + "/run/checkpoint.bin");
  r = run_scincus("run --resume " + dir + "/run --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(read_text(dir + "/run/checkpoint.bin") == at_stop) << "no checkpoint after the resume";
  // that checkpoint (t = 1.75 s) resumes to the same end as the whole run
  ASSERT_EQ(run_scincus("run " + scene + " --quiet --out " + dir + "/whole").exit_code, 0);
  r = run_scincus("run --resume " + dir + "/run --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_outputs(dir + "/whole", dir + "/run");
  // a damaged interval file is refused by name
  scincus::test::write_text(dir + "/run/checkpoint_every_s", "x\n");
  r = run_scincus("run --resume " + dir + "/run --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint_every_s"), std::string::npos) << r.output;
  // a fresh run into the same folder without an interval leaves none behind
  // for its own resume to take up
  r = run_scincus("run " + scene + " --quiet --out " + dir + "/run --stop-at 0.6");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(scincus::test::file_exists(dir + "/run/checkpoint_every_s"));
}

TEST(Checkpoint, SignalMidRunLeavesAResumableDirectory) {
  std::string dir = scincus::test::make_temp_dir("sigint");
  std::string scene = scene_file(dir, "40.0");
  // SIGINT after a second of wall time, well before the end.
  auto r = run_command("timeout --preserve-status -s INT 1 " + std::string(SCINCUS_EXE) + " run " + scene + " --quiet --out " + dir + "/cut");
  ASSERT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("interrupted by a signal"), std::string::npos) << r.output;
  ASSERT_TRUE(scincus::test::file_exists(dir + "/cut/checkpoint.bin"));
  r = run_scincus("run --resume " + dir + "/cut --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(run_scincus("run " + scene + " --quiet --out " + dir + "/whole").exit_code, 0);
  expect_same_outputs(dir + "/whole", dir + "/cut");
}

class DamagedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = scincus::test::make_temp_dir("damaged");
    scene = scene_file(dir, "1.0");
    ASSERT_EQ(run_scincus("run " + scene + " --quiet --out " + dir + "/run --stop-at 0.5").exit_code, 3);
    bytes = read_text(dir + "/run/checkpoint.bin");
    ASSERT_GT(bytes.size(), 100u);
  }
  scincus::test::CommandResult resume_with(const std::string& content) {
    scincus::test::write_text(dir + "/run/checkpoint.bin", content);
    return run_scincus("run --resume " + dir + "/run --quiet");
  }
  std::string dir, scene, bytes;
};

TEST_F(DamagedCheckpoint, FlippedByteIsRefusedByTheChecksum) {
  std::string bad = bytes;
  bad[bad.size() / 2] ^= 0x10;
  auto r = resume_with(bad);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checksum does not match"), std::string::npos) << r.output;
}

TEST_F(DamagedCheckpoint, TruncatedFileIsRefused) {
  auto r = resume_with(bytes.substr(0, bytes.size() - 7));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint is truncated"), std::string::npos) << r.output;
  r = resume_with("SCINC");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a Scincus checkpoint"), std::string::npos) << r.output;
}

TEST_F(DamagedCheckpoint, CheckpointOfAnotherSceneIsRefused) {
  std::string other = read_text(dir + "/run/scene.resolved.yaml");
  other.replace(other.find("segments: 5"), 11, "segments: 6");
  scincus::test::write_text(dir + "/run/scene.resolved.yaml", other);
  auto r = resume_with(bytes);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("written by another scene"), std::string::npos) << r.output;
}

TEST(Checkpoint, ResumeWithoutCheckpointIsAClearError) {
  std::string dir = scincus::test::make_temp_dir("nockpt");
  std::string scene = scene_file(dir, "0.2");
  ASSERT_EQ(run_scincus("run " + scene + " --quiet --out " + dir + "/run").exit_code, 0);
  auto r = run_scincus("run --resume " + dir + "/run --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checkpoint.bin: cannot open checkpoint"), std::string::npos) << r.output;
}

}  // namespace
