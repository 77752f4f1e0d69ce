#pragma once
// Scenes: load a YAML file, validate it against the plugin declarations,
// override keys, resolve, and run. The command line and the Lua module are
// thin layers over these functions.
#include "scincus/export.h"
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scincus/param.h"
#include "scincus/registry.h"
#include "scincus/summary.h"

namespace scincus {

/// A scene as written (YAML text plus overrides), not yet validated.
class SCINCUS_API Scene {
 public:
  /// Reads a scene file; YAML syntax errors are InputErrors with file:line:column.
  static Scene load_file(const std::string& path);
  static Scene load_string(const std::string& yaml_text, const std::string& name = "<string>");
  Scene();
  ~Scene();
  Scene(const Scene&);
  Scene& operator=(const Scene&);

  /// `KEY=VALUE` as on the command line: a scene parameter name or a dotted key.
  void set_assignment(const std::string& assignment);
  void set(const std::string& key, const std::string& value_yaml);
  /// The value a key or parameter has once resolved (defaults filled), as YAML text.
  std::string get(const std::string& key, const Registry& registry) const;

  const std::string& path() const;
  std::string name() const;  // `name:` or the file's stem

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// A scene checked against the registry's declarations: every plugin's
/// parameters validated, defaults filled, `${...}` evaluated.
struct SCINCUS_API ResolvedScene {
  std::string name;
  std::string source_path;
  ParamSet world;                            // world settings
  std::shared_ptr<ParamSet> robot;           // may be null
  std::shared_ptr<ParamSet> gait;            // may be null
  std::vector<std::shared_ptr<ParamSet>> contacts;  // instance name in ParamSet::path tail
  std::vector<std::shared_ptr<ParamSet>> sensors;
  std::map<std::string, double> params;      // scene parameters, resolved
  std::string resolved_yaml;                 // scene.resolved.yaml text
};

/// The `world:` section's keys (dt_s, duration_s, ...), for references and tools.
SCINCUS_API std::vector<ParamDecl> world_param_decls();

/// Validates; throws InputError naming file:line:column and the dotted key.
SCINCUS_API ResolvedScene resolve_scene(const Scene& scene, const Registry& registry);

/// Every non-empty String value of a resolved scene whose declaration names
/// a path (ParamDecl::path), with its dotted key: what a sandbox checks.
struct SCINCUS_API ScenePath {
  std::string key;
  std::string value;
  PathUse use = PathUse::None;
  bool is_default = false;  // the declaration's own default value
};
SCINCUS_API std::vector<ScenePath> scene_paths(const ResolvedScene& scene, const Registry& registry);

struct SCINCUS_API RunOptions {
  std::string output_dir;  // empty: nothing written
  int threads = 0;         // 0: OpenMP's default
  bool quiet = false;
  bool progress = true;    // shown only on a terminal
  /// Write output_dir/checkpoint.bin every this many seconds of simulated
  /// time (0: only when a signal stops the run). Kept in
  /// output_dir/checkpoint_every_s: a resumed run given 0 uses the kept one.
  double checkpoint_every_s = 0.0;
  /// Continue from output_dir/checkpoint.bin (the scene must be the one
  /// that wrote it: its scene.resolved.yaml).
  bool resume = false;
  /// Stop at this simulated time as a signal would (checkpoint, outputs
  /// flushed, status "interrupted"); 0: run to the end. For tests and for
  /// splitting a long run into jobs.
  double stop_at_s = 0.0;
};

struct SCINCUS_API RunResult {
  Summary summary;
  std::string output_dir;
};

/// Runs a resolved scene to its duration. Throws InputError before the first
/// step (bad time step, plugin setup refusing its input), SimulationError
/// during the run (the summary and series written so far are kept, and the
/// summary records the failure).
SCINCUS_API RunResult run_scene(const ResolvedScene& scene, const Registry& registry, const RunOptions& options);

/// A hook the Lua module uses to observe each step (progress, cancellation).
using StepObserver = std::function<void(double t_s, double duration_s)>;
SCINCUS_API void set_step_observer(StepObserver observer);

/// Asks the running scene to stop before its next step, as a signal does
/// (checkpoint and outputs written). Async-signal-safe: a SIGINT/SIGTERM
/// handler calls it.
SCINCUS_API void request_stop();
/// How many stops were asked so far (a second signal kills at once).
SCINCUS_API int stop_requests();

}  // namespace scincus
