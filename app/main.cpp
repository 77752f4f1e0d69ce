// The `scincus` command: run, check, plugins, script.
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "scincus/lua/script.h"
#include "scincus/error.h"
#include "scincus/registry.h"
#include "scincus/scene.h"
#include "scincus/version.h"

namespace {

const char* kUsage =
    "usage:\n"
    "  scincus run SCENE.yaml [--set KEY=VALUE]... [--out DIR] [--threads N] [--quiet]\n"
    "              [--checkpoint-every SECONDS] [--stop-at SECONDS]\n"
    "  scincus run --resume RUN_DIR [--threads N] [--checkpoint-every SECONDS]\n"
    "  scincus check SCENE.yaml [--set KEY=VALUE]...   validate only\n"
    "  scincus script [--sandbox] [--wall-limit S] FILE.lua [ARGS]...\n"
    "  scincus plugins                                 list plugins and their parameters\n"
    "common options: --plugin-path DIR (repeatable; also SCINCUS_PLUGIN_PATH)\n"
    "exit codes: 0 done, 2 bad input, 3 simulation failed, 1 internal error\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void on_signal(int sig) {
  // The first signal asks the run to stop cleanly (outputs flushed); a
  // second one exits at once.
  if (scincus::stop_requests() > 0) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
  scincus::request_stop();
}

std::string value_text(const scincus::ParamDecl& d) {
  using scincus::ParamType;
  if (!d.default_value) {
    if (d.type == ParamType::Plugin) return d.default_plugin.empty() ? "(required)" : d.default_plugin;
    if (d.type == ParamType::Record) return "";
    return d.optional ? "(optional)" : "(required)";
  }
  const scincus::Value& v = *d.default_value;
  char buf[64];
  if (auto x = std::get_if<double>(&v)) { std::snprintf(buf, sizeof buf, "%g", *x); return buf; }
  if (auto x = std::get_if<long long>(&v)) return std::to_string(*x);
  if (auto x = std::get_if<bool>(&v)) return *x ? "true" : "false";
  if (auto x = std::get_if<std::string>(&v)) return x->empty() ? "\"\"" : *x;
  if (auto x = std::get_if<scincus::Vec3>(&v)) {
    std::snprintf(buf, sizeof buf, "[%g, %g, %g]", x->x(), x->y(), x->z());
    return buf;
  }
  if (auto x = std::get_if<std::vector<double>>(&v)) {
    std::string s = "[";
    for (size_t i = 0; i < x->size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%g", i ? ", " : "", (*x)[i]);
      s += buf;
    }
    return s + "]";
  }
  return "[]";
}

std::string range_text(const scincus::ParamDecl& d) {
  using scincus::ParamType;
  if (d.type == ParamType::Choice) {
    std::string s;
    for (const auto& c : d.choices) s += (s.empty() ? "" : "|") + c;
    return s;
  }
  if (d.type == ParamType::Plugin) return "kind " + d.plugin_kind;
  if (std::isinf(d.min) && std::isinf(d.max)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%g, %g]", d.min_exclusive ? "(" : "[", d.min, d.max);
  return buf;
}

void print_decls(const std::vector<scincus::ParamDecl>& decls, int indent) {
  for (const auto& d : decls) {
    std::printf("%*s%-22s %-10s %-16s %-14s %-18s %s\n", indent, "", d.name.c_str(),
                scincus::param_type_name(d.type), d.unit.c_str(), value_text(d).c_str(),
                range_text(d).c_str(), d.doc.c_str());
    if (!d.children.empty()) print_decls(d.children, indent + 2);
  }
}

int command_plugins(const std::vector<std::string>& plugin_path) {
  scincus::Registry& registry = scincus::default_registry(plugin_path);
  std::printf("Scincus %s, SDK version %d\n", scincus::kVersionString, scincus::kSdkVersion);
  for (const auto* p : registry.all()) {
    std::printf("\n%s/%s  version %s  (%s)\n  %s\n", p->kind.c_str(), p->name.c_str(), p->version.c_str(),
                p->library.c_str(), p->doc.c_str());
    if (p->params.empty()) continue;
    std::printf("  %-22s %-10s %-16s %-14s %-18s %s\n", "parameter", "type", "unit", "default", "range", "doc");
    print_decls(p->params, 2);
  }
  return 0;
}

struct SceneArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;
  int threads = 0;
  bool quiet = false;
  double checkpoint_every_s = 0.0;
  double stop_at_s = 0.0;
  std::string resume_dir;
};

int command_run(const SceneArgs& args, const std::vector<std::string>& plugin_path, bool check_only) {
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
  scincus::RunOptions options;
  options.output_dir = !args.resume_dir.empty() ? args.resume_dir : args.out.empty() ? "runs/" + resolved.name : args.out;
  options.resume = !args.resume_dir.empty();
  options.checkpoint_every_s = args.checkpoint_every_s;
  options.stop_at_s = args.stop_at_s;
  options.threads = args.threads;
  options.quiet = args.quiet;
  if (!args.quiet) std::fprintf(stderr, "scincus: running %s -> %s\n", args.scene.c_str(), options.output_dir.c_str());
  scincus::run_scene(resolved, registry, options);
  if (!args.quiet) std::fprintf(stderr, "scincus: done: %s/summary.json\n", options.output_dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::printf("scincus %s (SDK %d)\n", scincus::kVersionString, scincus::kSdkVersion);
    return 0;
  }
  std::string command = args[0];
  // Commands that live outside the kernel (the renderer, say) are programs
  // named scincus-COMMAND next to this one, as git does with its commands.
  if (command != "run" && command != "check" && command != "plugins" && command != "script") {
    std::string self = argv[0];
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) self.assign(exe, static_cast<size_t>(n));
    std::string helper = self.substr(0, self.rfind('/') + 1) + "scincus-" + command;
    if (command.find('/') == std::string::npos && access(helper.c_str(), X_OK) == 0) {
      std::vector<char*> child_argv;
      child_argv.push_back(const_cast<char*>(helper.c_str()));
      for (int i = 2; i < argc; ++i) child_argv.push_back(argv[i]);
      child_argv.push_back(nullptr);
      execv(helper.c_str(), child_argv.data());
      std::fprintf(stderr, "scincus: cannot start %s: %s\n", helper.c_str(), std::strerror(errno));
      return 1;
    }
  }
  try {
    std::vector<std::string> plugin_path;
    SceneArgs scene_args;
    scincus::ScriptOptions script;
    bool script_file_seen = false;
    for (size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const char* what) -> std::string {
        if (i + 1 >= args.size()) throw UsageError(a + " needs " + what);
        return args[++i];
      };
      if (command == "script" && script_file_seen) {
        script.args.push_back(a);
        continue;
      }
      if (a == "--plugin-path") plugin_path.push_back(value("a folder"));
      else if (command == "script" && a == "--sandbox") script.sandbox = true;
      else if (command == "script" && a == "--wall-limit") script.wall_limit_s = std::atof(value("seconds").c_str());
      else if (command == "script" && a == "--out") script.sandbox_out_dir = value("a folder");
      else if (command == "script" && a == "--quiet") script.quiet = true;
      else if (command == "script" && a.rfind("--", 0) != 0) {
        script.script_path = a;
        script_file_seen = true;
      } else if (a == "--set") scene_args.sets.push_back(value("KEY=VALUE"));
      else if (a.rfind("--set=", 0) == 0) scene_args.sets.push_back(a.substr(6));
      else if (a == "--out") scene_args.out = value("a folder");
      else if (a == "--threads") {
        std::string t = value("a count");
        char* end = nullptr;
        long n = std::strtol(t.c_str(), &end, 10);
        if (*end || n < 1 || n > 1024) throw UsageError("--threads takes a count from 1 to 1024, got '" + t + "'");
        scene_args.threads = static_cast<int>(n);
      } else if (a == "--quiet") scene_args.quiet = true;
      else if (a == "--resume") scene_args.resume_dir = value("a run directory");
      else if (a == "--stop-at") {
        std::string t = value("a simulated time in seconds");
        char* end = nullptr;
        double v = std::strtod(t.c_str(), &end);
        if (*end || !(v > 0) || !std::isfinite(v)) throw UsageError("--stop-at takes a positive time, got '" + t + "'");
        scene_args.stop_at_s = v;
      } else if (a == "--checkpoint-every") {
        std::string t = value("seconds of simulated time");
        char* end = nullptr;
        double v = std::strtod(t.c_str(), &end);
        if (*end || !(v > 0) || !std::isfinite(v))
          throw UsageError("--checkpoint-every takes a positive number of seconds, got '" + t + "'");
        scene_args.checkpoint_every_s = v;
      }
      else if (a.rfind("--", 0) == 0) throw UsageError("unknown option " + a);
      else if (scene_args.scene.empty()) scene_args.scene = a;
      else throw UsageError("unexpected argument '" + a + "'");
    }
    if (command == "plugins") return command_plugins(plugin_path);
    if (command == "run" || command == "check") {
      if (!scene_args.resume_dir.empty() && (!scene_args.scene.empty() || !scene_args.sets.empty() || !scene_args.out.empty()))
        throw UsageError("--resume takes the run directory alone (no scene, --set or --out)");
      if (scene_args.scene.empty() && scene_args.resume_dir.empty()) throw UsageError(command + " needs a scene file");
      return command_run(scene_args, plugin_path, command == "check");
    }
    if (command == "script") {
      if (script.script_path.empty()) throw UsageError("script needs a Lua file");
      script.plugin_path = plugin_path;
      return scincus::run_lua_script(script);
    }
    throw UsageError("unknown command '" + command + "'");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "scincus: %s\n%s", e.what(), kUsage);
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
