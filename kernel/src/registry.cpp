#include "scincus/registry.h"

#include <dirent.h>
#include <dlfcn.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include "scincus/error.h"

namespace scincus {

void Registry::add(PluginInfo info) {
  if (info.kind.empty() || info.name.empty())
    throw InputError("plugin library " + current_library + ": a plugin without kind or name");
  if (!info.factory)
    throw InputError("plugin library " + current_library + ": plugin " + info.kind + "/" +
                     info.name + " has no factory");
  info.library = current_library;
  auto key = std::make_pair(info.kind, info.name);
  auto it = plugins_.find(key);
  if (it != plugins_.end())
    throw InputError("plugin " + info.kind + "/" + info.name + " from " + info.library +
                     " is already registered by " + it->second.library);
  plugins_.emplace(key, std::move(info));
}

const PluginInfo* Registry::find(const std::string& kind, const std::string& name) const {
  auto it = plugins_.find({kind, name});
  return it == plugins_.end() ? nullptr : &it->second;
}

std::vector<const PluginInfo*> Registry::of_kind(const std::string& kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& kv : plugins_)
    if (kv.first.first == kind) out.push_back(&kv.second);
  return out;
}

std::vector<const PluginInfo*> Registry::all() const {
  std::vector<const PluginInfo*> out;
  for (const auto& kv : plugins_) out.push_back(&kv.second);
  return out;
}

std::vector<std::string> Registry::names_of_kind(const std::string& kind) const {
  std::vector<std::string> out;
  for (const auto* p : of_kind(kind)) out.push_back(p->name);
  return out;
}

std::unique_ptr<PluginBase> Registry::create(const std::string& kind, const ParamSet& params) const {
  const PluginInfo* info = find(kind, params.type_name);
  if (!info)
    throw InputError(params.location, params.path, "no " + kind + " plugin named '" +
                                                       params.type_name + "'");
  std::unique_ptr<PluginBase> plugin = info->factory(params);
  if (!plugin)
    throw InputError(params.location, params.path,
                     "plugin " + kind + "/" + params.type_name + " returned no instance");
  return plugin;
}

PluginAbi kernel_plugin_abi() { return SCINCUS_PLUGIN_ABI; }

void load_plugin_library(Registry& registry, const std::string& path) {
  // RTLD_LOCAL keeps two plugins' private symbols apart; the kernel is a
  // shared library they both link against.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError("cannot load plugin library " + path + ": " + dlerror());
  using EntryFn = const PluginLibraryEntry* (*)();
  auto entry_fn = reinterpret_cast<EntryFn>(dlsym(handle, "scincus_plugin_entry"));
  if (!entry_fn) {
    dlclose(handle);
    throw InputError("plugin library " + path +
                     " has no scincus_plugin_entry (was it built with SCINCUS_PLUGIN_LIBRARY?)");
  }
  const PluginLibraryEntry* entry = entry_fn();
  if (!entry || entry->sdk_version != kSdkVersion) {
    int built_for = entry ? entry->sdk_version : -1;
    dlclose(handle);
    throw InputError("plugin library " + path + " was built for Scincus SDK version " +
                     std::to_string(built_for) + ", but this Scincus has SDK version " +
                     std::to_string(kSdkVersion) + ": rebuild the plugin against this SDK");
  }
  const PluginAbi mine = kernel_plugin_abi();
  const PluginAbi& theirs = entry->abi;
  std::string differs;
  if (theirs.cxx_abi_version != mine.cxx_abi_version)
    differs = "the C++ ABI version (" + std::to_string(theirs.cxx_abi_version) + " against " +
              std::to_string(mine.cxx_abi_version) + ")";
  else if (theirs.cxx11_string_abi != mine.cxx11_string_abi)
    differs = "the std::string ABI (_GLIBCXX_USE_CXX11_ABI=" + std::to_string(theirs.cxx11_string_abi) +
              " against " + std::to_string(mine.cxx11_string_abi) + ")";
  else if (theirs.sdk_layout_bytes != mine.sdk_layout_bytes)
    differs = "the size of the SDK's types (" + std::to_string(theirs.sdk_layout_bytes) + " bytes against " +
              std::to_string(mine.sdk_layout_bytes) + ")";
  if (!differs.empty()) {
    dlclose(handle);
    throw InputError("plugin library " + path + " was built with another " + differs +
                     " than this Scincus: rebuild the plugin with the same compiler and flags");
  }
  registry.current_library = path;
  entry->register_plugins(registry);
  registry.current_library.clear();
  // The library stays loaded for the process: its factories live in it.
}

void load_plugin_libraries(Registry& registry, const std::vector<std::string>& folders) {
  std::vector<std::string> loaded_names;
  for (const auto& folder : folders) {
    DIR* dir = opendir(folder.c_str());
    if (!dir) continue;
    std::vector<std::string> files;
    while (dirent* e = readdir(dir)) {
      std::string name = e->d_name;
      if (name.rfind("scincus_", 0) == 0 && name.size() > 3 &&
          name.compare(name.size() - 3, 3, ".so") == 0)
        files.push_back(name);
    }
    closedir(dir);
    std::sort(files.begin(), files.end());
    for (const auto& name : files) {
      // The first folder on the path wins: a user's build of a plugin
      // shadows the built-in one of the same file name.
      if (std::find(loaded_names.begin(), loaded_names.end(), name) != loaded_names.end()) continue;
      loaded_names.push_back(name);
      load_plugin_library(registry, folder + "/" + name);
    }
  }
}

namespace {
std::string kernel_library_dir() {
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&kernel_library_dir), &info) && info.dli_fname) {
    std::string p = info.dli_fname;
    auto slash = p.rfind('/');
    if (slash != std::string::npos) return p.substr(0, slash);
  }
  return ".";
}
bool is_dir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
}  // namespace

std::vector<std::string> plugin_search_path(const std::vector<std::string>& extra_folders) {
  std::vector<std::string> path = extra_folders;
  if (const char* env = std::getenv("SCINCUS_PLUGIN_PATH")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      size_t colon = s.find(':', start);
      std::string part = s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!part.empty()) path.push_back(part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  // Built-in plugins: next to an installed kernel (lib/scincus/plugins), or
  // the build tree's plugins folder when running from the build.
  std::string lib_dir = kernel_library_dir();
  std::string installed = lib_dir + "/scincus/plugins";
  if (is_dir(installed)) path.push_back(installed);
  else if (is_dir(lib_dir + "/../plugins")) path.push_back(lib_dir + "/../plugins");
  else path.push_back(SCINCUS_BUILD_PLUGIN_DIR);
  return path;
}

Registry& default_registry(const std::vector<std::string>& extra_folders) {
  // Never destroyed: its factories' code lives in the plugin libraries, which
  // the loader may unload at exit before static destructors would run.
  static Registry& registry = *new Registry;
  static std::once_flag once;
  std::call_once(once, [&] { load_plugin_libraries(registry, plugin_search_path(extra_folders)); });
  return registry;
}

}  // namespace scincus
