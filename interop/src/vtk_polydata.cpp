#include "scincus/interop/vtk_polydata.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "scincus/interop/atomic_file.h"

// The arrays are copied byte for byte: the files are little-endian.
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "scincus_interop writes little-endian files by copying memory: a big-endian host needs byte swapping here"
#endif

namespace scincus::interop {

namespace {

template <class T>
std::vector<char> raw_bytes(const T* values, std::size_t n) {
  std::vector<char> b(n * sizeof(T));
  if (n) std::memcpy(b.data(), values, b.size());
  return b;
}

VtkArray make(const std::string& name, VtkType type, int components, std::size_t values, std::vector<char> bytes) {
  if (components < 1 || values % components != 0)
    throw std::invalid_argument("VTK array '" + name + "': " + std::to_string(values) + " values are not tuples of " +
                                std::to_string(components));
  VtkArray a;
  a.name = name;
  a.type = type;
  a.components = components;
  a.tuples = values / components;
  a.bytes = std::move(bytes);
  return a;
}

// XML attribute text: names are the project's own, but a body name may hold anything.
std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

struct Block {
  const std::vector<char>* bytes;
};

// Appends the XML element of one appended array and queues its bytes.
void array_element(std::string& xml, std::vector<Block>& blocks, std::uint64_t& offset, const VtkArray& a,
                   const char* indent, bool name = true) {
  char head[160];
  const bool is_string = a.type == VtkType::String;
  std::snprintf(head, sizeof head, "%s<%s type=\"%s\"", indent, is_string ? "Array" : "DataArray",
                vtk_type_name(a.type));
  xml += head;
  if (name) xml += " Name=\"" + xml_escape(a.name) + "\"";
  char tail[160];
  std::snprintf(tail, sizeof tail,
                " NumberOfComponents=\"%d\" NumberOfTuples=\"%zu\" format=\"appended\" offset=\"%llu\"/>\n",
                a.components, a.tuples, static_cast<unsigned long long>(offset));
  xml += tail;
  blocks.push_back({&a.bytes});
  offset += sizeof(std::uint64_t) + a.bytes.size();
}

void check_tuples(const std::vector<VtkArray>& arrays, std::size_t expected, const char* where) {
  for (const VtkArray& a : arrays)
    if (a.tuples != expected)
      throw std::invalid_argument(std::string("VTK ") + where + " array '" + a.name + "' has " +
                                  std::to_string(a.tuples) + " tuples, the piece " + std::to_string(expected));
}

}  // namespace

const char* vtk_type_name(VtkType type) {
  switch (type) {
    case VtkType::Int32:
      return "Int32";
    case VtkType::Float32:
      return "Float32";
    case VtkType::Float64:
      return "Float64";
    case VtkType::String:
      return "String";
  }
  return "Float64";
}

VtkArray vtk_float64(const std::string& name, int components, const std::vector<double>& values) {
  return make(name, VtkType::Float64, components, values.size(), raw_bytes(values.data(), values.size()));
}

VtkArray vtk_float32(const std::string& name, int components, const std::vector<double>& values) {
  std::vector<float> f(values.begin(), values.end());
  return make(name, VtkType::Float32, components, values.size(), raw_bytes(f.data(), f.size()));
}

VtkArray vtk_int32(const std::string& name, int components, const std::vector<std::int32_t>& values) {
  return make(name, VtkType::Int32, components, values.size(), raw_bytes(values.data(), values.size()));
}

VtkArray vtk_strings(const std::string& name, const std::vector<std::string>& values) {
  std::vector<char> b;
  for (const std::string& v : values) {
    b.insert(b.end(), v.begin(), v.end());
    b.push_back('\0');
  }
  return make(name, VtkType::String, 1, values.size(), std::move(b));
}

VtkArray vtk_vectors(const std::string& name, VtkType type, const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z) {
  if (y.size() != x.size() || z.size() != x.size())
    throw std::invalid_argument("VTK array '" + name + "': components of unequal length");
  std::vector<double> v(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    v[3 * i] = x[i];
    v[3 * i + 1] = y[i];
    v[3 * i + 2] = z[i];
  }
  return type == VtkType::Float32 ? vtk_float32(name, 3, v) : vtk_float64(name, 3, v);
}

std::vector<char> encode_vtp(const VtkPolyData& d) {
  if (d.points.size() % 3 != 0) throw std::invalid_argument("VTK points: not 3 coordinates per point");
  if (d.triangles.size() % 3 != 0) throw std::invalid_argument("VTK triangles: not 3 indices per triangle");
  const std::size_t np = d.point_count(), nverts = d.vertex_per_point ? np : 0, ntri = d.triangles.size() / 3;
  for (std::int32_t k : d.triangles)
    if (k < 0 || static_cast<std::size_t>(k) >= np)
      throw std::invalid_argument("VTK triangles: point index out of range");
  check_tuples(d.point_data, np, "point data");
  check_tuples(d.cell_data, d.cell_count(), "cell data");

  // Cell arrays: connectivity and the end offset of each cell into it.
  VtkArray points = vtk_float64("Points", 3, d.points);
  std::vector<std::int32_t> vconn(nverts), voff(nverts), toff(ntri);
  for (std::size_t i = 0; i < nverts; ++i) {
    vconn[i] = static_cast<std::int32_t>(i);
    voff[i] = static_cast<std::int32_t>(i + 1);
  }
  for (std::size_t t = 0; t < ntri; ++t) toff[t] = static_cast<std::int32_t>(3 * (t + 1));
  const VtkArray vconn_a = vtk_int32("connectivity", 1, vconn), voff_a = vtk_int32("offsets", 1, voff);
  const VtkArray tconn_a = vtk_int32("connectivity", 1, d.triangles), toff_a = vtk_int32("offsets", 1, toff);
  std::vector<VtkArray> field = d.field_data;
  if (!std::isnan(d.time_s)) field.insert(field.begin(), vtk_float64("TimeValue", 1, {d.time_s}));

  std::string xml;
  std::vector<Block> blocks;
  std::uint64_t offset = 0;
  xml +=
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n";
  if (!field.empty()) {
    xml += "    <FieldData>\n";
    for (const VtkArray& a : field) array_element(xml, blocks, offset, a, "      ");
    xml += "    </FieldData>\n";
  }
  char piece[256];
  std::snprintf(piece, sizeof piece,
                "    <Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
                "NumberOfPolys=\"%zu\">\n",
                np, nverts, ntri);
  xml += piece;
  auto data_section = [&](const char* tag, const std::vector<VtkArray>& arrays) {
    if (arrays.empty()) return;
    xml += std::string("      <") + tag + ">\n";
    for (const VtkArray& a : arrays) array_element(xml, blocks, offset, a, "        ");
    xml += std::string("      </") + tag + ">\n";
  };
  data_section("PointData", d.point_data);
  data_section("CellData", d.cell_data);
  xml += "      <Points>\n";
  array_element(xml, blocks, offset, points, "        ", false);
  xml += "      </Points>\n";
  if (nverts) {
    xml += "      <Verts>\n";
    array_element(xml, blocks, offset, vconn_a, "        ");
    array_element(xml, blocks, offset, voff_a, "        ");
    xml += "      </Verts>\n";
  }
  if (ntri) {
    xml += "      <Polys>\n";
    array_element(xml, blocks, offset, tconn_a, "        ");
    array_element(xml, blocks, offset, toff_a, "        ");
    xml += "      </Polys>\n";
  }
  xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";

  std::vector<char> out(xml.begin(), xml.end());
  out.reserve(out.size() + offset + 64);
  for (const Block& b : blocks) {
    const std::uint64_t n = b.bytes->size();
    const char* p = reinterpret_cast<const char*>(&n);
    out.insert(out.end(), p, p + sizeof n);
    out.insert(out.end(), b.bytes->begin(), b.bytes->end());
  }
  const std::string end = "\n  </AppendedData>\n</VTKFile>\n";
  out.insert(out.end(), end.begin(), end.end());
  return out;
}

void write_vtp(const std::string& path, const VtkPolyData& data) {
  const std::vector<char> bytes = encode_vtp(data);
  write_file_atomically(path, bytes.data(), bytes.size());
}

}  // namespace scincus::interop
