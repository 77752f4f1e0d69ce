#pragma once
// `scincus plugins [NAME] [--json | --markdown]`: the reference of the
// scene's `world:` keys and of every plugin the loader found, with their
// parameters, units, defaults and ranges.
#include <string>

#include "scincus/registry.h"

namespace scincus::app {

enum class ReferenceFormat { Text, Markdown, Json };

/// Writes the reference to stdout. `filter`: a plugin's name, or KIND/NAME,
/// or a kind ("sensor"); empty: everything. Returns 0, or 2 when the filter
/// matches nothing (with a message on stderr).
int print_plugins_reference(const Registry& registry, const std::string& filter, ReferenceFormat format);

}  // namespace scincus::app
