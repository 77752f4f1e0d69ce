#pragma once
// Everything a plugin may include.
#include "scincus/body.h"
#include "scincus/error.h"
#include "scincus/files.h"
#include "scincus/log.h"
#include "scincus/math.h"
#include "scincus/param.h"
#include "scincus/plugin.h"
#include "scincus/registry.h"
#include "scincus/series.h"
#include "scincus/summary.h"
#include "scincus/version.h"
#include "scincus/world.h"
