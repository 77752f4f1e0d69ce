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

#include "scincus/output.h"
#include "scincus/param.h"
#include "scincus/plugin.h"
#include "scincus/summary.h"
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
  /// What it writes (series columns, summary keys, files), for the reference.
  std::vector<OutputDecl> outputs{};
  /// One run spread over several MPI processes (`mpirun -np N scincus run`):
  /// the plugin divides its work among them while every other plugin runs
  /// the same on each. A scene with no such plugin is refused under mpirun.
  bool multi_process = false;
  std::string library{};  // filled by the loader: the file it came from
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

/// The C++ ABI a library was compiled for: the compiler's C++ ABI version,
/// the std::string/std::list layout (_GLIBCXX_USE_CXX11_ABI) and the sizes
/// of the SDK types that cross the boundary. Two builds of one SDK version
/// with different flags differ here, and the loader says which part.
struct SCINCUS_API PluginAbi {
  int cxx_abi_version;
  int cxx11_string_abi;
  int sdk_layout_bytes;
};
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define SCINCUS_CXX11_STRING_ABI _GLIBCXX_USE_CXX11_ABI
#else
#define SCINCUS_CXX11_STRING_ABI -1
#endif
#define SCINCUS_PLUGIN_ABI                                                                           \
  ::scincus::PluginAbi {                                                                             \
    __GXX_ABI_VERSION, SCINCUS_CXX11_STRING_ABI,                                                      \
        static_cast<int>(sizeof(::scincus::PluginInfo) + sizeof(::scincus::ParamDecl) +             \
                         sizeof(::scincus::ParamSet) + sizeof(::scincus::Summary) + sizeof(std::string)) \
  }

/// What `scincus_plugin_entry` returns: plain C data, read field by field
/// before any C++ object crosses. The plugin interface itself stays C++
/// (PluginBase's virtual calls, ParamSet, std::string): a plugin is a C++
/// class whose step methods the kernel calls directly, and a C table of
/// function pointers around it would only move the same layout question one
/// level down. So the entry states the SDK version (first, at a fixed
/// offset, so any older or newer library can be read) and the C++ ABI it was
/// built with, and the loader refuses a library where either differs.
struct SCINCUS_API PluginLibraryEntry {
  int sdk_version;
  PluginAbi abi;
  const char* library_name;
  void (*register_plugins)(Registry& registry);
};

/// This build's ABI, for comparison with a library's.
SCINCUS_API PluginAbi kernel_plugin_abi();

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
    static const ::scincus::PluginLibraryEntry entry{SCINCUS_SDK_VERSION, SCINCUS_PLUGIN_ABI, \
                                                     #library, &scincus_register_##library}; \
    return &entry;                                                                        \
  }                                                                                       \
  static void scincus_register_##library(::scincus::Registry& registry)
