// A medium file named by a scene parameter, found where a scene's author
// would expect it.
#include "medium_param.h"

#include <sys/stat.h>

#include <exception>
#include <string>
#include <vector>

namespace scincus::rft {

namespace {
bool file_exists(const std::string& path) {
  struct stat st;
  return !path.empty() && stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
std::string dir_of(const std::string& path) {
  auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}
}  // namespace

Medium load_medium_param(const ParamSet& p, const std::string& key) {
  const std::string& name = p.string(key);
  std::vector<std::string> tries;
  if (!name.empty() && name[0] == '/') {
    tries.push_back(name);
  } else {
    tries.push_back(name);
    const std::string scene_file = p.location_of(key).file.empty() ? p.location.file : p.location_of(key).file;
    if (!scene_file.empty() && scene_file != "--set") {
      const std::string d = dir_of(scene_file);
      tries.push_back(d + "/" + name);
      tries.push_back(d + "/../" + name);
    }
#ifdef SCINCUS_SOURCE_DIR
    tries.push_back(std::string(SCINCUS_SOURCE_DIR) + "/" + name);
#endif
  }
  for (const auto& t : tries) {
    if (!file_exists(t)) continue;
    try {
      return load_medium(t);
    } catch (const std::exception& e) {
      throw p.error(key, std::string("bad RFT medium file: ") + e.what());
    }
  }
  throw p.error(key, "RFT medium file '" + name + "' not found (looked in the current folder, next to the scene "
                     "and in its parent folder)");
}

}  // namespace scincus::rft
