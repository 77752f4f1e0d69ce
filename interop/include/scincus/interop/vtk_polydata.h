#pragma once
// VTK XML PolyData files (.vtp), binary: ParaView, VisIt and VTK's own
// readers open them. Every array is stored in one appended block
// (<AppendedData encoding="raw">), each as a UInt64 byte count followed by
// its raw little-endian values (header_type="UInt64": no 4 GB limit, no
// base64); the XML part before it holds each array's name, type, component
// count and offset into the block. The time goes in as the FieldData array
// `TimeValue` (Float64, one tuple), which ParaView reads as the frame's time.
//
// Layout reference: VTK's "VTK File Formats" (XML, appended data).
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace scincus::interop {

enum class VtkType { Int32, Float32, Float64, String };

/// The name VTK's XML files give a type ("Int32", "Float64", "String").
const char* vtk_type_name(VtkType type);

/// One named array of `tuples` tuples of `components` values, as the bytes
/// written to the file (String: each value's characters then a 0 byte).
struct VtkArray {
  std::string name;
  VtkType type = VtkType::Float64;
  int components = 1;
  std::size_t tuples = 0;
  std::vector<char> bytes;
};

/// `values` hold components * tuples numbers, tuple after tuple.
VtkArray vtk_float64(const std::string& name, int components, const std::vector<double>& values);
/// Narrowed to 32 bits: half the size, ~7 significant digits.
VtkArray vtk_float32(const std::string& name, int components, const std::vector<double>& values);
VtkArray vtk_int32(const std::string& name, int components, const std::vector<std::int32_t>& values);
VtkArray vtk_strings(const std::string& name, const std::vector<std::string>& values);
/// x, y, z interleaved into one 3-component array (Float32 or Float64).
VtkArray vtk_vectors(const std::string& name, VtkType type, const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& z);

/// One PolyData piece. Cells are, in VTK's order, one vertex per point
/// (`vertex_per_point`: what makes particles visible as points) and then
/// the triangles; cell data hold one tuple per cell in that order.
struct VtkPolyData {
  double time_s = NAN;         // FieldData TimeValue (left out when NaN)
  std::vector<double> points;  // x, y, z per point (m)
  bool vertex_per_point = false;
  std::vector<std::int32_t> triangles;  // 3 point indices each, counter-clockwise seen from outside
  std::vector<VtkArray> field_data, point_data, cell_data;
  std::size_t point_count() const { return points.size() / 3; }
  std::size_t cell_count() const { return (vertex_per_point ? point_count() : 0) + triangles.size() / 3; }
};

/// The file's bytes. Throws std::invalid_argument when an array's length
/// does not fit the piece (a point array without one tuple per point...).
std::vector<char> encode_vtp(const VtkPolyData& data);

/// Writes encode_vtp(data) to `path` atomically (write_file_atomically).
void write_vtp(const std::string& path, const VtkPolyData& data);

}  // namespace scincus::interop
