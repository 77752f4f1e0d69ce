#pragma once
// JSON text for the kernel's writers (summary.json, the Lua module's write_json).
#include "scincus/export.h"
#include <string>

namespace scincus {

/// A JSON string literal, quotes included, with control characters escaped.
SCINCUS_API std::string json_quote(const std::string& text);
/// A JSON number with round-trip precision; non-finite values become null.
SCINCUS_API std::string json_number_text(double value);

}  // namespace scincus
