#pragma once
// summary.json: one ordered JSON object that plugins add their results to.
#include "scincus/export.h"
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace scincus {

class SCINCUS_API Summary {
 public:
  using Entry = std::variant<double, long long, bool, std::string, std::vector<double>, std::vector<std::string>>;

  void set(const std::string& key, double value);
  void set(const std::string& key, long long value);
  void set(const std::string& key, int value) { set(key, static_cast<long long>(value)); }
  void set(const std::string& key, bool value);
  void set(const std::string& key, const std::string& value);
  void set(const std::string& key, const char* value) { set(key, std::string(value)); }
  void set(const std::string& key, const std::vector<double>& values);
  void set(const std::string& key, const std::vector<std::string>& values);
  /// Appends a line to the "warnings" list (created on first use): what a
  /// reader of summary.json must know before trusting the numbers.
  void add_warning(const std::string& text);

  bool has(const std::string& key) const;
  const Entry* find(const std::string& key) const;
  double number(const std::string& key) const;  // NaN when absent or not numeric
  const std::vector<std::pair<std::string, Entry>>& entries() const { return entries_; }

  std::string to_json() const;  // non-finite numbers become null

  /// The run sets who is writing (a plugin's label, "sensor plugin 'name'")
  /// before each call into a plugin; a key written by two writers is an
  /// error naming both (SimulationError). nullptr: the kernel.
  void set_writer(const std::string* writer);

 private:
  inline static const std::string kKernelWriter = "the kernel";
  void put(const std::string& key, Entry value);
  std::vector<std::pair<std::string, Entry>> entries_;
  std::vector<std::string> writers_;  // who wrote each entry
  const std::string* writer_ = nullptr;
};

}  // namespace scincus
