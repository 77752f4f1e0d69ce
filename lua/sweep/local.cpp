// scincus.sweep: a scene run once per set of assignments, as child processes
// (`jobs` at a time, each in OUT/run_NNN) or in this process, and
// scincus.cores. The Slurm backend is slurm.cpp.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "scincus/log.h"
#include "scene_object.h"
#include "sweep.h"

extern char** environ;

namespace fs = std::filesystem;

namespace scincus {
namespace lua {
namespace {

// ---------------------------------------------------------------- sweep

struct Child {
  int index = 0;
  pid_t pid = -1;
  std::string dir;
  int exit_code = -1;
  std::string status;
  std::string error;
};

int cores() {
  unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

pid_t spawn_run(lua_State* L, const std::vector<std::string>& argv, const std::string& dir) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  std::string out = dir + "/stdout.log", err = dir + "/stderr.log";
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  // spawnp: `mpirun` (ntasks > 1) is found on PATH; the scincus path is absolute
  int rc = posix_spawnp(&pid, argv[0].c_str(), &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) raise(L, 1, "sweep: cannot start " + argv[0] + ": " + std::strerror(rc));
  register_child(pid);
  return pid;
}

// Simulated time a running child has reached: the first column of the last
// complete row of its series files (series are flushed row by row).
double child_sim_time(const std::string& dir) {
  std::error_code ec;
  fs::path sdir = fs::path(dir) / "series";
  double latest = 0.0;
  if (!fs::is_directory(sdir, ec)) return latest;
  for (const auto& entry : fs::directory_iterator(sdir, ec)) {
    if (entry.path().extension() != ".csv") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    in.seekg(0, std::ios::end);
    std::streamoff size = in.tellg();
    if (size <= 0) continue;
    std::streamoff from = std::max<std::streamoff>(0, size - 512);
    in.seekg(from);
    std::string tail(static_cast<size_t>(size - from), '\0');
    in.read(&tail[0], static_cast<std::streamsize>(tail.size()));
    size_t end = tail.rfind('\n');
    if (end == std::string::npos || end == 0) continue;
    size_t start = tail.rfind('\n', end - 1);
    std::string line = tail.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1));
    char* stop = nullptr;
    double t = std::strtod(line.c_str(), &stop);
    if (stop != line.c_str() && t > latest) latest = t;
  }
  return latest;
}

// Runs done, the running ones' progress, ETA: in place on a terminal, a
// heartbeat line in a log (scincus/log.h).
std::string progress_text(int done, int total, const std::vector<double>& running_fraction, int failed,
                          double elapsed) {
  double work = done;
  std::string running;
  for (double f : running_fraction) {
    work += f;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%s%.0f%%", running.empty() ? "" : " ", 100.0 * f);
    running += buf;
  }
  char line[256];
  std::snprintf(line, sizeof line, "%d/%d done, %d failed", done, total, failed);
  std::string text = line;
  if (!running.empty()) text += ", running [" + running + "]";
  std::snprintf(line, sizeof line, ", %.0f s elapsed", elapsed);
  text += line;
  if (work > 0.02 && done < total) {
    std::snprintf(line, sizeof line, ", ETA %.0f s", elapsed / work * (total - work));
    text += line;
  }
  return text;
}

// scincus.sweep(scene, sets, {jobs=, out=, threads=, check=, series=, quiet=, in_process=,
//                              backend=, and the Slurm backend's options})
int l_sweep(lua_State* L) {
  Context& ctx = context(L);
  SceneBox& box = check_scene(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  check_options(L, 3, {"jobs", "out", "threads", "check", "series", "quiet", "in_process", "backend", "cores",
                       "memory", "time", "partition", "sbatch_args", "wait", "poll_s", "checkpoint_every",
                       "prepare", "job_name", "ntasks", "nodes", "mpi"},
                "sweep");
  const std::string backend = opt_string(L, 3, "backend", "local");
  if (backend != "local" && backend != "slurm")
    raise(L, 2, "sweep: option 'backend': unknown backend '" + backend + "' (known: local, slurm)");
  if (backend == "local" && lua_istable(L, 3))
    for (const auto& name : kSlurmOnlyOptions) {
      const bool given = lua_getfield(L, 3, name.c_str()) != LUA_TNIL;
      lua_pop(L, 1);
      if (given) raise(L, 2, "sweep: option '" + name + "' is for backend = \"slurm\"");
    }
  int jobs = static_cast<int>(opt_int(L, 3, "jobs", cores()));
  if (jobs < 1) raise(L, 2, "sweep: jobs must be at least 1");
  std::string out = opt_string(L, 3, "out", "");
  int threads = static_cast<int>(opt_int(L, 3, "threads", 0));
  // ntasks: each run over this many MPI processes (`mpirun -np N`), for a bed
  // spread over them (contact/lammps_bed); the Slurm backend reads it itself
  const int ntasks = backend == "local" ? opt_ntasks(L, 3) : 1;
  bool check = opt_bool(L, 3, "check", true);
  bool want_series = opt_bool(L, 3, "series", true);
  bool quiet = opt_bool(L, 3, "quiet", ctx.options.quiet);
  bool in_process = opt_bool(L, 3, "in_process", false);
  bool jobs_given = lua_istable(L, 3) && lua_getfield(L, 3, "jobs") != LUA_TNIL;
  if (lua_istable(L, 3)) lua_pop(L, 1);
  bool lua_plugin = false;
  SweepPlan plan;

  // Every set is checked before anything runs.
  const lua_Integer len = luaL_len(L, 2);  // may come from a __len metamethod
  if (len < 0 || len > 1000000) raise(L, 2, "sweep: the list of sets has " + std::to_string(len) + " entries");
  int n = static_cast<int>(len);
  std::vector<std::vector<std::string>> sets(static_cast<size_t>(n));
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<double> durations;
  scenes.reserve(static_cast<size_t>(n));
  for (int i = 1; i <= n; ++i) {
    lua_geti(L, 2, i);
    if (!lua_istable(L, -1)) raise(L, 2, "sweep: set #" + std::to_string(i) + " is not a table");
    sets[i - 1] = assignments_from(L, lua_gettop(L));
    lua_pop(L, 1);
    std::unique_ptr<Scene> s;
    ResolvedScene rs = guarded(L, "sweep set #" + std::to_string(i) + " (" + describe_set(sets[i - 1]) + "): ",
                               [&] {
                                 s = build_scene(box, sets[i - 1]);
                                 return resolve_scene(*s, ctx.registry);
                               });
    check_sandbox_paths(L, rs, "sweep set #" + std::to_string(i) + ": ");
    if (uses_lua_plugin(ctx, plugin_kinds_names(rs))) lua_plugin = in_process = true;
    scenes.push_back(std::move(s));
    durations.push_back(rs.world.has("duration_s") ? rs.world.real("duration_s") : 0.0);
    if (backend == "slurm") plan.resolved.push_back(std::move(rs));
  }

  if (backend == "slurm") {
    // Cluster nodes run `scincus run`: a plugin living in this script's Lua
    // state cannot go there.
    if (lua_plugin) raise(L, 2, "sweep: backend 'slurm': the scene uses a plugin written in Lua, which runs only in this process");
    if (in_process) raise(L, 2, "sweep: option 'in_process' does not go with backend = \"slurm\"");
    plan.scene_path = box.path;
    plan.scene_assignments = box.assignments;
    plan.sets = sets;
    plan.sets_index = 2;
    plan.options_index = lua_istable(L, 3) ? 3 : 0;
    plan.out = out;
    plan.threads = threads;
    plan.jobs_given = jobs_given;
    plan.jobs = jobs;
    plan.check = check;
    plan.series = want_series;
    plan.quiet = quiet;
    sweep_on_slurm(L, plan);
    return 1;
  }

  std::string root;
  bool temp = out.empty();
  if (temp) {
    root = make_temp_dir(L, "sweep");
  } else {
    make_dirs(L, out);
    root = checked_path(L, out, Access::Write);
  }
  auto run_dir = [&](int i) { return sweep_run_dir(root, i); };

  lua_createtable(L, n, 0);
  int results = lua_gettop(L);

  if (in_process && ntasks > 1)
    raise(L, 2, lua_plugin ? "sweep: option 'ntasks': the scene uses a plugin written in Lua, which runs only in this "
                             "process, not under mpirun"
                           : "sweep: option 'ntasks' does not go with in_process = true");
  if (in_process) {
    // Lua plugins live in this script's Lua state: one run after another, here.
    if (lua_plugin && jobs_given && jobs > 1 && !quiet)
      log_format(LogLevel::Info, "sweep",
                 "the scene uses a plugin written in Lua: its %d runs go one after another in this process "
                 "(jobs = %d ignored)", n, jobs);
    for (int i = 1; i <= n; ++i) {
      RunRequest req;
      std::string d = run_dir(i);
      remove_tree(d);
      req.out = d;
      req.quiet = quiet;
      req.threads = threads;
      req.check = false;
      req.series = want_series;
      lua_geti(L, 2, i);
      int p = lua_gettop(L);
      run_in_process(L, *scenes[static_cast<size_t>(i - 1)], req, p);
      if (temp) {
        lua_pushnil(L);
        lua_setfield(L, -2, "out");
      } else {
        std::string rel = out + "/" + fs::path(d).filename().string();
        lua_pushstring(L, rel.c_str());
        lua_setfield(L, -2, "out");
      }
      lua_seti(L, results, i);
      lua_pop(L, 1);
    }
  } else {
    if (ctx.executable.empty()) raise(L, 1, "sweep: cannot find the scincus executable");
    int per_child = threads > 0 ? threads : std::max(1, cores() / (std::min(jobs, std::max(n, 1)) * ntasks));
    std::vector<Child> children(static_cast<size_t>(n));
    std::vector<size_t> running;
    int next = 0, done = 0, failed = 0;
    std::unique_ptr<ProgressLine> progress;
    if (!quiet) progress = std::make_unique<ProgressLine>("sweep");
    auto start = Clock::now();
    while (done < n) {
      while (static_cast<int>(running.size()) < jobs && next < n) {
        Child& c = children[static_cast<size_t>(next)];
        c.index = next + 1;
        c.dir = run_dir(c.index);
        remove_tree(c.dir);
        std::error_code ec;
        fs::create_directories(c.dir, ec);
        std::vector<std::string> argv;
        if (ntasks > 1) argv = {"mpirun", "-np", std::to_string(ntasks)};
        argv.insert(argv.end(), {ctx.executable, "run", box.path});
        for (const auto& p : ctx.options.plugin_path) {
          argv.push_back("--plugin-path");
          argv.push_back(p);
        }
        for (const auto& a : box.assignments) {
          argv.push_back("--set");
          argv.push_back(a);
        }
        for (const auto& a : sets[static_cast<size_t>(next)]) {
          argv.push_back("--set");
          argv.push_back(a);
        }
        argv.insert(argv.end(), {"--out", c.dir, "--quiet", "--threads", std::to_string(per_child)});
        c.pid = spawn_run(L, argv, c.dir);
        running.push_back(static_cast<size_t>(next));
        ++next;
      }
      bool any = false;
      for (size_t k = 0; k < running.size();) {
        Child& c = children[running[k]];
        int st = 0;
        pid_t r = waitpid(c.pid, &st, WNOHANG);
        if (r == c.pid) {
          unregister_child(c.pid);
          c.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
          c.status = c.exit_code == 0 ? "ok" : c.exit_code == 3 ? "failed" : "error";
          if (c.exit_code != 0) {
            c.error = tail_of(c.dir + "/stderr.log");
            if (c.error.empty()) c.error = "exit code " + std::to_string(c.exit_code);
            ++failed;
          }
          ++done;
          any = true;
          running.erase(running.begin() + static_cast<long>(k));
        } else {
          ++k;
        }
      }
      if (ctx.has_deadline && Clock::now() > ctx.deadline) {
        for (size_t k : running) {
          ::kill(children[k].pid, SIGKILL);
          int st = 0;
          waitpid(children[k].pid, &st, 0);
          unregister_child(children[k].pid);
        }
        progress.reset();
        if (temp) remove_tree(root);
        raise_wall_limit(L);
      }
      if (progress) {
        progress->update(
            [&] {
              std::vector<double> fractions;
              for (size_t k : running) {
                double d = durations[k];
                fractions.push_back(d > 0 ? std::min(1.0, child_sim_time(children[k].dir) / d) : 0.0);
              }
              return progress_text(done, n, fractions, failed,
                                   std::chrono::duration<double>(Clock::now() - start).count());
            },
            any && done == n);
      }
      if (!any && done < n) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    progress.reset();
    for (int i = 1; i <= n; ++i) {
      const Child& c = children[static_cast<size_t>(i - 1)];
      lua_createtable(L, 0, 7);
      int r = lua_gettop(L);
      lua_geti(L, 2, i);
      lua_setfield(L, r, "params");
      lua_pushstring(L, c.status.c_str());
      lua_setfield(L, r, "status");
      lua_pushinteger(L, c.exit_code);
      lua_setfield(L, r, "exit_code");
      if (!c.error.empty()) {
        lua_pushstring(L, c.error.c_str());
        lua_setfield(L, r, "error");
      }
      push_summary_file(L, c.dir);
      lua_setfield(L, r, "summary");
      if (want_series) {
        push_series_dir(L, c.dir);
        lua_setfield(L, r, "series");
      }
      if (!temp) {
        std::string rel = out + "/" + fs::path(c.dir).filename().string();
        lua_pushstring(L, rel.c_str());
        lua_setfield(L, r, "out");
      }
      lua_seti(L, results, i);
    }
  }
  if (temp) remove_tree(root);

  if (check) {
    std::string failures;
    int count = 0;
    bool bad_input = false;
    for (int i = 1; i <= n; ++i) {
      lua_geti(L, results, i);
      lua_getfield(L, -1, "exit_code");
      int code = static_cast<int>(lua_tointeger(L, -1));
      lua_getfield(L, -2, "error");
      std::string err = lua_isstring(L, -1) ? lua_tostring(L, -1) : "";
      lua_pop(L, 3);
      if (code == 0) continue;
      ++count;
      if (code != 3) bad_input = true;
      if (count <= 3)
        failures += "\n  run #" + std::to_string(i) + " (" + describe_set(sets[static_cast<size_t>(i - 1)]) +
                    "): " + err;
    }
    if (count)
      raise(L, bad_input ? 2 : 3,
            "sweep: " + std::to_string(count) + " of " + std::to_string(n) +
                " runs failed (pass check = false to get their results):" + failures);
  }
  lua_pushvalue(L, results);
  return 1;
}

int l_cores(lua_State* L) {
  lua_pushinteger(L, cores());
  return 1;
}


}  // namespace

void open_sweep_api(lua_State* L, int m) {
  static const luaL_Reg functions[] = {{"sweep", l_sweep}, {"cores", l_cores}, {nullptr, nullptr}};
  lua_pushvalue(L, m);
  luaL_setfuncs(L, functions, 0);
  lua_pop(L, 1);
}

}  // namespace lua
}  // namespace scincus
