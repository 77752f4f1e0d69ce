#pragma once
// `scincus plugins [NAME] [--json | --markdown | --readme]`: the reference of the
// scene's `world:` keys and of every plugin the loader found, with their
// parameters, units, defaults and ranges.
#include <string>

#include "scincus/registry.h"

namespace scincus::app {

enum class ReferenceFormat { Text, Markdown, Json, Readme };

/// The generated part of a plugin's README.md (plugins/KIND/NAME/README.md):
/// its parameter and output tables between a begin and an end line, so
/// scripts/update_readmes.py can rewrite it and a test can compare it.
std::string plugin_readme_block(const PluginInfo& info);
std::string readme_block_begin(const PluginInfo& info);
inline constexpr const char* kReadmeBlockEnd = "<!-- end of the generated reference -->";

/// Writes the reference to stdout. `filter`: a plugin's name, or KIND/NAME,
/// or a kind ("sensor"); empty: everything. Returns 0, or 2 when the filter
/// matches nothing (with a message on stderr).
int print_plugins_reference(const Registry& registry, const std::string& filter, ReferenceFormat format);

}  // namespace scincus::app
