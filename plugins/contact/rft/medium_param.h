#pragma once
#include <scincus/param.h>

#include <string>

#include "medium.h"

namespace scincus::rft {

/// A medium file named in a scene: absolute, or relative to the current
/// folder, the scene's folder, or the scene folder's parent (so scenes/x.yaml
/// may say `media/y.yaml`), or the source tree. Throws InputError at the key.
Medium load_medium_param(const ParamSet& p, const std::string& key);

}  // namespace scincus::rft
