#pragma once
// A small reader of the .vtp files scincus_interop writes (binary, appended
// raw data, UInt64 block headers), written apart from the writer so that the
// tests check the file itself: the XML's offsets, each block's byte count,
// the values. Header-only, for the tests of interop, the dem plugin and
// `scincus export`.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace scincus::test {

struct VtpArray {
  std::string section;  // FieldData, PointData, CellData, Points, Verts, Polys
  std::string name, type;
  int components = 1;
  long long tuples = -1;  // NumberOfTuples when given
  std::uint64_t offset = 0;
  std::uint64_t block_bytes = 0;  // the block's UInt64 header
  std::vector<char> bytes;
};

struct VtpFile {
  std::string xml;              // everything before the appended data
  std::string root_attributes;  // of <VTKFile ...>
  long long points = -1, verts = -1, polys = -1;
  std::vector<VtpArray> arrays;
  std::uint64_t appended_bytes = 0;  // from '_' to the closing tag, both excluded

  const VtpArray* find(const std::string& section, const std::string& name) const {
    for (const VtpArray& a : arrays)
      if (a.section == section && a.name == name) return &a;
    return nullptr;
  }
  template <class T>
  std::vector<T> values(const std::string& section, const std::string& name) const {
    const VtpArray* a = find(section, name);
    if (!a) return {};
    std::vector<T> v(a->bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), a->bytes.data(), v.size() * sizeof(T));
    return v;
  }
  std::vector<std::string> strings(const std::string& section, const std::string& name) const {
    std::vector<std::string> out;
    const VtpArray* a = find(section, name);
    if (!a) return out;
    std::string cur;
    for (char c : a->bytes) {
      if (c == '\0') {
        out.push_back(cur);
        cur.clear();
      } else
        cur += c;
    }
    return out;
  }
};

inline std::string vtp_attribute(const std::string& element, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = element.find(key);
  if (at == std::string::npos) return "";
  const auto end = element.find('"', at + key.size());
  return element.substr(at + key.size(), end - at - key.size());
}

/// Reads `path`; false with `why` on anything malformed.
inline bool read_vtp(const std::string& path, VtpFile& f, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  const std::string open = "<AppendedData encoding=\"raw\">";
  const auto ad = s.find(open);
  if (ad == std::string::npos) {
    *why = "no raw appended data";
    return false;
  }
  const auto underscore = s.find('_', ad + open.size());
  if (underscore == std::string::npos) {
    *why = "no '_' before the appended data";
    return false;
  }
  const std::size_t data = underscore + 1;
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  if (s.size() < data + tail.size() || s.compare(s.size() - tail.size(), tail.size(), tail) != 0) {
    *why = "the file does not end with </AppendedData></VTKFile>";
    return false;
  }
  f = VtpFile();
  f.appended_bytes = s.size() - tail.size() - data;
  f.xml = s.substr(0, ad);
  const auto root = f.xml.find("<VTKFile");
  f.root_attributes = f.xml.substr(root, f.xml.find('>', root) - root);
  const auto piece_at = f.xml.find("<Piece");
  if (piece_at != std::string::npos) {
    const std::string piece = f.xml.substr(piece_at, f.xml.find('>', piece_at) - piece_at);
    f.points = std::atoll(vtp_attribute(piece, "NumberOfPoints").c_str());
    f.verts = std::atoll(vtp_attribute(piece, "NumberOfVerts").c_str());
    f.polys = std::atoll(vtp_attribute(piece, "NumberOfPolys").c_str());
  }
  std::string section;
  std::size_t at = 0;
  while ((at = f.xml.find('<', at)) != std::string::npos) {
    const auto end = f.xml.find('>', at);
    const std::string e = f.xml.substr(at, end - at);
    at = end;
    for (const char* sec : {"FieldData", "PointData", "CellData", "Points", "Verts", "Polys"})
      if (e == std::string("<") + sec || e.rfind(std::string("<") + sec + " ", 0) == 0) section = sec;
    if (e.rfind("<DataArray ", 0) != 0 && e.rfind("<Array ", 0) != 0) continue;
    VtpArray a;
    a.section = section;
    a.name = vtp_attribute(e, "Name");
    a.type = vtp_attribute(e, "type");
    const std::string comps = vtp_attribute(e, "NumberOfComponents"), tuples = vtp_attribute(e, "NumberOfTuples");
    a.components = comps.empty() ? 1 : std::atoi(comps.c_str());
    a.tuples = tuples.empty() ? -1 : std::atoll(tuples.c_str());
    if (vtp_attribute(e, "format") != "appended") {
      *why = "array " + a.name + " is not appended";
      return false;
    }
    a.offset = std::strtoull(vtp_attribute(e, "offset").c_str(), nullptr, 10);
    if (a.offset + 8 > f.appended_bytes) {
      *why = "array " + a.name + ": offset past the data";
      return false;
    }
    std::memcpy(&a.block_bytes, s.data() + data + a.offset, 8);
    if (a.offset + 8 + a.block_bytes > f.appended_bytes) {
      *why = "array " + a.name + ": block past the data";
      return false;
    }
    a.bytes.assign(s.begin() + data + a.offset + 8, s.begin() + data + a.offset + 8 + a.block_bytes);
    f.arrays.push_back(a);
  }
  return true;
}

}  // namespace scincus::test
