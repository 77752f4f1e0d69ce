#include "scincus/interop/pvd.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scincus/interop/atomic_file.h"

namespace scincus::interop {

namespace {

// The value of attribute `name` in the element text `e` ("" when absent).
std::string attribute(const std::string& e, const std::string& name) {
  std::size_t at = 0;
  while ((at = e.find(name, at)) != std::string::npos) {
    const bool starts = at == 0 || e[at - 1] == ' ' || e[at - 1] == '\t' || e[at - 1] == '\n';
    std::size_t k = at + name.size();
    while (k < e.size() && e[k] == ' ') ++k;
    if (starts && k < e.size() && e[k] == '=') {
      ++k;
      while (k < e.size() && e[k] == ' ') ++k;
      if (k < e.size() && (e[k] == '"' || e[k] == '\'')) {
        const std::size_t end = e.find(e[k], k + 1);
        if (end != std::string::npos) return e.substr(k + 1, end - k - 1);
      }
    }
    at += name.size();
  }
  return "";
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '&' ? "&amp;" : c == '"' ? "&quot;" : c == '<' ? "&lt;" : std::string(1, c);
  return o;
}

std::string xml_unescape(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      o += s[i];
      continue;
    }
    const std::size_t end = s.find(';', i);
    const std::string ent = end == std::string::npos ? "" : s.substr(i + 1, end - i - 1);
    const char c = ent == "amp"    ? '&'
                   : ent == "quot" ? '"'
                   : ent == "lt"   ? '<'
                   : ent == "gt"   ? '>'
                   : ent == "apos" ? '\''
                                   : 0;
    if (!c) {
      o += s[i];
      continue;
    }
    o += c;
    i = end;
  }
  return o;
}

}  // namespace

std::string PvdCollection::text(const std::vector<Entry>& entries) {
  std::string t =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  char time[40];
  for (const Entry& e : entries) {
    std::snprintf(time, sizeof time, "%.17g", e.time_s);  // round-trips exactly
    t += std::string("    <DataSet timestep=\"") + time + "\" group=\"\" part=\"0\" file=\"" + xml_escape(e.file) +
         "\"/>\n";
  }
  t += "  </Collection>\n</VTKFile>\n";
  return t;
}

std::vector<PvdCollection::Entry> PvdCollection::parse(const std::string& text) {
  std::vector<Entry> out;
  std::size_t at = 0;
  while ((at = text.find("<DataSet", at)) != std::string::npos) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) break;
    const std::string e = text.substr(at, end - at);
    const std::string file = attribute(e, "file"), time = attribute(e, "timestep");
    if (!file.empty()) out.push_back({std::strtod(time.c_str(), nullptr), xml_unescape(file)});
    at = end;
  }
  return out;
}

std::size_t PvdCollection::keep_existing(std::size_t frames) {
  std::ifstream in(path_);
  std::stringstream s;
  s << in.rdbuf();
  entries_ = parse(s.str());
  if (entries_.size() > frames) entries_.resize(frames);
  return entries_.size();
}

void PvdCollection::add(double time_s, const std::string& file) {
  entries_.push_back({time_s, file});
  write_file_atomically(path_, text(entries_));
}

}  // namespace scincus::interop
