#pragma once
// What a plugin writes: its series columns, summary keys and files. The
// declarations feed `scincus plugins` (and the READMEs' tables generated from
// it); a test runs scenes and checks every column and key a run wrote is
// declared by a plugin of that scene or by the kernel.
#include "scincus/export.h"
#include <string>
#include <vector>

namespace scincus {

enum class OutputKind {
  SeriesColumn,  // a column of series/<instance>.csv
  SummaryKey,    // a key of summary.json
  File,          // another file in the run folder
};
SCINCUS_API const char* output_kind_name(OutputKind kind);

/// Placeholders in a declared name: "<j>" stands for an index 1, 2, ...
/// (a joint, a segment), "<instance>" for the plugin's key in the scene.
struct SCINCUS_API OutputDecl {
  OutputKind kind = OutputKind::SummaryKey;
  std::string name;  // "torque_N_m_<j>", "wave_efficiency", "<instance>/frame_<j>.vtp"
  std::string unit;  // as in ParamDecl ("m/s", "1" dimensionless, "" none: text, flags, counts)
  std::string doc;   // one line; lists say what their entries are ("per joint, head to tail")
};

// Declaration builders: name, unit, doc.
SCINCUS_API OutputDecl series_column(std::string name, std::string unit, std::string doc);
SCINCUS_API OutputDecl summary_key(std::string name, std::string unit, std::string doc);
SCINCUS_API OutputDecl output_file(std::string name, std::string doc);

/// Whether `actual` (a column, key or file name a run wrote) is what the
/// declared name stands for, its placeholders filled ("<j>" by one or more
/// digits, "<instance>" by `instance_name`).
SCINCUS_API bool output_name_matches(const std::string& declared, const std::string& actual,
                                     const std::string& instance_name);

/// What the kernel itself writes into every summary.json.
SCINCUS_API const std::vector<OutputDecl>& kernel_output_decls();

}  // namespace scincus
