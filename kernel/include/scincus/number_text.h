#pragma once
// Numbers written for people and files: the shortest text that reads back to
// the same double (std::to_chars), so 0.08 stays "0.08" and a wall time
// "1.155881836", never "0.080000000000000002".
#include <string>

#include "scincus/export.h"

namespace scincus {

/// Shortest round-trip text of `value`: "0.08", "1e-05", "3"; "nan", "inf",
/// "-inf" for non-finite values (callers writing JSON map those to null).
SCINCUS_API std::string shortest_number_text(double value);

}  // namespace scincus
