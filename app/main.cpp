// The `scincus` command: run, check, plugins, script, export. The command
// line is CLI11's: `--help` on every subcommand, typed options that refuse
// "abc" for a number, and an unknown option or a stray word is an error.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "export.h"
#include "plugins_reference.h"
#include "scincus/error.h"
#include "scincus/log.h"
#include "scincus/lua/script.h"
#include "scincus/registry.h"
#include "scincus/scene.h"
#include "scincus/version.h"

namespace {

void on_signal(int sig) {
  // The first signal asks the run to stop cleanly (outputs flushed); a
  // second one exits at once.
  if (scincus::stop_requests() > 0) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
  scincus::request_stop();
}

struct SceneArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;
  int threads = 0;
  double checkpoint_every_s = 0.0;
  double stop_at_s = 0.0;
  std::string resume_dir;
};

// Under mpirun (or srun) every process runs this program. The process
// count and this one's rank, from the launcher's environment (Open MPI,
// MPICH/PMI, Slurm); {0, 1} when not launched so.
struct MpiLaunch {
  int rank = 0, size = 1;
};

MpiLaunch mpi_launch_from_environment() {
  const char* pairs[][2] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                            {"PMI_RANK", "PMI_SIZE"},
                            {"SLURM_PROCID", "SLURM_STEP_NUM_TASKS"}};
  for (const auto& p : pairs) {
    const char* r = std::getenv(p[0]);
    const char* n = std::getenv(p[1]);
    if (r && n) return {std::atoi(r), std::max(1, std::atoi(n))};
  }
  return {};
}

// A scene runs over several processes only through a plugin that divides
// its work among them (PluginInfo::multi_process); otherwise each process
// would run the whole scene again.
void check_mpi_launch(const scincus::ResolvedScene& scene, const scincus::Registry& registry, const MpiLaunch& mpi) {
  if (mpi.size <= 1) return;
  std::string names;
  for (const auto& c : scene.contacts) {
    const scincus::PluginInfo* info = registry.find(scincus::kind::kContact, c->type_name);
    if (info && info->multi_process) return;
    names += (names.empty() ? "" : ", ") + c->type_name;
  }
  throw scincus::InputError(scene.source_path + ": " + std::to_string(mpi.size) +
                            " MPI processes were started, but this scene's contact plugins (" +
                            (names.empty() ? std::string("none") : names) +
                            ") run in one process: use contacts: lammps_bed to spread the bed over processes, or "
                            "run without mpirun");
}

int command_run(const SceneArgs& args, const std::vector<std::string>& plugin_path, bool check_only, bool quiet) {
  // First of all: a signal while the plugins load or the scene resolves
  // asks the run to stop before its first step instead of killing it.
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  scincus::Registry& registry = scincus::default_registry(plugin_path);
  // A resumed run reruns the scene exactly as resolved when it started.
  scincus::Scene scene = scincus::Scene::load_file(
      args.resume_dir.empty() ? args.scene : args.resume_dir + "/scene.resolved.yaml");
  for (const auto& s : args.sets) scene.set_assignment(s);
  scincus::ResolvedScene resolved = scincus::resolve_scene(scene, registry);
  if (check_only) {
    std::printf("%s: ok\n", args.scene.c_str());
    return 0;
  }
  const MpiLaunch mpi = mpi_launch_from_environment();
  check_mpi_launch(resolved, registry, mpi);
  scincus::RunOptions options;
  options.output_dir = !args.resume_dir.empty() ? args.resume_dir : args.out.empty() ? "runs/" + resolved.name : args.out;
  // The first process writes the run's outputs; the others write theirs
  // (the same) to a temporary folder, removed at the end, and log errors only.
  std::string scratch;
  if (mpi.rank > 0) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/scincus-rank" + std::to_string(mpi.rank) + "-XXXXXX";
    if (!mkdtemp(pattern.data())) throw scincus::InputError("cannot create a temporary folder for MPI rank " +
                                                             std::to_string(mpi.rank) + ": " + std::strerror(errno));
    scratch = pattern;
    options.output_dir = scratch;
    quiet = true;
    scincus::set_log_threshold(scincus::LogLevel::Error);
  }
  struct RemoveScratch {
    const std::string& dir;
    ~RemoveScratch() {
      std::error_code ec;
      if (!dir.empty()) std::filesystem::remove_all(dir, ec);
    }
  } remove_scratch{scratch};
  options.resume = !args.resume_dir.empty();
  options.checkpoint_every_s = args.checkpoint_every_s;
  options.stop_at_s = args.stop_at_s;
  options.threads = args.threads;
  options.quiet = quiet;
  scincus::log_message(scincus::LogLevel::Info, "scincus",
                       "running " + (args.scene.empty() ? args.resume_dir : args.scene) + " -> " + options.output_dir);
  scincus::run_scene(resolved, registry, options);
  scincus::log_message(scincus::LogLevel::Info, "scincus", "done: " + options.output_dir + "/summary.json");
  return 0;
}

// Commands that live outside the kernel (the renderer, say) are programs
// named scincus-COMMAND next to this one, as git does with its commands.
// Returns only when there is no such program.
void exec_external_command(int argc, char** argv) {
  const std::string command = argv[1];
  if (command.empty() || command[0] == '-' || command.find('/') != std::string::npos) return;
  std::string self = argv[0];
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) self.assign(exe, static_cast<size_t>(n));
  const std::string helper = self.substr(0, self.rfind('/') + 1) + "scincus-" + command;
  if (access(helper.c_str(), X_OK) != 0) return;
  std::vector<char*> child_argv;
  child_argv.push_back(const_cast<char*>(helper.c_str()));
  for (int i = 2; i < argc; ++i) child_argv.push_back(argv[i]);
  child_argv.push_back(nullptr);
  execv(helper.c_str(), child_argv.data());
  std::fprintf(stderr, "scincus: cannot start %s: %s\n", helper.c_str(), std::strerror(errno));
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> builtin = {"run", "check", "plugins", "script", "export"};
  if (argc > 1 && std::find(builtin.begin(), builtin.end(), argv[1]) == builtin.end())
    exec_external_command(argc, argv);

  CLI::App app{"Scincus: limbless robots swimming on and inside granular media.\n"
               "Exit codes: 0 done, 2 bad input, 3 simulation failed, 1 internal error.",
               "scincus"};
  app.require_subcommand(1);
  app.fallthrough();  // the common options may also follow the subcommand
  app.set_version_flag("--version", std::string("scincus ") + scincus::kVersionString + " (SDK " +
                                        std::to_string(scincus::kSdkVersion) + ")");
  std::vector<std::string> plugin_path;
  bool quiet = false, verbose = false;
  double heartbeat_s = scincus::heartbeat_s();
  app.add_option("--plugin-path", plugin_path, "a folder of plugin libraries (repeatable; also SCINCUS_PLUGIN_PATH)")
      ->type_name("DIR");
  auto* quiet_flag = app.add_flag("-q,--quiet", quiet, "warnings and errors only");
  app.add_flag("-v,--verbose", verbose, "debug messages too")->excludes(quiet_flag);
  app.add_option("--heartbeat", heartbeat_s,
                 "seconds between progress lines when stderr is not a terminal (a log, a Slurm job); 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  SceneArgs scene_args;
  auto add_scene_options = [&](CLI::App* sub) {
    sub->add_option("--set", scene_args.sets, "a scene parameter (frequency_hz=1) or dotted key "
                                              "(gait.A_over_lambda=0.25); repeatable")
        ->type_name("KEY=VALUE");
  };
  CLI::App* run = app.add_subcommand("run", "run a scene (or resume a run) and write its outputs");
  run->add_option("scene", scene_args.scene, "the scene file")->type_name("SCENE.yaml");
  add_scene_options(run);
  run->add_option("--out", scene_args.out, "output folder (default runs/<scene name>)")->type_name("DIR");
  run->add_option("--threads", scene_args.threads, "threads for the granular bed (default: OpenMP's)")
      ->check(CLI::Range(1, 1024));
  run->add_option("--checkpoint-every", scene_args.checkpoint_every_s,
                  "write DIR/checkpoint.bin every so many seconds of simulated time")
      ->check(CLI::PositiveNumber)
      ->type_name("SECONDS");
  run->add_option("--stop-at", scene_args.stop_at_s, "stop (with a checkpoint) at this simulated time")
      ->check(CLI::PositiveNumber)
      ->type_name("SECONDS");
  auto* resume = run->add_option("--resume", scene_args.resume_dir, "continue the run in DIR from its checkpoint")
                     ->type_name("DIR");

  CLI::App* check = app.add_subcommand("check", "validate a scene without running it");
  check->add_option("scene", scene_args.scene, "the scene file")->required()->type_name("SCENE.yaml");
  add_scene_options(check);

  std::string reference_filter;
  bool reference_json = false, reference_markdown = false, reference_readme = false;
  CLI::App* plugins = app.add_subcommand("plugins", "the world keys and every plugin, with parameters, units, "
                                                    "defaults and ranges");
  plugins->add_option("name", reference_filter, "a plugin (NAME or KIND/NAME), a kind, or `world`");
  auto* json_flag = plugins->add_flag("--json", reference_json, "as JSON");
  auto* markdown_flag = plugins->add_flag("--markdown", reference_markdown, "as Markdown tables")->excludes(json_flag);
  plugins->add_flag("--readme", reference_readme,
                    "the generated block of one plugin's README.md (scripts/update_readmes.py writes it)")
      ->excludes(json_flag)
      ->excludes(markdown_flag);

  scincus::ScriptOptions script;
  CLI::App* script_cmd = app.add_subcommand("script", "run a Lua experiment script");
  script_cmd->add_flag("--sandbox", script.sandbox, "confine the script's files, processes and wall time");
  script_cmd->add_option("--wall-limit", script.wall_limit_s, "stop the script after this many seconds")
      ->check(CLI::NonNegativeNumber)
      ->type_name("SECONDS");
  script_cmd->add_option("--out", script.sandbox_out_dir, "the only folder a sandboxed script may write")
      ->type_name("DIR");
  // FILE.lua and every word after it, options included, are the script's: no
  // positional is declared, so parsing stops at the first word that is not
  // one of the options above and the rest is remaining().
  script_cmd->prefix_command();
  // Its words must not fall through to the top level's options, so the
  // common options it takes are its own.
  script_cmd->fallthrough(false);
  script_cmd->add_flag("-q,--quiet", quiet, "warnings and errors only");
  script_cmd->add_option("--plugin-path", plugin_path, "a folder of plugin libraries (repeatable)")->type_name("DIR");
  script_cmd->footer("FILE.lua [ARGS...]: the Lua script; every word after it goes to the script's `arg` table");

  std::string export_dir, export_to, export_out;
  CLI::App* export_cmd = app.add_subcommand("export", "a run's snapshots as ParaView (VTK) or OVITO (LAMMPS dump) files");
  export_cmd->add_option("run_dir", export_dir, "the run's folder")->required()->type_name("RUN_DIR");
  export_cmd->add_option("--to", export_to, "the format")->required()->check(CLI::IsMember({"vtk", "lammps-dump"}));
  export_cmd->add_option("--out", export_out, "output folder (default: inside RUN_DIR)")->type_name("DIR");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "scincus: %s (scincus %s--help)\n", e.what(),
                 app.get_subcommands().empty() ? "" : (app.get_subcommands()[0]->get_name() + " ").c_str());
    return 2;
  }

  scincus::set_log_threshold(quiet ? scincus::LogLevel::Warning
                             : verbose ? scincus::LogLevel::Debug
                                       : scincus::LogLevel::Info);
  scincus::set_heartbeat_s(heartbeat_s);
  try {
    if (*plugins) {
      const auto format = reference_json       ? scincus::app::ReferenceFormat::Json
                          : reference_markdown ? scincus::app::ReferenceFormat::Markdown
                          : reference_readme   ? scincus::app::ReferenceFormat::Readme
                                               : scincus::app::ReferenceFormat::Text;
      return scincus::app::print_plugins_reference(scincus::default_registry(plugin_path), reference_filter, format);
    }
    if (*run || *check) {
      if (*run && resume->count() > 0 && (!scene_args.scene.empty() || !scene_args.sets.empty() || !scene_args.out.empty()))
        throw CLI::ValidationError("--resume takes the run directory alone (no scene, --set or --out)");
      if (scene_args.scene.empty() && scene_args.resume_dir.empty())
        throw CLI::ValidationError("run needs a scene file (or --resume DIR)");
      return command_run(scene_args, plugin_path, check->parsed(), quiet);
    }
    if (*script_cmd) {
      script.plugin_path = plugin_path;
      script.quiet = quiet;
      std::vector<std::string> words = script_cmd->remaining();
      if (words.empty()) throw CLI::ValidationError("script needs a Lua file (scincus script --help)");
      script.script_path = words.front();
      script.args.assign(words.begin() + 1, words.end());
      return scincus::run_lua_script(script);
    }
    if (*export_cmd) {
      return scincus::app::command_export({export_dir, export_to == "vtk", export_out});
    }
    return 2;
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "scincus: %s\n", e.what());
    return 2;
  } catch (const scincus::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const scincus::SimulationError& e) {
    std::fprintf(stderr, "scincus: simulation failed: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus: internal error: %s\n", e.what());
    return 1;
  }
}
