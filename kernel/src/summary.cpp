#include "scincus/summary.h"

#include "scincus/error.h"
#include "scincus/json_text.h"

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

std::string json_number_text(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string Summary::to_json() const {
  std::string out = "{\n";
  for (size_t i = 0; i < entries_.size(); ++i) {
    const auto& [key, entry] = entries_[i];
    out += "  " + json_quote(key) + ": ";
    if (auto d = std::get_if<double>(&entry)) out += json_number_text(*d);
    else if (auto n = std::get_if<long long>(&entry)) out += std::to_string(*n);
    else if (auto b = std::get_if<bool>(&entry)) out += *b ? "true" : "false";
    else if (auto s = std::get_if<std::string>(&entry)) out += json_quote(*s);
    else if (auto l = std::get_if<std::vector<double>>(&entry)) {
      out += "[";
      for (size_t j = 0; j < l->size(); ++j) out += (j ? ", " : "") + json_number_text((*l)[j]);
      out += "]";
    } else if (auto t = std::get_if<std::vector<std::string>>(&entry)) {
      out += "[";
      for (size_t j = 0; j < t->size(); ++j) out += (j ? ", " : "") + json_quote((*t)[j]);
      out += "]";
    }
    out += i + 1 < entries_.size() ? ",\n" : "\n";
  }
  return out + "}\n";
}

}  // namespace scincus
