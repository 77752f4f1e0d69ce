#include "scincus/files.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "scincus/error.h"

namespace scincus {

void make_directories(const std::string& path) {
  std::string partial;
  for (size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
        throw InputError("cannot create the folder " + partial + ": " + std::strerror(errno));
    }
    if (i < path.size()) partial += path[i];
  }
}

}  // namespace scincus
