// scincus.sweep(..., {backend = "slurm"}) against a real single-node Slurm
// started on this machine (lua/sweep/tests/slurm_local.sh: munged, slurmctld and
// slurmd from Debian's packages, configured for localhost in a temporary
// folder): the gathered table equals the local backend's, a killed task is
// resumed or rerun by resubmitting, and a DEM bed is prepared once before
// the array (bad options: slurm_options_test.cpp). Where Slurm cannot start (packages
// missing, no root, a container that refuses the daemons) the tests that need
// it are skipped with the reason; SCINCUS_REQUIRE_SLURM=1 makes that a failure.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "test_util.h"

namespace scincus::test {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A script run from `dir`: `scincus script [options] NAME ARGS`.
CommandResult run_script(const std::string& dir, const std::string& name, const std::string& text,
                         const std::string& options = "", const std::string& args = "", const std::string& env = "") {
  write_text(dir + "/" + name, text);
  return run_command("cd " + shell_quote(dir) + " && " + env + " " + std::string(SCINCUS_EXE) + " script " + options +
                     " " + name + " " + args);
}

// Deep comparison of two result tables in Lua, ignoring what the wall clock
// decides (every key ending in wall_s, particle_steps_per_s) and where each
// sweep wrote (out).
// `tolerant` lists runs compared to a relative 2e-2 (a run resumed from a
// checkpoint on a rigid floor, whose Bullet contact caches are not saved).
const char* kCompareLua = R"LUA(
local skip = setmetatable({particle_steps_per_s = true, out = true}, {__index = function(_, k)
  return type(k) == "string" and k:match("wall_s$") ~= nil
end})
local function same(x, y, path)
  if type(x) ~= type(y) then return false, path .. ": " .. type(x) .. " against " .. type(y) end
  if type(x) == "table" then
    for k, v in pairs(x) do
      if not skip[k] then
        local ok, why = same(v, y[k], path .. "." .. tostring(k))
        if not ok then return false, why end
      end
    end
    for k in pairs(y) do
      if x[k] == nil and not skip[k] then return false, path .. "." .. tostring(k) .. " missing" end
    end
    return true
  end
  if x == y or (x ~= x and y ~= y) then return true end
  return false, path .. ": " .. tostring(x) .. " against " .. tostring(y)
end
-- Exact equality of two result tables, wall-clock figures aside.
function compare(a, b)
  if #a ~= #b then return false, "lengths " .. #a .. " and " .. #b end
  for i = 1, #a do
    local ok, why = same(a[i], b[i], "run " .. i)
    if not ok then return false, why end
  end
  return true
end
)LUA";

class SlurmSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skip_reason_.clear();
    if (std::getenv("SCINCUS_SKIP_SLURM_TESTS")) {
      skip_reason_ = "SCINCUS_SKIP_SLURM_TESTS is set";
      return;
    }
    slurm_dir_ = make_temp_dir("slurm");
    const auto t0 = std::chrono::steady_clock::now();
    CommandResult r = run_command(source_path("lua/sweep/tests/slurm_local.sh") + " start " + slurm_dir_);
    start_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.exit_code != 0) {
      std::string out = r.output;
      while (!out.empty() && out.back() == '\n') out.pop_back();
      skip_reason_ = "Slurm cannot start here: " +
                     out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1);
      std::fprintf(stderr, "slurm_local.sh start said:\n%s\n", r.output.c_str());
      run_command("rm -rf " + shell_quote(slurm_dir_));
      slurm_dir_.clear();
      return;
    }
    setenv("SLURM_CONF", (slurm_dir_ + "/slurm.conf").c_str(), 1);
    std::printf("single-node Slurm started in %.1f s (%s)\n", start_s_, slurm_dir_.c_str());
  }

  static void TearDownTestSuite() {
    if (!slurm_dir_.empty()) {
      CommandResult r = run_command(source_path("lua/sweep/tests/slurm_local.sh") + " stop " + slurm_dir_);
      EXPECT_EQ(r.exit_code, 0) << r.output;
      slurm_dir_.clear();
    }
  }

  void SetUp() override {
    if (!skip_reason_.empty()) {
      if (std::getenv("SCINCUS_REQUIRE_SLURM")) FAIL() << skip_reason_ << " (SCINCUS_REQUIRE_SLURM is set)";
      GTEST_SKIP() << skip_reason_;
    }
    dir_ = make_temp_dir("slurm_sweep");
  }

  void TearDown() override {
    if (!dir_.empty() && !std::getenv("SCINCUS_KEEP_TEST_DIRS")) run_command("rm -rf " + shell_quote(dir_));
  }

  std::string dir_;
  static std::string slurm_dir_;
  static std::string skip_reason_;
  static double start_s_;
};

std::string SlurmSweep::slurm_dir_;
std::string SlurmSweep::skip_reason_;
double SlurmSweep::start_s_ = 0;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The simulated time of the last row of a run's com_tracker series.
double series_time(const std::string& run_dir) {
  std::string text = read_text(run_dir + "/series/com_tracker.csv");
  while (!text.empty() && text.back() == '\n') text.pop_back();
  auto nl = text.rfind('\n');
  if (nl == std::string::npos) return 0;
  return std::atof(text.c_str() + nl + 1);
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A CSV's lines without the columns whose header ends in `suffix` (the
// wall-clock figures: wall_s, setup_wall_s, contacts_wall_s, ...).
std::vector<std::string> csv_without(const std::string& path, const std::string& suffix) {
  std::vector<std::string> out;
  std::stringstream in(read_text(path));
  std::string line;
  std::vector<bool> drop;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (drop.empty())
      for (const auto& name : cells)
        drop.push_back(name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0);
    std::string kept;
    for (size_t k = 0; k < cells.size(); ++k)
      if (k >= drop.size() || !drop[k]) kept += cells[k] + ",";
    out.push_back(kept);
  }
  return out;
}

TEST_F(SlurmSweep, GathersTheSameTableAsTheLocalBackend) {
  const std::string scene = source_path("scenes/rigid_floor_isotropic.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  CommandResult r = run_script(dir_, "same.lua", std::string(kCompareLua) + R"LUA(
local s = scincus.load(scincus.args[1])
s:set("cycles", 1)
local sets = {{frequency_hz = 0.5}, {frequency_hz = 1}, {frequency_hz = 2}}
local slurm = {backend = "slurm", out = "slurm", cores = 1, memory = "200M", time = "5", poll_s = 0.3,
               prepare = true}
local t = scincus.clock()
local a = scincus.sweep(s, sets, slurm)
print(string.format("SLURM_S %.2f", scincus.clock() - t))
local b = scincus.sweep(s, sets, {out = "local", jobs = 2, threads = 1, quiet = true})
print("EQUAL", compare(a, b))
print("ROW", a[3].status, a[3].exit_code, a[3].out, a[3].params.frequency_hz, a[3].summary.sim_time_s,
      #a[3].series.com_tracker.t_s)
-- Again: every run finished, nothing is submitted, the same table comes back.
local c = scincus.sweep(s, sets, slurm)
print("AGAIN", compare(c, b))
slurm.wait = false
local j = scincus.sweep(s, sets, slurm)
print("NOWAIT", j.job_id, #j.submitted, j.runs)
)LUA",
                                "", scene);
  const double lua_s = seconds_since(t0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("EQUAL\ttrue"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ROW\tok\t0\tslurm/run_003\t2\t0.5\t51"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("AGAIN\ttrue"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("all 3 runs finished earlier"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("NOWAIT\tnil\t0\t3"), std::string::npos) << r.output;
  // The preparation job ran before the array, once (one bed-free scene).
  EXPECT_NE(r.output.find("after preparation job"), std::string::npos) << r.output;
  EXPECT_NE(read_text(dir_ + "/slurm/slurm/prepare.out").find("preparing for run_001"), std::string::npos);

  const std::string script = read_text(dir_ + "/slurm/slurm/sweep.sbatch");
  for (const char* line : {"#SBATCH --array=1-3\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --mem=200M\n",
                           "#SBATCH --time=5\n", "--threads 1"})
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  std::string args = read_text(dir_ + "/slurm/run_002/run.args");
  EXPECT_EQ(args, scene + "\n--set\ncycles=1\n--set\nfrequency_hz=1\n");

  // The same from the command line: scripts/sweep.lua, the CSV it writes.
  const auto t1 = std::chrono::steady_clock::now();
  const std::string cli = source_path("scripts/sweep.lua") + " " + scene +
                          " --set cycles=1 --values frequency_hz=0.5,2 --values A_over_lambda=0.2,0.25 ";
  CommandResult cs = run_command("cd " + shell_quote(dir_) + " && " + SCINCUS_EXE + " script " + cli +
                                 "--backend slurm --cores 1 --time 5 --poll 0.3 --out cli_slurm");
  ASSERT_EQ(cs.exit_code, 0) << cs.output;
  CommandResult cl = run_command("cd " + shell_quote(dir_) + " && " + SCINCUS_EXE + " script " + cli +
                                 "--jobs 2 --threads 1 --quiet --out cli_local");
  ASSERT_EQ(cl.exit_code, 0) << cl.output;
  const double cli_s = seconds_since(t1);
  std::vector<std::string> slurm_csv = csv_without(dir_ + "/cli_slurm/sweep.csv", "wall_s");
  EXPECT_EQ(slurm_csv.size(), 5u);
  EXPECT_EQ(slurm_csv, csv_without(dir_ + "/cli_local/sweep.csv", "wall_s"));
  EXPECT_EQ(slurm_csv[0].rfind("run,frequency_hz,A_over_lambda,status,error,", 0), 0u) << slurm_csv[0];
  std::printf("end to end: Lua sweeps (Slurm, local, again) %.1f s, command line (Slurm + local) %.1f s\n", lua_s,
              cli_s);
}

TEST_F(SlurmSweep, KilledTasksAreResumedOrRerunByResubmission) {
  // A robot swimming in empty space: no rigid contacts, so a resumed run is
  // bit-identical to an uninterrupted one (Bullet's contact manifolds are not
  // checkpointed) and the tables must agree exactly.
  const std::string scene = dir_ + "/free_swimmer.yaml";
  write_text(scene,
             "name: free_swimmer\n"
             "params: {cycles: 5, frequency_hz: 0.5, A_over_lambda: 0.2}\n"
             "world: {dt_s: 1.0e-3, duration_s: \"${cycles / frequency_hz}\", gravity_m_s2: [0, 0, 0]}\n"
             "robot: {type: segmented, segments: 5, motion: fixed_depth}\n"
             "gait: {type: traveling_wave, frequency_hz: \"${frequency_hz}\", A_over_lambda: \"${A_over_lambda}\"}\n"
             "sensors: {com_tracker: {}, joint_torque: {}, swim_summary: {}}\n");
  // Run 1 is short; runs 2 and 3 run long enough (120 s simulated, seconds of
  // wall time) to be killed mid-way.
  const std::string common = std::string(kCompareLua) + R"LUA(
s = scincus.load(scincus.args[1])
sets = {{cycles = 1}, {cycles = 60}, {cycles = 60, A_over_lambda = 0.25}}
slurm = {backend = "slurm", out = "sweep", cores = 1, time = "10", poll_s = 0.3, check = false}
function show(rs)
  for i, r in ipairs(rs) do
    print(string.format("RUN %d %s %d %s", i, r.status, r.exit_code, (r.error or ""):gsub("\n", " | ")))
  end
end
)LUA";
  // Phase 1, in the background: submit, then wait for the job and gather it.
  write_text(dir_ + "/phase1.lua", common + R"LUA(
slurm.wait = false
local j = scincus.sweep(s, sets, slurm)
print("JOB", j.job_id)
slurm.wait = true
show(scincus.sweep(s, sets, slurm))
)LUA");
  const auto t0 = std::chrono::steady_clock::now();
  run_command("(cd " + shell_quote(dir_) + " && " + SCINCUS_EXE + " script phase1.lua " + scene +
              " > phase1.log 2>&1; echo $? > phase1.rc) </dev/null >/dev/null 2>&1 &");

  // Once runs 2 and 3 are under way: scancel both (Slurm's SIGTERM, as at a
  // time limit: the run writes a final checkpoint).
  std::string job;
  bool under_way = false;
  for (int k = 0; k < 1200 && !under_way; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::string record = read_text(dir_ + "/sweep/slurm/job");
    if (record.rfind("array ", 0) == 0) job = record.substr(6, record.find('\n') - 6);
    under_way = !job.empty() && series_time(dir_ + "/sweep/run_002") > 0.5 &&
                series_time(dir_ + "/sweep/run_003") > 0.5;
  }
  ASSERT_TRUE(under_way) << read_text(dir_ + "/phase1.log");
  for (const char* task : {"_2", "_3"}) {
    CommandResult c = run_command("scancel " + job + task);
    ASSERT_EQ(c.exit_code, 0) << c.output;
  }
  for (int k = 0; k < 600 && !file_exists(dir_ + "/phase1.rc"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string phase1 = read_text(dir_ + "/phase1.log");
  ASSERT_EQ(read_text(dir_ + "/phase1.rc"), "0\n") << phase1;
  // The failed tasks are reported, with their logs.
  EXPECT_NE(phase1.find("RUN 1 ok 0"), std::string::npos) << phase1;
  EXPECT_NE(phase1.find("RUN 2 interrupted 3 scincus: simulation failed: interrupted by a signal"), std::string::npos)
      << phase1;
  EXPECT_NE(phase1.find("RUN 3 interrupted 3"), std::string::npos) << phase1;
  EXPECT_NE(phase1.find("checkpoint written"), std::string::npos) << phase1;
  EXPECT_NE(phase1.find("Slurm log " + dir_ + "/sweep/slurm/task_2.out"), std::string::npos) << phase1;
  ASSERT_TRUE(file_exists(dir_ + "/sweep/run_002/checkpoint.bin"));
  // Run 3 as a task killed before it could write a checkpoint (SIGKILL, a
  // lost node): it must start again from the beginning.
  ASSERT_EQ(std::remove((dir_ + "/sweep/run_003/checkpoint.bin").c_str()), 0);
  const std::string run1_summary = read_text(dir_ + "/sweep/run_001/summary.json");

  // Phase 2: the same sweep again resubmits runs 2 and 3 only and completes.
  CommandResult r = run_script(dir_, "phase2.lua", common + R"LUA(
slurm.check = true
local a = scincus.sweep(s, sets, slurm)
show(a)
local b = scincus.sweep(s, sets, {out = "local", jobs = 2, threads = 1, quiet = true})
print("EQUAL", compare(a, b))
)LUA",
                               "", scene);
  const double total_s = seconds_since(t0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 of 3 runs submitted as Slurm job"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(array 2-3)"), std::string::npos) << r.output;
  for (const char* row : {"RUN 1 ok 0", "RUN 2 ok 0", "RUN 3 ok 0", "EQUAL\ttrue"})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << "\n" << r.output;
  EXPECT_EQ(read_text(dir_ + "/sweep/run_001/summary.json"), run1_summary);  // not rerun
  const std::string log1 = read_text(dir_ + "/sweep/slurm/task_1.out");
  const std::string log2 = read_text(dir_ + "/sweep/slurm/task_2.out");
  const std::string log3 = read_text(dir_ + "/sweep/slurm/task_3.out");
  EXPECT_EQ(count_of(log1, "task 1 (job"), 1u) << log1;
  EXPECT_EQ(count_of(log2, "task 2 (job"), 2u) << log2;
  EXPECT_EQ(count_of(log2, "resuming from"), 1u) << log2;
  EXPECT_EQ(count_of(log3, "task 3 (job"), 2u) << log3;
  EXPECT_EQ(count_of(log3, "resuming from"), 0u) << log3;
  EXPECT_NE(read_text(dir_ + "/sweep/run_002/stderr.log").find("resuming from"), std::string::npos);
  std::printf("killed tasks resumed / rerun: %.1f s in all\n", total_s);
}

// A DEM bed (a tiny one: a few hundred beads, under a second to pour) is
// prepared by the job before the array, once for both runs, and the runs
// load it from the shared cache.
TEST_F(SlurmSweep, PreparesTheBedOnceBeforeTheArray) {
  if (!file_exists(std::string(SCINCUS_BINARY_DIR) + "/plugins/scincus_dem.so"))
    GTEST_SKIP() << "the DEM plugin is not built";
  write_text(dir_ + "/bed.yaml",
             "name: small_bed\nworld:\n  dt_s: 1.0e-5\n  duration_s: 0.001\ncontacts:\n  dem:\n"
             "    container: [8, 8, 0]\n    fill_depth: 5\n    settle_min_s: 0.15\n");
  const std::string env = "SCINCUS_CACHE_DIR=" + shell_quote(dir_ + "/cache");
  const auto t0 = std::chrono::steady_clock::now();
  CommandResult r = run_script(dir_, "bed.lua", std::string(kCompareLua) + R"LUA(
local s = scincus.load("bed.yaml")
local sets = {{["world.duration_s"] = 0.001}, {["world.duration_s"] = 0.002}}
local a = scincus.sweep(s, sets, {backend = "slurm", out = "slurm", cores = 1, time = "5", poll_s = 0.3})
local b = scincus.sweep(s, sets, {out = "local", jobs = 2, threads = 1, quiet = true})
print("EQUAL", compare(a, b))
print("CACHE", a[1].summary.bed_from_cache, a[2].summary.bed_from_cache, a[2].summary.particles)
)LUA",
                               "", "", env);
  const double bed_s = seconds_since(t0);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("after preparation job"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("EQUAL\ttrue"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("CACHE\ttrue\ttrue\t"), std::string::npos) << r.output;
  const std::string prep = read_text(dir_ + "/slurm/slurm/prepare.sbatch");
  EXPECT_NE(prep.find("for run in run_001; do"), std::string::npos) << prep;  // one bed, prepared once
  const std::string prep_log = read_text(dir_ + "/slurm/slurm/prepare.out");
  EXPECT_EQ(count_of(prep_log, "dem: bed prepared"), 1u) << prep_log;
  std::printf("DEM bed prepared once, two runs from the cache: %.1f s\n", bed_s);
}

// ntasks = 2: one run over two MPI processes (`srun --mpi=pmix --ntasks=2`),
// its bed stepped by LAMMPS on both (contact/lammps_bed); the same drag as
// the same scene run here in one process (lammps_bed_test: 1 and 2
// processes agree to round-off).
TEST_F(SlurmSweep, OneRunSpansTwoTasks) {
  if (!file_exists(std::string(SCINCUS_BINARY_DIR) + "/plugins/scincus_lammps_bed.so"))
    GTEST_SKIP() << "contact/lammps_bed was not built (liblammps-dev and libopenmpi-dev missing)";
  const std::string scene = source_path("plugins/contact/lammps_bed/tests/drag_small.yaml");
  const std::string env = "SCINCUS_CACHE_DIR=" + shell_quote(dir_ + "/cache") +
                          " OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1";
  CommandResult r = run_script(dir_, "tasks.lua", std::string(kCompareLua) + R"LUA(
local s = scincus.load(scincus.args[1])
s:set("contacts.bed.type", "lammps_bed")
s:set("travel_m", 0.0005)
local sets = {{speed_m_s = 0.1}}
local a = scincus.sweep(s, sets, {backend = "slurm", out = "slurm", cores = 1, ntasks = 2, time = "10",
                                  poll_s = 0.3, threads = 1})
local b = scincus.sweep(s, sets, {out = "local", jobs = 1, threads = 1, quiet = true})
print("ENGINES", a[1].summary.dem_engine, "|", b[1].summary.dem_engine)
print("STATUS", a[1].status, b[1].status)
print("DRAG", string.format("%.17g %.17g", a[1].summary.drag_along_N, b[1].summary.drag_along_N))
)LUA",
                               "", scene, env);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("STATUS\tok\tok"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 MPI process(es)\t|\tlammps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 MPI process(es)"), std::string::npos) << r.output;
  const std::string script = read_text(dir_ + "/slurm/slurm/sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --ntasks=2"), std::string::npos) << script;
  EXPECT_NE(script.find("srun --mpi=pmix --ntasks=2 \"$scincus\" run"), std::string::npos) << script;
  double two = 0, one = 0;
  ASSERT_TRUE(two_numbers_after(r.output, "DRAG\t", two, one)) << r.output;
  EXPECT_GT(std::fabs(one), 0.1);
  EXPECT_NEAR(two, one, 1e-9 * std::fabs(one));
}

}  // namespace
}  // namespace scincus::test
