// SIGTERM while the bed is being prepared (minutes for a study-sized bed):
// the run stops within a second, says so in its summary and exit code, and
// caches nothing half-made.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "test_util.h"

namespace {

TEST(DemInterrupt, SigtermDuringBedPreparationStopsWithinASecond) {
  const std::string tmp = scincus::test::make_temp_dir("dem_interrupt");
  const std::string out = tmp + "/run", cache = tmp + "/cache";
  const std::string scene = scincus::test::source_path("scenes/subsurface_swim_reduced.yaml");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // An empty cache: this run pours its bed (about 15 minutes), never loads it.
    setenv("SCINCUS_CACHE_DIR", cache.c_str(), 1);
    const int log = ::open((tmp + "/stderr.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(log, 2);
    execl(SCINCUS_EXE, SCINCUS_EXE, "run", scene.c_str(), "--threads", "1", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));  // well inside the pour
  ASSERT_EQ(waitpid(pid, nullptr, WNOHANG), 0) << "the run ended before the signal";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(stop_s, 1.0) << "took " << stop_s << " s to stop";

  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const std::string err = scincus::test::read_text(tmp + "/stderr.log");
  EXPECT_NE(err.find("stopped while preparing the bed"), std::string::npos) << err;
  const std::string summary = scincus::test::read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("stopped while preparing the bed"), std::string::npos) << summary;
  // Nothing half-prepared was cached.
  std::error_code ec;
  const bool any_bed = std::filesystem::exists(cache + "/beds", ec) && !std::filesystem::is_empty(cache + "/beds", ec);
  EXPECT_FALSE(any_bed);
}

}  // namespace
