#pragma once
// Output files: folders created on demand (plugins get their paths from
// World::output_path, which uses this).
#include <string>

#include "scincus/export.h"

namespace scincus {

/// mkdir -p: creates `path` and every missing parent (mode 0755). Throws
/// InputError naming the folder that could not be made.
SCINCUS_API void make_directories(const std::string& path);

}  // namespace scincus
