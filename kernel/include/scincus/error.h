#pragma once
#include "scincus/export.h"
#include <stdexcept>
#include <string>

namespace scincus {

/// Where a value came from: a scene file position, or a command-line --set.
struct SCINCUS_API SourceLocation {
  std::string file;  // scene path, or "--set"
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
  std::string str() const;  // "file:line:column"
};

/// Bad input: scene, script, plugin, command line. Exit code 2.
/// what() reads `file:line:column: key: message`.
class SCINCUS_API InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message);
  explicit InputError(std::string message);  // no location (command line, plugin loading)
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

/// The simulation itself failed: instability, NaN, a body left the domain,
/// a plugin threw mid-run. Exit code 3.
class SCINCUS_API SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A stop was asked (SIGINT/SIGTERM, World::stop_requested) while a plugin
/// was busy outside the step loop, e.g. preparing a bed in setup: the plugin
/// throws this, and the run ends at once with status "interrupted" (exit 3).
class SCINCUS_API RunInterrupted : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

}  // namespace scincus
