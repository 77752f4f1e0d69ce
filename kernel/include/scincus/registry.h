#pragma once
// The plugin registry and the one extern "C" entry of a plugin library.
//
// A plugin library (a CMake MODULE) contains exactly one
//
//   SCINCUS_PLUGIN_LIBRARY(my_library) {
//     registry.add(scincus::PluginInfo{...});
//   }
//
// which exports `scincus_plugin_entry`. The loader reads the SDK version from
// it before calling anything else and refuses a mismatch.
#include "scincus/export.h"
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scincus/param.h"
#include "scincus/plugin.h"
#include "scincus/version.h"

namespace scincus {

/// Plugin kinds. Kinds other than these four are allowed for plugins that
/// other plugins look up (for example "dem_law": the pair laws of contact/dem).
namespace kind {
inline constexpr const char* kRobot = "robot";
inline constexpr const char* kGait = "gait";
inline constexpr const char* kContact = "contact";
inline constexpr const char* kSensor = "sensor";
}  // namespace kind

using PluginFactory = std::function<std::unique_ptr<PluginBase>(const ParamSet& params)>;

struct SCINCUS_API PluginInfo {
  std::string kind;     // kind::kRobot, ...
  std::string name;     // the `type:` a scene uses
  std::string version = "1.0";
  std::string doc;      // one line
  std::vector<ParamDecl> params;
  PluginFactory factory;
  std::string library;  // filled by the loader: the file it came from
};

class SCINCUS_API Registry {
 public:
  /// Registers a plugin; a second plugin of the same kind and name is an error.
  void add(PluginInfo info);
  const PluginInfo* find(const std::string& kind, const std::string& name) const;
  std::vector<const PluginInfo*> of_kind(const std::string& kind) const;
  std::vector<const PluginInfo*> all() const;
  std::vector<std::string> names_of_kind(const std::string& kind) const;

  /// Creates an instance from a validated ParamSet (its type_name names the plugin).
  std::unique_ptr<PluginBase> create(const std::string& kind, const ParamSet& params) const;

  /// Set by the loader while a library registers.
  std::string current_library;

 private:
  std::map<std::pair<std::string, std::string>, PluginInfo> plugins_;
};

/// What `scincus_plugin_entry` returns.
struct SCINCUS_API PluginLibraryEntry {
  int sdk_version;
  const char* library_name;
  void (*register_plugins)(Registry& registry);
};

/// Loads every plugin library (`*.so` whose name starts with "scincus_") in the
/// given folders, in order; a folder that does not exist is skipped.
/// Throws InputError for a library that cannot be opened, lacks the entry, or
/// was built for another SDK version (the message names the library and both
/// versions).
SCINCUS_API void load_plugin_libraries(Registry& registry, const std::vector<std::string>& folders);
SCINCUS_API void load_plugin_library(Registry& registry, const std::string& path);

/// The search path: --plugin-path folders, then SCINCUS_PLUGIN_PATH
/// (colon-separated), then the built-in folder next to the installed library.
SCINCUS_API std::vector<std::string> plugin_search_path(const std::vector<std::string>& extra_folders);

/// The registry with every plugin on the default search path, loaded once.
SCINCUS_API Registry& default_registry(const std::vector<std::string>& extra_folders = {});

}  // namespace scincus

#define SCINCUS_PLUGIN_LIBRARY(library)                                                   \
  static void scincus_register_##library(::scincus::Registry& registry);                 \
  extern "C" __attribute__((visibility("default"))) const ::scincus::PluginLibraryEntry* \
  scincus_plugin_entry() {                                                                \
    static const ::scincus::PluginLibraryEntry entry{SCINCUS_SDK_VERSION, #library,       \
                                                     &scincus_register_##library};        \
    return &entry;                                                                        \
  }                                                                                       \
  static void scincus_register_##library(::scincus::Registry& registry)
