#pragma once
// Declared plugin parameters and the validated values a scene gives them.
// Every plugin declares its parameters; the scene loader checks a scene
// against the declarations before anything runs, so a plugin's setup code
// may read its ParamSet without checking presence, type or range again.
#include "scincus/export.h"
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scincus/error.h"
#include "scincus/math.h"

namespace scincus {

enum class ParamType {
  Real,        // double
  Int,         // integer
  Bool,        // true / false
  String,      // free text (file names, labels)
  Choice,      // one of `choices`
  Vec3,        // [x, y, z]
  RealList,    // [a, b, ...]
  Record,      // nested mapping with its own declarations (`children`)
  RecordList,  // list of such mappings
  Plugin,      // nested mapping `{type: NAME, ...}` naming a plugin of `plugin_kind`
};
SCINCUS_API const char* param_type_name(ParamType type);

class ParamSet;

/// A validated value. Records and plugins hold a nested ParamSet.
using Value = std::variant<std::monostate, double, long long, bool, std::string, Vec3,
                           std::vector<double>, std::shared_ptr<ParamSet>,
                           std::vector<std::shared_ptr<ParamSet>>>;

/// What a String parameter names on disk, so that a sandboxed script's scene
/// can be checked before it runs (files only inside its folders, no programs).
/// Write: a path of its own (absolute or from the working directory);
/// WriteInRun: a path inside the run's output directory.
enum class PathUse { None, Read, Write, Program, WriteInRun };

struct SCINCUS_API ParamDecl {
  std::string name;
  ParamType type = ParamType::Real;
  std::string unit;  // SI unit ("m", "kg m^-3", "1" for dimensionless, "" for none)
  std::string doc;   // one line
  std::optional<Value> default_value;  // absent: the key is required (unless `optional`)
  bool optional = false;               // may be absent with no default
  double min = -std::numeric_limits<double>::infinity();  // Real, Int, Vec3, RealList
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  // (min, max] rather than [min, max]
  std::vector<std::string> choices;  // Choice
  std::vector<ParamDecl> children;   // Record, RecordList
  std::string plugin_kind;           // Plugin
  std::string default_plugin;        // Plugin: type used when `type:` is absent
  PathUse path_use = PathUse::None;  // String: a file, folder or program it names

  // Fluent helpers for declaration tables.
  ParamDecl& range(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamDecl& above(double lo) { min = lo; min_exclusive = true; return *this; }
  ParamDecl& at_least(double lo) { min = lo; return *this; }
  ParamDecl& not_required() { optional = true; return *this; }
  ParamDecl& path(PathUse use) { path_use = use; return *this; }
};

// Declaration builders: name, default, unit, doc.
SCINCUS_API ParamDecl real_param(std::string name, double default_value, std::string unit, std::string doc);
SCINCUS_API ParamDecl required_real_param(std::string name, std::string unit, std::string doc);
SCINCUS_API ParamDecl int_param(std::string name, long long default_value, std::string doc);
SCINCUS_API ParamDecl bool_param(std::string name, bool default_value, std::string doc);
SCINCUS_API ParamDecl string_param(std::string name, std::string default_value, std::string doc);
SCINCUS_API ParamDecl choice_param(std::string name, std::string default_value,
                       std::vector<std::string> choices, std::string doc);
SCINCUS_API ParamDecl vec3_param(std::string name, Vec3 default_value, std::string unit, std::string doc);
SCINCUS_API ParamDecl real_list_param(std::string name, std::vector<double> default_value, std::string unit,
                          std::string doc);
SCINCUS_API ParamDecl record_param(std::string name, std::vector<ParamDecl> children, std::string doc);
SCINCUS_API ParamDecl record_list_param(std::string name, std::vector<ParamDecl> children, std::string doc);
SCINCUS_API ParamDecl plugin_param(std::string name, std::string kind, std::string default_plugin,
                       std::string doc);

/// Validated values of one plugin (or record). Getters throw std::logic_error
/// on a name the declarations do not have: that is a plugin bug, not bad input.
class SCINCUS_API ParamSet {
 public:
  std::string type_name;   // the plugin's name for a plugin set; empty for records
  std::string path;        // dotted key of this set in the scene ("gait", "contacts.dem.law")
  SourceLocation location; // where the set's mapping starts

  bool has(const std::string& name) const;
  double real(const std::string& name) const;
  long long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::string& choice(const std::string& name) const { return string(name); }
  Vec3 vec3(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const ParamSet& record(const std::string& name) const;
  const ParamSet& plugin(const std::string& name) const { return record(name); }
  const std::vector<std::shared_ptr<ParamSet>>& records(const std::string& name) const;

  /// Location of a key's value, for errors a plugin finds while setting up
  /// (for example a robot that does not fit in its container).
  SourceLocation location_of(const std::string& name) const;
  /// An InputError naming this set's key `name` at its scene location.
  InputError error(const std::string& name, const std::string& message) const;

  void set(const std::string& name, Value value, SourceLocation where = {});
  const std::map<std::string, Value>& values() const { return values_; }

 private:
  const Value& at(const std::string& name) const;
  std::map<std::string, Value> values_;
  std::map<std::string, SourceLocation> locations_;
};

}  // namespace scincus
