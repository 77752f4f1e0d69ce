// scincus.sweep's Slurm backend refuses bad options with exit code 2 and a
// message naming the option, before it needs Slurm: no cluster is started
// here (slurm_sweep_test.cpp runs sweeps on one).
#include <gtest/gtest.h>

#include "lua/tests/lua_test_util.h"
#include "test_util.h"

namespace scincus::test {
namespace {

TEST(SlurmSweepOptions, BadOptionsAreRefused) {
  LuaFixture f;
  const std::string head = "local s = scincus.load('tiny.yaml')\nscincus.sweep(s, {{frequency_hz = 1}}, ";
  struct Case {
    const char* options;
    const char* message;
  };
  const Case cases[] = {
      {"{backend = 'pbs', out = 'o'}", "sweep: option 'backend': unknown backend 'pbs' (known: local, slurm)"},
      {"{cores = 2}", "sweep: option 'cores' is for backend = \"slurm\""},
      {"{backend = 'slurm'}", "sweep: backend 'slurm' needs option 'out'"},
      {"{backend = 'slurm', out = 'o', memory = 'lots'}", "sweep: option 'memory': 'lots' is not a size"},
      {"{backend = 'slurm', out = 'o', time = '1h'}", "sweep: option 'time': '1h' is not a Slurm time limit"},
      {"{backend = 'slurm', out = 'o', cores = 0}", "sweep: option 'cores': a count from 1 to 4096"},
      {"{backend = 'slurm', out = 'o', partition = 'a b'}", "sweep: option 'partition': 'a b' is not a partition"},
      {"{backend = 'slurm', out = 'o', sbatch_args = {'--array=1-9'}}",
       "sweep: option 'sbatch_args': '--array=1-9': the sweep sets --array itself"},
      {"{backend = 'slurm', out = 'o', poll_s = -1}", "sweep: option 'poll_s': a positive number expected"},
      {"{backend = 'slurm', out = 'o', prepare = 'maybe'}", "sweep: option 'prepare': true, false or \"auto\""},
      {"{backend = 'slurm', out = 'o', in_process = true}", "sweep: option 'in_process' does not go with"},
      {"{backend = 'slurm', out = 'o', frobnicate = 1}", "sweep: unknown option 'frobnicate'"},
  };
  for (const Case& c : cases) {
    CommandResult r = f.script("bad.lua", head + c.options + ")\n");
    EXPECT_EQ(r.exit_code, 2) << c.options << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.options << "\n" << r.output;
  }
  // No sbatch on PATH (an empty folder as PATH).
  run_command("mkdir -p '" + f.dir + "/empty'");
  write_text(f.dir + "/nosbatch.lua", head + "{backend = 'slurm', out = 'o'})\n");
  CommandResult r = run_command("cd '" + f.dir + "' && PATH='" + f.dir + "/empty' " + SCINCUS_EXE + " script nosbatch.lua");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sweep: backend 'slurm' needs the Slurm command 'sbatch' on PATH"), std::string::npos)
      << r.output;
  // Under the sandbox a script cannot submit cluster jobs.
  r = f.script("sandboxed.lua", head + "{backend = 'slurm', out = 'o'})\n", "--sandbox --out .");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not available under --sandbox"), std::string::npos) << r.output;
  // The command line names the option too.
  r = run_command("cd '" + f.dir + "' && " + SCINCUS_EXE + " script " + source_path("scripts/sweep.lua") +
                  " tiny.yaml --values frequency_hz=1,2 --backend slurm --out o --memory lots");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("option 'memory'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace scincus::test
