#include "scincus/summary.h"

#include "scincus/error.h"
#include "scincus/json_text.h"
#include "scincus/number_text.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

namespace scincus {

void Summary::put(const std::string& key, Entry value) {
  const std::string& writer = writer_ ? *writer_ : kKernelWriter;
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].first != key) continue;
    // Two plugins writing one key would silently keep whichever came last.
    if (writers_[i] != writer)
      throw SimulationError("summary key '" + key + "' is written by both " + writers_[i] + " and " + writer +
                            ": give one of them another name or turn it off");
    entries_[i].second = std::move(value);
    return;
  }
  entries_.emplace_back(key, std::move(value));
  writers_.push_back(writer);
}

void Summary::set_writer(const std::string* writer) { writer_ = writer; }

void Summary::set(const std::string& key, double value) { put(key, value); }
void Summary::set(const std::string& key, long long value) { put(key, value); }
void Summary::set(const std::string& key, bool value) { put(key, value); }
void Summary::set(const std::string& key, const std::string& value) { put(key, value); }
void Summary::set(const std::string& key, const std::vector<double>& values) { put(key, values); }
void Summary::set(const std::string& key, const std::vector<std::string>& values) { put(key, values); }

void Summary::add_warning(const std::string& text) {
  for (auto& kv : entries_) {
    if (kv.first != "warnings") continue;
    if (auto* list = std::get_if<std::vector<std::string>>(&kv.second)) {
      list->push_back(text);
      return;
    }
  }
  entries_.emplace_back("warnings", std::vector<std::string>{text});
  writers_.push_back(kKernelWriter);  // a list every plugin appends to
}

const Summary::Entry* Summary::find(const std::string& key) const {
  for (const auto& kv : entries_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}
bool Summary::has(const std::string& key) const { return find(key) != nullptr; }

double Summary::number(const std::string& key) const {
  const Entry* e = find(key);
  if (!e) return NAN;
  if (auto d = std::get_if<double>(e)) return *d;
  if (auto i = std::get_if<long long>(e)) return static_cast<double>(*i);
  return NAN;
}

std::string json_number_text(double v) { return std::isfinite(v) ? shortest_number_text(v) : "null"; }
std::string json_quote(const std::string& s) { return nlohmann::json(s).dump(); }

std::string Summary::to_json() const {
  // One key per line in the order the run wrote them (lists on their key's
  // line, so a summary reads top to bottom); numbers as the shortest text
  // that reads back exactly; NaN and infinities as null.
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  std::string out = "{\n";
  for (size_t i = 0; i < entries_.size(); ++i) {
    const auto& [key, entry] = entries_[i];
    nlohmann::json value;
    if (auto d = std::get_if<double>(&entry)) value = number(*d);
    else if (auto n = std::get_if<long long>(&entry)) value = *n;
    else if (auto b = std::get_if<bool>(&entry)) value = *b;
    else if (auto s = std::get_if<std::string>(&entry)) value = *s;
    else if (auto l = std::get_if<std::vector<double>>(&entry)) {
      value = nlohmann::json::array();
      for (double x : *l) value.push_back(number(x));
    } else if (auto t = std::get_if<std::vector<std::string>>(&entry)) {
      value = *t;
    }
    out += "  " + nlohmann::json(key).dump() + ": " + value.dump() + (i + 1 < entries_.size() ? ",\n" : "\n");
  }
  return out + "}\n";
}

}  // namespace scincus
