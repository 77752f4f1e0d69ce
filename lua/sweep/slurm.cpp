// scincus.sweep(scene, sets, {backend = "slurm", ...}): the runs of a sweep as
// one Slurm job array, on a filesystem the cluster's nodes share.
//
// Each set gets its run directory OUT/run_NNN, as in a local sweep, holding
// run.args (the `scincus run` arguments, one a line: what identifies the
// run). OUT/slurm/sweep.sbatch runs array task K in OUT/run_K: it skips a run
// whose summary says "ok", resumes one that left a checkpoint, else runs it
// from the start, and records the exit code in OUT/run_K/exit_code. Calling
// the sweep again submits only the runs without a finished summary, so a task
// that Slurm stopped (time limit, scancel, a node lost) is resumed or rerun.
// A scene whose plugins keep a cache on disk (a parameter `cache_dir`: the
// DEM's prepared beds) first gets OUT/slurm/prepare.sbatch, a job that sets
// up each distinct bed once; the array depends on it (afterok).
//
// While waiting, progress comes from squeue; outcomes come from the run
// directories (sacct needs an accounting database that small clusters lack),
// and the Slurm state of a task that left no exit code from `squeue -t all`
// or, when that has forgotten the job, sacct.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "sweep.h"
#include "scincus/error.h"
#include "scincus/log.h"

#include <nlohmann/json.hpp>


namespace fs = std::filesystem;

namespace scincus {
namespace lua {

const std::vector<std::string> kSlurmOnlyOptions = {"cores", "memory", "time", "partition", "sbatch_args",
                                                    "wait", "poll_s", "checkpoint_every", "prepare", "job_name",
                                                    "nodes", "mpi"};

int opt_ntasks(lua_State* L, int t) {
  const long long ntasks = opt_int(L, t, "ntasks", 1);
  if (ntasks < 1 || ntasks > 65536)
    raise(L, 2, "sweep: option 'ntasks': a count of MPI processes per run from 1 to 65536 expected, got " +
                    std::to_string(ntasks));
  return static_cast<int>(ntasks);
}

namespace {

// ---------------------------------------------------------------- options

struct SlurmOptions {
  int cores = 1;               // --cpus-per-task
  int ntasks = 1;              // --ntasks: MPI processes of one run (srun), for a bed spread over them (lammps_bed)
  int nodes = 0;               // --nodes (0: Slurm's choice)
  std::string mpi = "pmix";    // srun --mpi
  int threads = 1;             // scincus run --threads
  std::string memory;          // --mem (empty: the cluster's default)
  std::string time;            // --time (empty: the partition's default)
  std::string partition;       // --partition (empty: the default partition)
  std::vector<std::string> sbatch_args;  // passed as they are
  std::string job_name;
  bool wait = true;
  double poll_s = 5.0;
  double checkpoint_every_s = 0.0;  // 0: only the checkpoint a SIGTERM writes
  std::string prepare = "auto";     // "auto", "yes" or "no"
  int max_running = 0;              // the array's %N throttle (0: none)
};

[[noreturn]] void bad_option(lua_State* L, const std::string& name, const std::string& message) {
  raise(L, 2, "sweep: option '" + name + "': " + message);
}

// A number or string option as text ("" when absent), for the resources that
// Slurm spells either way (memory in MB or "4G", time in minutes or "1:00:00").
std::string opt_text(lua_State* L, int t, const char* name) {
  if (!t) return "";
  lua_getfield(L, t, name);
  std::string v;
  if (lua_isinteger(L, -1)) {
    v = std::to_string(static_cast<long long>(lua_tointeger(L, -1)));
  } else if (lua_type(L, -1) == LUA_TSTRING) {
    v = lua_tostring(L, -1);
  } else if (!lua_isnil(L, -1)) {
    lua_pop(L, 1);
    bad_option(L, name, "a string or an integer expected");
  }
  lua_pop(L, 1);
  return v;
}

double opt_positive(lua_State* L, int t, const char* name, double def) {
  if (!t) return def;
  lua_getfield(L, t, name);
  double v = def;
  if (!lua_isnil(L, -1)) {
    int ok = 0;
    v = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok || !(v > 0) || !std::isfinite(v)) bad_option(L, name, "a positive number expected");
    return v;
  }
  lua_pop(L, 1);
  return v;
}

SlurmOptions parse_options(lua_State* L, const SweepPlan& plan, const std::string& scene_name) {
  const int t = plan.options_index;
  SlurmOptions o;
  const long long cores = opt_int(L, t, "cores", 1);
  if (cores < 1 || cores > 4096) bad_option(L, "cores", "a count from 1 to 4096 expected, got " + std::to_string(cores));
  o.cores = static_cast<int>(cores);
  if (plan.threads < 0) raise(L, 2, "sweep: option 'threads': a count of at least 1 expected");
  o.threads = plan.threads > 0 ? plan.threads : o.cores;

  o.ntasks = opt_ntasks(L, t);
  const long long nodes = opt_int(L, t, "nodes", 0);
  if (nodes < 0 || nodes > o.ntasks)
    bad_option(L, "nodes", "a node count from 1 to ntasks (" + std::to_string(o.ntasks) + ") expected, got " +
                               std::to_string(nodes));
  o.nodes = static_cast<int>(nodes);
  o.mpi = opt_string(L, t, "mpi", "pmix");
  if (!std::regex_match(o.mpi, std::regex("[a-z0-9_]+")))
    bad_option(L, "mpi", "'" + o.mpi + "' is not an srun MPI plugin name (srun --mpi=list: pmix, pmi2, ...)");

  o.memory = opt_text(L, t, "memory");
  if (!o.memory.empty()) {
    if (!std::regex_match(o.memory, std::regex("[0-9]+[KMGTkmgt]?")))
      bad_option(L, "memory", "'" + o.memory + "' is not a size (megabytes, or a number with K, M, G or T: \"4G\")");
    std::transform(o.memory.begin(), o.memory.end(), o.memory.begin(), ::toupper);
  }
  o.time = opt_text(L, t, "time");
  if (!o.time.empty() && o.time != "UNLIMITED" && o.time != "INFINITE" &&
      !std::regex_match(o.time, std::regex("([0-9]+-[0-9]+(:[0-9]+){0,2})|([0-9]+(:[0-9]+){0,2})")))
    bad_option(L, "time",
               "'" + o.time + "' is not a Slurm time limit (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS)");
  o.partition = opt_string(L, t, "partition", "");
  if (!o.partition.empty() && !std::regex_match(o.partition, std::regex("[A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*")))
    bad_option(L, "partition", "'" + o.partition + "' is not a partition name (or a comma-separated list)");
  o.job_name = opt_string(L, t, "job_name", "scincus-" + scene_name);
  if (!std::regex_match(o.job_name, std::regex("[A-Za-z0-9_.+-]+")))
    bad_option(L, "job_name", "'" + o.job_name + "': letters, digits and _ . + - only");

  if (t) {
    lua_getfield(L, t, "sbatch_args");
    if (!lua_isnil(L, -1)) {
      if (!lua_istable(L, -1)) bad_option(L, "sbatch_args", "a list of strings expected");
      const lua_Integer n = luaL_len(L, -1);
      for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L, -1, i);
        if (lua_type(L, -1) != LUA_TSTRING) bad_option(L, "sbatch_args", "a list of strings expected");
        std::string a = lua_tostring(L, -1);
        lua_pop(L, 1);
        if (a.empty() || a[0] != '-' || a.find_first_of("\n\r") != std::string::npos)
          bad_option(L, "sbatch_args", "'" + a + "' is not an sbatch option (\"--qos=long\")");
        for (const char* ours : {"--array", "-a", "--dependency", "-d", "--output", "-o", "--chdir", "-D"})
          if (a == ours || a.rfind(std::string(ours) + "=", 0) == 0 ||
              (ours[1] != '-' && a.size() > 2 && a.compare(0, 2, ours) == 0))
            bad_option(L, "sbatch_args", "'" + a + "': the sweep sets " + ours + " itself");
        o.sbatch_args.push_back(a);
      }
    }
    lua_pop(L, 1);
  }
  o.wait = opt_bool(L, t, "wait", true);
  o.poll_s = opt_positive(L, t, "poll_s", 5.0);
  o.checkpoint_every_s = opt_positive(L, t, "checkpoint_every", 0.0);
  if (t) {
    lua_getfield(L, t, "prepare");
    if (lua_isboolean(L, -1)) o.prepare = lua_toboolean(L, -1) ? "yes" : "no";
    else if (lua_type(L, -1) == LUA_TSTRING && std::string(lua_tostring(L, -1)) == "auto") o.prepare = "auto";
    else if (!lua_isnil(L, -1)) bad_option(L, "prepare", "true, false or \"auto\" expected");
    lua_pop(L, 1);
  }
  if (plan.jobs_given) o.max_running = plan.jobs;
  return o;
}

// ---------------------------------------------------------------- programs

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    std::string candidate = dir + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

struct SlurmTools {
  std::string sbatch, squeue, scancel, sacct;
};

SlurmTools find_tools(lua_State* L) {
  SlurmTools t;
  t.sbatch = find_on_path("sbatch");
  t.squeue = find_on_path("squeue");
  t.scancel = find_on_path("scancel");
  t.sacct = find_on_path("sacct");  // optional: only for the state of a forgotten task
  const std::pair<const char*, const std::string*> required[] = {
      {"sbatch", &t.sbatch}, {"squeue", &t.squeue}, {"scancel", &t.scancel}};
  for (const auto& [name, path] : required)
    if (path->empty())
      raise(L, 2, std::string("sweep: backend 'slurm' needs the Slurm command '") + name +
                      "' on PATH (Debian package slurm-client), and a cluster it reaches");
  return t;
}

// ---------------------------------------------------------------- files

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void write_file(lua_State* L, const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f.flush()) raise(L, 1, "sweep: cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) raise(L, 1, "sweep: cannot write " + path + ": " + ec.message());
}

bool file_exists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// The status field of DIR/summary.json ("" when there is none or it does not parse).
std::string summary_status(const std::string& dir) {
  const nlohmann::json summary = nlohmann::json::parse(read_text_file(dir + "/summary.json"), nullptr, false);
  if (!summary.is_object()) return "";
  const auto status = summary.find("status");
  return status != summary.end() && status->is_string() ? status->get<std::string>() : "";
}

bool finished(const std::string& dir) { return summary_status(dir) == "ok"; }

// "1-3,5,8-9"
std::string array_spec(const std::vector<int>& indices) {
  std::string s;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(indices[i]);
    if (j > i) s += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return s;
}

// ---------------------------------------------------------------- the scene

// Whether every set's scene can be checkpointed: its plugins are made (which
// is cheap; setting up is not) and asked, as the run itself will ask them.
bool checkpointable(const std::vector<ResolvedScene>& scenes, const Registry& registry, std::string* why) {
  for (const auto& rs : scenes) {
    std::vector<std::pair<const char*, std::shared_ptr<ParamSet>>> sets;
    if (rs.robot) sets.emplace_back(kind::kRobot, rs.robot);
    if (rs.gait) sets.emplace_back(kind::kGait, rs.gait);
    for (const auto& c : rs.contacts) sets.emplace_back(kind::kContact, c);
    for (const auto& s : rs.sensors) sets.emplace_back(kind::kSensor, s);
    for (const auto& [kind_name, set] : sets) {
      try {
        if (!registry.create(kind_name, *set)->supports_checkpoint()) {
          *why = std::string(kind_name) + " plugin '" + set->type_name + "' cannot be checkpointed";
          return false;
        }
      } catch (const std::exception& e) {
        *why = e.what();
        return false;
      }
    }
  }
  return true;
}

// Plugins that keep prepared state on disk declare a `cache_dir` parameter
// (the DEM's beds); a scene with one gets a preparation job.
bool keeps_cache(const ResolvedScene& rs) {
  auto has = [](const std::shared_ptr<ParamSet>& s) { return s && s->has("cache_dir"); };
  if (has(rs.robot) || has(rs.gait)) return true;
  for (const auto& c : rs.contacts)
    if (has(c)) return true;
  for (const auto& s : rs.sensors)
    if (has(s)) return true;
  return false;
}

// What a prepared bed can depend on: the contacts and the world but its
// duration (sweeps often vary the duration through a frequency). Sets that
// agree on it are prepared once; one prepared needlessly costs a cache load.
std::string preparation_key(const ResolvedScene& rs) {
  try {
    YAML::Node doc = YAML::Load(rs.resolved_yaml);
    YAML::Node world = YAML::Clone(doc["world"]);
    if (world.IsMap()) world.remove("duration_s");
    YAML::Emitter e;
    e << doc["contacts"] << world;
    return e.c_str();
  } catch (const std::exception&) {
    return rs.resolved_yaml;
  }
}

// ---------------------------------------------------------------- scripts

struct Layout {
  std::string root;       // absolute OUT
  std::string slurm_dir;  // OUT/slurm
  std::string cwd;        // where the jobs run (this process's folder)
  std::string exe;        // scincus, as the nodes see it (a shared install)
  std::string scene_name;
};

std::string resource_lines(const SlurmOptions& o) {
  std::string s = "#SBATCH --cpus-per-task=" + std::to_string(o.cores) + "\n";
  if (o.ntasks > 1) s += "#SBATCH --ntasks=" + std::to_string(o.ntasks) + "\n";
  if (o.nodes > 0) s += "#SBATCH --nodes=" + std::to_string(o.nodes) + "\n";
  if (!o.memory.empty()) s += "#SBATCH --mem=" + o.memory + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  for (const auto& a : o.sbatch_args) s += "#SBATCH " + a + "\n";
  return s;
}

std::string sweep_script(const Layout& lay, const SlurmOptions& o, const std::vector<int>& indices, int runs,
                         bool use_checkpoint_every) {
  std::string array = array_spec(indices);
  if (o.max_running > 0) array += "%" + std::to_string(o.max_running);
  std::string checkpoint_opt;
  if (use_checkpoint_every) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " --checkpoint-every %.17g", o.checkpoint_every_s);
    checkpoint_opt = buf;
  }
  const std::string threads = " --threads " + std::to_string(o.threads);
  // A run over several MPI processes is one srun job step of the task.
  const std::string launch =
      o.ntasks > 1 ? "srun --mpi=" + o.mpi + " --ntasks=" + std::to_string(o.ntasks) + " " : std::string();
  std::string s;
  s += "#!/bin/bash\n";
  s += "# Scincus sweep of scene '" + lay.scene_name + "': " + std::to_string(runs) +
       " runs, array task K runs run_K/ (written by scincus.sweep, backend slurm).\n";
  s += "# Calling the sweep again resubmits only the runs without a summary saying \"ok\".\n";
  s += "#SBATCH --job-name=" + o.job_name + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += resource_lines(o);
  s += "#SBATCH --chdir=" + lay.cwd + "\n";
  s += "#SBATCH --output=" + lay.slurm_dir + "/task_%a.out\n";
  s += "#SBATCH --open-mode=append\n";
  s += "set -u\n";
  s += "scincus=" + shell_quote(lay.exe) + "\n";
  s += "run=$(printf '%s/run_%03d' " + shell_quote(lay.root) + " \"$SLURM_ARRAY_TASK_ID\")\n";
  s += "echo \"task $SLURM_ARRAY_TASK_ID (job $SLURM_JOB_ID) on $(hostname) at $(date '+%F %T'): $run\"\n";
  s += "# DIR/status is the run's summary status alone (ok, failed, interrupted, running).\n";
  s += "if [ \"$(cat \"$run/status\" 2>/dev/null)\" = ok ]; then echo 'finished earlier'; exit 0; fi\n";
  s += "rm -f \"$run/exit_code\"\n";
  s += "# Slurm's SIGTERM (time limit, scancel) reaches scincus, which writes a final\n";
  s += "# checkpoint where the scene allows one and exits 3; this shell waits for it.\n";
  s += "trap 'echo \"SIGTERM from Slurm\"' TERM\n";
  s += "code=\n";
  s += "if [ -f \"$run/checkpoint.bin\" ]; then\n";
  s += "  echo \"resuming from $run/checkpoint.bin\" | tee -a \"$run/stderr.log\"\n";
  s += "  " + launch + "\"$scincus\" run --resume \"$run\" --quiet" + threads + checkpoint_opt +
       " >>\"$run/stdout.log\" 2>>\"$run/stderr.log\"\n";
  s += "  code=$?\n";
  s += "  # An unreadable checkpoint (exit 2): the run starts again.\n";
  s += "  if [ \"$code\" -eq 2 ]; then echo 'checkpoint refused: running from the start'; code=; fi\n";
  s += "fi\n";
  s += "if [ -z \"$code\" ]; then\n";
  s += "  rm -f \"$run/checkpoint.bin\"\n";
  s += "  mapfile -t args < \"$run/run.args\"\n";
  s += "  " + launch + "\"$scincus\" run \"${args[@]}\" --out \"$run\" --quiet" + threads + checkpoint_opt +
       " >\"$run/stdout.log\" 2>\"$run/stderr.log\"\n";
  s += "  code=$?\n";
  s += "fi\n";
  s += "echo \"$code\" > \"$run/exit_code\"\n";
  s += "echo \"exit code $code\"\n";
  s += "exit \"$code\"\n";
  return s;
}

std::string prepare_script(const Layout& lay, const SlurmOptions& o, const std::vector<int>& indices) {
  std::string runs;
  for (int i : indices) runs += " " + fs::path(sweep_run_dir(lay.root, i)).filename().string();
  std::string s;
  s += "#!/bin/bash\n";
  s += "# Scincus sweep of scene '" + lay.scene_name + "': what its runs share, prepared once before the\n";
  s += "# array (the DEM's beds, cached under $SCINCUS_CACHE_DIR/beds): each distinct bed's scene\n";
  s += "# is set up and stopped before its first step (written by scincus.sweep, backend slurm).\n";
  s += "#SBATCH --job-name=" + o.job_name + "-prepare\n";
  s += resource_lines(o);
  s += "#SBATCH --chdir=" + lay.cwd + "\n";
  s += "#SBATCH --output=" + lay.slurm_dir + "/prepare.out\n";
  s += "#SBATCH --open-mode=append\n";
  s += "set -u\n";
  s += "scincus=" + shell_quote(lay.exe) + "\n";
  s += "sweep=" + shell_quote(lay.root) + "\n";
  s += "status=0\n";
  s += "for run in" + runs + "; do\n";
  s += "  out=\"$sweep/slurm/prepare/$run\"\n";
  s += "  mapfile -t args < \"$sweep/$run/run.args\"\n";
  s += "  echo \"preparing for $run\"\n";
  // Not --quiet: the job's log is where the bed preparation's progress shows.
  s += "  \"$scincus\" run \"${args[@]}\" --out \"$out\" --threads " + std::to_string(o.threads) +
       " --stop-at 1e-9\n";
  s += "  code=$?\n";
  s += "  rm -f \"$out/checkpoint.bin\"\n";
  s += "  # Exit 3 with status \"interrupted\" is the stop asked for.\n";
  s += "  if [ \"$code\" -ne 0 ] && [ \"$(cat \"$out/status\" 2>/dev/null)\" != interrupted ]; then\n";
  s += "    echo \"preparation for $run failed (exit code $code)\"; status=1\n";
  s += "  fi\n";
  s += "done\n";
  s += "exit \"$status\"\n";
  return s;
}

// ---------------------------------------------------------------- Slurm

std::string submit(lua_State* L, const SlurmTools& tools, const std::vector<std::string>& extra,
                   const std::string& script) {
  std::vector<std::string> argv = {tools.sbatch, "--parsable"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.push_back(script);
  ProgramResult r = run_program(argv);
  // --parsable prints "JOBID" or "JOBID;CLUSTER".
  std::string out = trimmed(r.out);
  std::smatch m;
  static const std::regex id_re("(^|\\n)([0-9]+)(;[^\\n]*)?$");
  if (r.exit_code != 0 || !std::regex_search(out, m, id_re))
    raise(L, 2, "sweep: sbatch refused " + script + " (check the options cores, memory, time, partition, "
                "sbatch_args): " + trimmed(r.err + "\n" + r.out));
  return m[2].str();
}

struct QueueEntry {
  int task = 0;  // array index (0: not an array task)
  std::string state, reason;
};

// The job's entries that Slurm still holds in `states` (squeue's default:
// the pending and running ones). `ok` false: squeue failed for another
// reason than a job it no longer knows.
std::vector<QueueEntry> queue_entries(const SlurmTools& tools, const std::string& job, bool all_states, bool* ok,
                                      std::string* error) {
  std::vector<std::string> argv = {tools.squeue, "-h", "-r", "-j", job, "-o", "%i|%T|%r"};
  if (all_states) argv.insert(argv.begin() + 1, {"-t", "all"});
  ProgramResult r = run_program(argv);
  std::vector<QueueEntry> entries;
  *ok = true;
  if (r.exit_code != 0) {
    // A job purged from the controller's memory (MinJobAge) is finished.
    if (r.err.find("Invalid job id") == std::string::npos) {
      *ok = false;
      if (error) *error = trimmed(r.err + r.out);
    }
    return entries;
  }
  std::stringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::stringstream fields(line);
    std::string id, state, reason;
    std::getline(fields, id, '|');
    std::getline(fields, state, '|');
    std::getline(fields, reason);
    if (id.empty()) continue;
    QueueEntry e;
    auto us = id.find('_');
    if (us != std::string::npos) e.task = std::atoi(id.c_str() + us + 1);
    e.state = trimmed(state);
    e.reason = trimmed(reason);
    entries.push_back(e);
  }
  return entries;
}

// Final Slurm states of the array's tasks, where Slurm still remembers them.
std::map<int, std::string> final_states(const SlurmTools& tools, const std::string& job) {
  std::map<int, std::string> states;
  bool ok = false;
  for (const auto& e : queue_entries(tools, job, true, &ok, nullptr))
    if (e.task) states[e.task] = e.state;
  if (states.empty() && !tools.sacct.empty()) {
    ProgramResult r = run_program({tools.sacct, "-n", "-P", "-X", "-j", job, "-o", "JobID,State"});
    std::stringstream lines(r.exit_code == 0 ? r.out : "");
    std::string line;
    while (std::getline(lines, line)) {
      auto us = line.find('_'), bar = line.find('|');
      if (us == std::string::npos || bar == std::string::npos || bar < us) continue;
      std::string state = trimmed(line.substr(bar + 1));
      states[std::atoi(line.c_str() + us + 1)] = state.substr(0, state.find(' '));  // "CANCELLED by 0"
    }
  }
  return states;
}

// OUT/slurm/job: the ids last submitted and the runs they hold.
struct JobRecord {
  std::string array, prepare;
  std::vector<int> tasks;
};

// "1-3,5" -> {1, 2, 3, 5}
std::vector<int> parse_array_spec(const std::string& spec) {
  std::vector<int> out;
  std::stringstream parts(spec);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const int first = std::atoi(part.c_str());
    const auto dash = part.find('-');
    const int last = dash == std::string::npos ? first : std::atoi(part.c_str() + dash + 1);
    for (int i = first; i >= 1 && i <= last && out.size() < 1000000; ++i) out.push_back(i);
  }
  return out;
}

JobRecord read_job_record(const std::string& path) {
  JobRecord r;
  std::ifstream in(path);
  std::string key, value;
  while (in >> key >> value) {
    if (key == "array") r.array = value;
    if (key == "prepare") r.prepare = value;
    if (key == "tasks") r.tasks = parse_array_spec(value);
  }
  return r;
}

std::string job_record_text(const JobRecord& r) {
  return "array " + r.array + "\n" + (r.prepare.empty() ? "" : "prepare " + r.prepare + "\n") + "tasks " +
         array_spec(r.tasks) + "\n";
}

// ---------------------------------------------------------------- waiting

bool is_running_state(const std::string& s) {
  return s == "RUNNING" || s == "COMPLETING" || s == "CONFIGURING" || s == "STAGE_OUT";
}

void sleep_checking_wall(lua_State* L, double seconds, const std::string& job) {
  Context& ctx = context(L);
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < until) {
    if (ctx.has_deadline && Clock::now() > ctx.deadline) {
      log_message(LogLevel::Warning, "sweep",
                  "stopped waiting; Slurm job " + job + " goes on (call the sweep again to gather it)");
      raise_wall_limit(L);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// Waits until Slurm holds nothing pending or running of the job, showing
// progress; raises when the preparation failed (the array then never starts).
void wait_for(lua_State* L, const SlurmTools& tools, const JobRecord& job, const std::vector<int>& submitted,
              const Layout& lay, const SlurmOptions& o, bool quiet) {
  // In a log a line for each change of the counts; on a terminal one line in place.
  const bool tty = stderr_is_terminal();
  std::unique_ptr<ProgressLine> progress;
  if (!quiet) progress = std::make_unique<ProgressLine>("sweep");
  const auto start = Clock::now();
  std::string last_line;
  int squeue_failures = 0;
  while (true) {
    bool ok_array = true, ok_prepare = true;
    std::string error;
    std::vector<QueueEntry> tasks = queue_entries(tools, job.array, false, &ok_array, &error);
    std::vector<QueueEntry> prep;
    if (!job.prepare.empty()) prep = queue_entries(tools, job.prepare, false, &ok_prepare, &error);
    if (!ok_array || !ok_prepare) {
      // A controller briefly unreachable (a restart, a failover) is not the end of the jobs.
      if (++squeue_failures * o.poll_s > 600)
        raise(L, 1, "sweep: squeue has failed for 10 minutes (Slurm job " + job.array + " goes on): " + error);
      sleep_checking_wall(L, o.poll_s, job.array);
      continue;
    }
    squeue_failures = 0;
    int running = 0, pending = 0;
    bool never = false;
    for (const auto& e : tasks) {
      if (is_running_state(e.state)) ++running;
      else ++pending;
      never = never || e.reason == "DependencyNeverSatisfied";
    }
    if (never && prep.empty()) {
      run_program({tools.scancel, job.array});
      progress.reset();
      raise(L, 2, "sweep: the preparation job " + job.prepare + " failed, so the runs were cancelled; its log " +
                      lay.slurm_dir + "/prepare.out ends:\n" + tail_of(lay.slurm_dir + "/prepare.out"));
    }
    const int done = static_cast<int>(submitted.size()) - running - pending;
    int failed = 0;
    std::set<int> active;
    for (const auto& e : tasks) active.insert(e.task);
    for (int i : submitted)
      if (!active.count(i) && !finished(sweep_run_dir(lay.root, i))) ++failed;
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof line, "Slurm job %s: %s%d/%zu done, %d failed, %d running, %d pending",
                    job.array.c_str(), prep.empty() ? "" : "preparing, ", done, submitted.size(), failed, running,
                    pending);
      char elapsed[48];
      std::snprintf(elapsed, sizeof elapsed, ", %.0f s elapsed",
                    std::chrono::duration<double>(Clock::now() - start).count());
      if (!tty && line != last_line) log_message(LogLevel::Info, "sweep", std::string(line) + elapsed);
      else progress->update([&] { return std::string(line) + elapsed; });
      last_line = line;
    }
    if (tasks.empty() && prep.empty()) break;
    sleep_checking_wall(L, o.poll_s, job.array);
  }
}

// ---------------------------------------------------------------- results

struct Outcome {
  std::string status;  // ok, interrupted, failed, error
  int exit_code = -1;  // -1: the task left none
  std::string error;
};

Outcome outcome_of(const std::string& dir, int index, const Layout& lay, const std::map<int, std::string>& states) {
  Outcome o;
  const std::string code_text = trimmed(read_text_file(dir + "/exit_code"));
  if (!code_text.empty()) o.exit_code = std::atoi(code_text.c_str());
  const std::string status = summary_status(dir);
  if (status == "ok") {
    o.status = "ok";
    o.exit_code = 0;
    return o;
  }
  const std::string log = lay.slurm_dir + "/task_" + std::to_string(index) + ".out";
  auto state = states.find(index);
  const std::string slurm_state = state == states.end() ? "" : " (Slurm state " + state->second + ")";
  if (o.exit_code < 0) {
    o.status = "error";
    o.error = "the task left no exit code" + slurm_state +
              ": Slurm ended it or it never ran (time limit, scancel, memory, a lost node); call the sweep "
              "again to resume or rerun it";
    const std::string err = tail_of(dir + "/stderr.log", 1000);
    if (!err.empty()) o.error += "\nits stderr.log ends:\n" + err;
    const std::string slurm_log = tail_of(log, 1000);
    if (!slurm_log.empty()) o.error += "\n" + log + " ends:\n" + slurm_log;
    return o;
  }
  o.status = o.exit_code == 3 ? (status == "interrupted" ? "interrupted" : "failed") : "error";
  o.error = tail_of(dir + "/stderr.log");
  if (o.error.empty()) o.error = "exit code " + std::to_string(o.exit_code);
  o.error += "\n(Slurm log " + log + slurm_state + ")";
  return o;
}

// The rows of a local sweep: params, status, exit_code, error, summary, series, out.
void push_results(lua_State* L, const SweepPlan& plan, const Layout& lay, const std::map<int, std::string>& states) {
  const int n = static_cast<int>(plan.sets.size());
  lua_createtable(L, n, 0);
  const int results = lua_gettop(L);
  std::vector<Outcome> outcomes;
  for (int i = 1; i <= n; ++i) {
    const std::string dir = sweep_run_dir(lay.root, i);
    Outcome oc = outcome_of(dir, i, lay, states);
    lua_createtable(L, 0, 7);
    const int r = lua_gettop(L);
    lua_geti(L, plan.sets_index, i);
    lua_setfield(L, r, "params");
    lua_pushstring(L, oc.status.c_str());
    lua_setfield(L, r, "status");
    lua_pushinteger(L, oc.exit_code);
    lua_setfield(L, r, "exit_code");
    if (!oc.error.empty()) {
      lua_pushlstring(L, oc.error.data(), oc.error.size());
      lua_setfield(L, r, "error");
    }
    push_summary_file(L, dir);
    lua_setfield(L, r, "summary");
    if (plan.series) {
      push_series_dir(L, dir);
      lua_setfield(L, r, "series");
    }
    std::string rel = plan.out + "/" + fs::path(dir).filename().string();
    lua_pushlstring(L, rel.data(), rel.size());
    lua_setfield(L, r, "out");
    lua_seti(L, results, i);
    outcomes.push_back(std::move(oc));
  }
  if (!plan.check) return;
  std::string failures;
  int count = 0;
  bool bad_input = false;
  for (int i = 1; i <= n; ++i) {
    const Outcome& oc = outcomes[static_cast<size_t>(i - 1)];
    if (oc.status == "ok") continue;
    ++count;
    bad_input = bad_input || oc.exit_code == 2;
    if (count <= 3)
      failures += "\n  run #" + std::to_string(i) + " (" + describe_set(plan.sets[static_cast<size_t>(i - 1)]) +
                  "): " + oc.status + ": " + oc.error;
  }
  if (count)
    raise(L, bad_input ? 2 : 3,
          "sweep: " + std::to_string(count) + " of " + std::to_string(n) +
              " runs did not finish (call the sweep again to resume or rerun them; check = false returns their "
              "results):" + failures);
}

}  // namespace

// ---------------------------------------------------------------- the backend

void sweep_on_slurm(lua_State* L, const SweepPlan& plan) {
  Context& ctx = context(L);
  const int n = static_cast<int>(plan.sets.size());
  const std::string scene_name = plan.resolved.empty() ? "sweep" : plan.resolved.front().name;
  if (ctx.sandbox) raise(L, 2, "sweep: backend 'slurm' is not available under --sandbox (it submits cluster jobs)");
  if (plan.out.empty())
    raise(L, 2, "sweep: backend 'slurm' needs option 'out': a folder on a filesystem the cluster's nodes share");
  const SlurmOptions o = parse_options(L, plan, scene_name);
  if (n == 0) {
    lua_newtable(L);
    return;
  }
  if (ctx.executable.empty()) raise(L, 1, "sweep: cannot find the scincus executable");
  const SlurmTools tools = find_tools(L);

  Layout lay;
  make_dirs(L, plan.out);
  std::error_code ec;
  lay.root = fs::weakly_canonical(fs::absolute(checked_path(L, plan.out, Access::Write)), ec).string();
  lay.slurm_dir = lay.root + "/slurm";
  lay.cwd = fs::current_path(ec).string();
  lay.exe = ctx.executable;
  lay.scene_name = scene_name;
  // sbatch reads #SBATCH lines word by word.
  for (const std::string* folder : {&lay.root, &lay.cwd})
    if (folder->find_first_of(" \t\n\r\"'") != std::string::npos)
      raise(L, 2, "sweep: backend 'slurm' needs folders without spaces or quotes (they go into #SBATCH lines): '" +
                      *folder + "'");
  fs::create_directories(lay.slurm_dir, ec);
  if (ec) raise(L, 1, "sweep: cannot create " + lay.slurm_dir + ": " + ec.message());

  // Each run's arguments, one a line.
  const std::string scene_abs = fs::absolute(plan.scene_path, ec).string();
  std::vector<std::string> run_args(static_cast<size_t>(n));
  for (int i = 1; i <= n; ++i) {
    std::vector<std::string> args = {scene_abs};
    for (const auto& p : ctx.options.plugin_path) {
      args.push_back("--plugin-path");
      args.push_back(fs::absolute(p, ec).string());
    }
    for (const auto* list : {&plan.scene_assignments, &plan.sets[static_cast<size_t>(i - 1)]})
      for (const auto& a : *list) {
        args.push_back("--set");
        args.push_back(a);
      }
    std::string& text = run_args[static_cast<size_t>(i - 1)];
    for (const auto& a : args) {
      if (a.find_first_of("\n\r") != std::string::npos)
        raise(L, 2, "sweep: set #" + std::to_string(i) + ": backend 'slurm' takes no line breaks in values ('" +
                        a + "')");
      text += a + "\n";
    }
  }

  // A job of an earlier call still queued or running: wait for it (or report
  // it) rather than submit the same runs twice.
  const std::string record_path = lay.slurm_dir + "/job";
  JobRecord job = read_job_record(record_path);
  bool active = false;
  for (const std::string& id : {job.array, job.prepare}) {
    if (id.empty()) continue;
    bool ok = true;
    std::string error;
    if (!queue_entries(tools, id, false, &ok, &error).empty()) active = true;
    if (!ok) raise(L, 1, "sweep: squeue failed: " + error);
  }

  // A run directory holding other arguments (a changed sweep written to the
  // same folder) starts afresh, unless a task may be running in it.
  std::vector<int> unfinished;
  for (int i = 1; i <= n; ++i) {
    const std::string dir = sweep_run_dir(lay.root, i);
    const std::string& text = run_args[static_cast<size_t>(i - 1)];
    if (read_text_file(dir + "/run.args") != text) {
      if (active)
        raise(L, 2, "sweep: Slurm job " + job.array + " of an earlier call with other sets still runs in " +
                        plan.out + " (run #" + std::to_string(i) + " differs): wait for it, scancel it, or " +
                        "give another out");
      remove_tree(dir);
      fs::create_directories(dir, ec);
      if (ec) raise(L, 1, "sweep: cannot create " + dir + ": " + ec.message());
      write_file(L, dir + "/run.args", text);
    }
    if (!finished(dir)) unfinished.push_back(i);
  }
  std::vector<int> submitted;
  if (active) {
    if (!plan.quiet)
      log_format(LogLevel::Info, "sweep", "Slurm job %s of an earlier call is still queued or running: waiting for it",
                 job.array.c_str());
    submitted = job.tasks;
  } else if (!unfinished.empty()) {
    std::string why_not;
    const bool can_checkpoint = checkpointable(plan.resolved, ctx.registry, &why_not);
    if (o.checkpoint_every_s > 0 && !can_checkpoint)
      log_format(LogLevel::Warning, "sweep", "checkpoint_every ignored: %s (a stopped run starts again from the beginning)",
                 why_not.c_str());
    // One preparation per distinct bed, before the array.
    std::vector<int> to_prepare;
    bool prepare = o.prepare == "yes";
    if (o.prepare == "auto")
      for (int i : unfinished) prepare = prepare || keeps_cache(plan.resolved[static_cast<size_t>(i - 1)]);
    if (prepare) {
      std::set<std::string> seen;
      for (int i : unfinished)
        if (seen.insert(preparation_key(plan.resolved[static_cast<size_t>(i - 1)])).second) to_prepare.push_back(i);
    }
    job = JobRecord{};
    std::vector<std::string> array_extra;
    if (!to_prepare.empty()) {
      const std::string prep_path = lay.slurm_dir + "/prepare.sbatch";
      write_file(L, prep_path, prepare_script(lay, o, to_prepare));
      job.prepare = submit(L, tools, {}, prep_path);
      array_extra.push_back("--dependency=afterok:" + job.prepare);
    }
    // A resubmitted run must not pass for finished on an old exit code.
    for (int i : unfinished) fs::remove(sweep_run_dir(lay.root, i) + "/exit_code", ec);
    const std::string script_path = lay.slurm_dir + "/sweep.sbatch";
    write_file(L, script_path, sweep_script(lay, o, unfinished, n, o.checkpoint_every_s > 0 && can_checkpoint));
    job.array = submit(L, tools, array_extra, script_path);
    job.tasks = unfinished;
    write_file(L, record_path, job_record_text(job));
    submitted = unfinished;
    if (!plan.quiet)
      log_format(LogLevel::Info, "sweep", "%zu of %d runs submitted as Slurm job %s (array %s)%s; script %s",
                   unfinished.size(), n, job.array.c_str(), array_spec(unfinished).c_str(),
                   job.prepare.empty() ? "" : (", after preparation job " + job.prepare).c_str(),
                   script_path.c_str());
  } else if (!plan.quiet) {
    log_format(LogLevel::Info, "sweep", "all %d runs finished earlier (%s): nothing to submit", n, plan.out.c_str());
  }

  if (!o.wait) {
    lua_createtable(L, 0, 6);
    if (!submitted.empty()) {
      lua_pushstring(L, job.array.c_str());
      lua_setfield(L, -2, "job_id");
      if (!job.prepare.empty()) {
        lua_pushstring(L, job.prepare.c_str());
        lua_setfield(L, -2, "prepare_job_id");
      }
    }
    lua_createtable(L, static_cast<int>(submitted.size()), 0);
    for (size_t k = 0; k < submitted.size(); ++k) {
      lua_pushinteger(L, submitted[k]);
      lua_seti(L, -2, static_cast<lua_Integer>(k + 1));
    }
    lua_setfield(L, -2, "submitted");
    lua_pushinteger(L, n);
    lua_setfield(L, -2, "runs");
    lua_pushstring(L, plan.out.c_str());
    lua_setfield(L, -2, "out");
    lua_pushstring(L, (lay.slurm_dir + "/sweep.sbatch").c_str());
    lua_setfield(L, -2, "script");
    return;
  }

  std::map<int, std::string> states;
  if (!submitted.empty()) {
    wait_for(L, tools, job, submitted, lay, o, plan.quiet);
    states = final_states(tools, job.array);
    // A task that ran its script to the end has written its exit code; on a
    // network filesystem this host may see the file a little later.
    const auto grace_end = Clock::now() + std::chrono::seconds(15);
    for (int i : submitted) {
      const std::string dir = sweep_run_dir(lay.root, i);
      auto st = states.find(i);
      const bool ran_to_end = st == states.end() || st->second == "COMPLETED" || st->second == "FAILED";
      while (ran_to_end && !file_exists(dir + "/exit_code") && !finished(dir) && Clock::now() < grace_end)
        sleep_checking_wall(L, 0.5, job.array);
    }
  }
  push_results(L, plan, lay, states);
}

}  // namespace lua
}  // namespace scincus
