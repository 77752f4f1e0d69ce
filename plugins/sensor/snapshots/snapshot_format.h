#pragma once
// The Scincus snapshot file (.scsnap): compact binary snapshots of the bodies
// and particles of a run, written by the `snapshots` sensor and read by
// `scincus render` (plugins/sensor/camera). Header-only and free of the
// kernel, so a reader needs nothing but this file. The layout is documented
// in plugins/sensor/snapshots/README.md; all numbers are little-endian.
//
//   file    = header frame*
//   header  = "SCSNAP01" u32:payload_bytes payload u64:fnv1a64(payload)
//   frame   = "SFRM"     u32:payload_bytes payload u64:fnv1a64(payload)
//
// Each record carries its own checksum, so a run stopped mid-write keeps
// every complete frame; a truncated last frame is reported and ignored.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace scincus::snapshots {

constexpr char kFileMagic[8] = {'S', 'C', 'S', 'N', 'A', 'P', '0', '1'};
constexpr char kFrameMagic[4] = {'S', 'F', 'R', 'M'};
constexpr std::uint32_t kVersion = 1;

inline std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

/// A body as drawn: shape (scincus::ShapeKind order: 0 sphere, 1 box,
/// 2 segment prism) and its dimensions in metres.
struct BodyInfo {
  std::string name;
  std::uint8_t shape = 0;
  std::uint8_t robot = 0;  // 1: one of the robot's bodies (RobotInfo::segments)
  double radius = 0, half[3] = {0, 0, 0}, length = 0, width = 0, height = 0, mass = 0;
};

struct Plane {
  double normal[3] = {0, 0, 1};
  double offset = 0;  // n . x = offset
};

/// What does not change during a run.
struct Header {
  std::uint32_t version = kVersion;
  std::string scene;
  std::vector<BodyInfo> bodies;
  std::vector<std::int32_t> robot_segments;  // body indices, head first
  double robot_length = 0, robot_width = 0, robot_height = 0, segment_length = 0;
  std::uint8_t has_gait = 0;
  double gait_frequency_hz = 0, gait_wavelengths = 1, gait_amplitude_rad = 0;
  std::uint8_t has_container = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  std::uint8_t floor = 0, side_x = 0, side_y = 0, lid = 0;
  double surface_z = NAN;  // levelled bed surface (NaN: none)
  double density = 0;
  std::vector<Plane> planes;  // rigid floors
  std::uint32_t joints = 0;
};

/// One instant. Particles are in id order (or carry their ids); radii are
/// stored when they change (the first frame, a new count) and otherwise
/// carried over from the previous frame by the reader.
struct Frame {
  std::uint32_t index = 0;
  double t = 0;
  std::vector<double> body_pose;   // 7 per body: x, y, z, qw, qx, qy, qz
  std::vector<float> joint_angle;  // rad, one per joint
  std::vector<float> x, y, z, r, speed;  // particles: m, m/s
  std::vector<std::int32_t> id;          // empty: particle i has id i
};

enum class Encoding : std::uint8_t { Float32 = 0, Quantized16 = 1 };

namespace detail {
struct Out {
  std::vector<char> b;
  void raw(const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    b.insert(b.end(), c, c + n);
  }
  template <class T>
  void put(T v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
};
struct In {
  const char* p;
  std::size_t n, at = 0;
  bool ok = true;
  bool raw(void* dst, std::size_t k) {
    if (!ok || at + k > n) return ok = false;
    std::memcpy(dst, p + at, k);
    at += k;
    return true;
  }
  template <class T>
  T get() {
    T v{};
    raw(&v, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint32_t k = get<std::uint32_t>();
    if (!ok || at + k > n) { ok = false; return {}; }
    std::string s(p + at, k);
    at += k;
    return s;
  }
};
inline bool write_record(std::FILE* f, const char* magic, std::size_t magic_len, const std::vector<char>& payload) {
  const std::uint32_t size = static_cast<std::uint32_t>(payload.size());
  const std::uint64_t sum = fnv1a64(payload.data(), payload.size());
  return std::fwrite(magic, 1, magic_len, f) == magic_len && std::fwrite(&size, 4, 1, f) == 1 &&
         std::fwrite(payload.data(), 1, payload.size(), f) == payload.size() && std::fwrite(&sum, 8, 1, f) == 1;
}
}  // namespace detail

inline std::vector<char> encode_header(const Header& h) {
  detail::Out o;
  o.put<std::uint32_t>(h.version);
  o.str(h.scene);
  o.put<std::uint32_t>(static_cast<std::uint32_t>(h.bodies.size()));
  for (const BodyInfo& b : h.bodies) {
    o.str(b.name);
    o.put(b.shape);
    o.put(b.robot);
    o.put<std::uint16_t>(0);
    o.put(b.radius);
    for (double v : b.half) o.put(v);
    o.put(b.length); o.put(b.width); o.put(b.height); o.put(b.mass);
  }
  o.put<std::uint32_t>(static_cast<std::uint32_t>(h.robot_segments.size()));
  for (std::int32_t s : h.robot_segments) o.put(s);
  o.put(h.robot_length); o.put(h.robot_width); o.put(h.robot_height); o.put(h.segment_length);
  o.put(h.has_gait); o.put(h.gait_frequency_hz); o.put(h.gait_wavelengths); o.put(h.gait_amplitude_rad);
  o.put(h.has_container);
  for (double v : h.lo) o.put(v);
  for (double v : h.hi) o.put(v);
  o.put(h.floor); o.put(h.side_x); o.put(h.side_y); o.put(h.lid);
  o.put(h.surface_z); o.put(h.density);
  o.put<std::uint32_t>(static_cast<std::uint32_t>(h.planes.size()));
  for (const Plane& p : h.planes) {
    for (double v : p.normal) o.put(v);
    o.put(p.offset);
  }
  o.put<std::uint32_t>(h.joints);
  return o.b;
}

inline bool decode_header(const std::vector<char>& payload, Header& h, std::string* why) {
  detail::In in{payload.data(), payload.size()};
  h = Header();
  h.version = in.get<std::uint32_t>();
  if (in.ok && h.version != kVersion) {
    if (why) *why = "snapshot format version " + std::to_string(h.version) + " (this reader knows " +
                    std::to_string(kVersion) + ")";
    return false;
  }
  h.scene = in.str();
  const std::uint32_t nb = in.get<std::uint32_t>();
  for (std::uint32_t i = 0; in.ok && i < nb; ++i) {
    BodyInfo b;
    b.name = in.str();
    b.shape = in.get<std::uint8_t>();
    b.robot = in.get<std::uint8_t>();
    in.get<std::uint16_t>();
    b.radius = in.get<double>();
    for (double& v : b.half) v = in.get<double>();
    b.length = in.get<double>(); b.width = in.get<double>(); b.height = in.get<double>(); b.mass = in.get<double>();
    h.bodies.push_back(b);
  }
  const std::uint32_t ns = in.get<std::uint32_t>();
  for (std::uint32_t i = 0; in.ok && i < ns; ++i) h.robot_segments.push_back(in.get<std::int32_t>());
  h.robot_length = in.get<double>(); h.robot_width = in.get<double>(); h.robot_height = in.get<double>();
  h.segment_length = in.get<double>();
  h.has_gait = in.get<std::uint8_t>();
  h.gait_frequency_hz = in.get<double>(); h.gait_wavelengths = in.get<double>(); h.gait_amplitude_rad = in.get<double>();
  h.has_container = in.get<std::uint8_t>();
  for (double& v : h.lo) v = in.get<double>();
  for (double& v : h.hi) v = in.get<double>();
  h.floor = in.get<std::uint8_t>(); h.side_x = in.get<std::uint8_t>(); h.side_y = in.get<std::uint8_t>();
  h.lid = in.get<std::uint8_t>();
  h.surface_z = in.get<double>(); h.density = in.get<double>();
  const std::uint32_t np = in.get<std::uint32_t>();
  for (std::uint32_t i = 0; in.ok && i < np; ++i) {
    Plane p;
    for (double& v : p.normal) v = in.get<double>();
    p.offset = in.get<double>();
    h.planes.push_back(p);
  }
  h.joints = in.get<std::uint32_t>();
  if (!in.ok && why) *why = "the header is shorter than its contents";
  return in.ok;
}

/// Encodes one frame. `prev_count` is the particle count of the previous
/// frame written (-1 for the first): radii are stored when it differs.
inline std::vector<char> encode_frame(const Frame& f, const Header& h, Encoding enc, long long prev_count) {
  detail::Out o;
  const std::size_t n = f.x.size();
  o.put<std::uint32_t>(f.index);
  o.put(f.t);
  for (std::size_t i = 0; i < h.bodies.size() * 7; ++i) o.put(i < f.body_pose.size() ? f.body_pose[i] : 0.0);
  for (std::uint32_t j = 0; j < h.joints; ++j) o.put<float>(j < f.joint_angle.size() ? f.joint_angle[j] : 0.f);
  o.put<std::uint32_t>(static_cast<std::uint32_t>(n));
  const bool radii = static_cast<long long>(n) != prev_count;
  const bool ids = !f.id.empty();
  o.put(static_cast<std::uint8_t>(enc));
  o.put<std::uint8_t>(radii);
  o.put<std::uint8_t>(ids);
  o.put<std::uint8_t>(!f.speed.empty());
  const std::vector<float>* comp[3] = {&f.x, &f.y, &f.z};
  if (enc == Encoding::Quantized16) {
    double lo[3], scale[3];
    for (int k = 0; k < 3; ++k) {
      float a = n ? (*comp[k])[0] : 0.f, b = a;
      for (float v : *comp[k]) { a = std::min(a, v); b = std::max(b, v); }
      lo[k] = a;
      scale[k] = b > a ? (static_cast<double>(b) - a) / 65535.0 : 1.0;
      o.put(lo[k]);
      o.put(scale[k]);
    }
    float smax = 0;
    for (float v : f.speed) smax = std::max(smax, v);
    const double sscale = smax > 0 ? smax / 65535.0 : 1.0;
    o.put(sscale);
    for (int k = 0; k < 3; ++k)
      for (float v : *comp[k])
        o.put<std::uint16_t>(static_cast<std::uint16_t>(std::lround(std::min(65535.0, std::max(0.0, (v - lo[k]) / scale[k])))));
    for (float v : f.speed)
      o.put<std::uint16_t>(static_cast<std::uint16_t>(std::lround(std::min(65535.0, std::max(0.0, v / sscale)))));
  } else {
    for (int k = 0; k < 3; ++k) o.raw(comp[k]->data(), n * sizeof(float));
    o.raw(f.speed.data(), f.speed.size() * sizeof(float));
  }
  if (radii) o.raw(f.r.data(), n * sizeof(float));
  if (ids) o.raw(f.id.data(), n * sizeof(std::int32_t));
  return o.b;
}

/// Decodes a frame; `f.r` must hold the previous frame's radii (Reader does
/// that) and is kept unless the frame stores its own.
inline bool decode_frame(const std::vector<char>& payload, const Header& h, Frame& f, std::string* why) {
  detail::In in{payload.data(), payload.size()};
  f.index = in.get<std::uint32_t>();
  f.t = in.get<double>();
  f.body_pose.resize(h.bodies.size() * 7);
  for (double& v : f.body_pose) v = in.get<double>();
  f.joint_angle.resize(h.joints);
  for (float& v : f.joint_angle) v = in.get<float>();
  const std::uint32_t n = in.get<std::uint32_t>();
  const Encoding enc = static_cast<Encoding>(in.get<std::uint8_t>());
  const bool radii = in.get<std::uint8_t>(), ids = in.get<std::uint8_t>(), speed = in.get<std::uint8_t>();
  if (!in.ok) { if (why) *why = "frame too short"; return false; }
  // Guard the sizes before allocating: every particle takes at least 6 bytes.
  if (static_cast<std::size_t>(n) * 6 > payload.size()) { if (why) *why = "particle count exceeds the frame"; return false; }
  std::vector<float>* comp[3] = {&f.x, &f.y, &f.z};
  for (auto* c : comp) c->resize(n);
  f.speed.assign(speed ? n : 0, 0.f);
  if (enc == Encoding::Quantized16) {
    double lo[3], scale[3];
    for (int k = 0; k < 3; ++k) { lo[k] = in.get<double>(); scale[k] = in.get<double>(); }
    const double sscale = in.get<double>();
    std::vector<std::uint16_t> q(n);
    for (int k = 0; k < 3; ++k) {
      in.raw(q.data(), n * 2);
      for (std::uint32_t i = 0; i < n && in.ok; ++i) (*comp[k])[i] = static_cast<float>(lo[k] + q[i] * scale[k]);
    }
    if (speed) {
      in.raw(q.data(), n * 2);
      for (std::uint32_t i = 0; i < n && in.ok; ++i) f.speed[i] = static_cast<float>(q[i] * sscale);
    }
  } else if (enc == Encoding::Float32) {
    for (auto* c : comp) in.raw(c->data(), n * sizeof(float));
    if (speed) in.raw(f.speed.data(), n * sizeof(float));
  } else {
    if (why) *why = "unknown particle encoding " + std::to_string(static_cast<int>(enc));
    return false;
  }
  if (radii) {
    f.r.resize(n);
    in.raw(f.r.data(), n * sizeof(float));
  } else if (f.r.size() != n) {
    if (why) *why = "frame has no radii and its particle count differs from the previous frame's";
    return false;
  }
  if (ids) {
    f.id.resize(n);
    in.raw(f.id.data(), n * sizeof(std::int32_t));
  } else {
    f.id.clear();
  }
  if (!in.ok && why) *why = "frame shorter than its contents";
  return in.ok;
}

class Writer {
 public:
  ~Writer() { close(); }
  bool open(const std::string& path, const Header& h, std::string* why) {
    header_ = h;
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) { if (why) *why = "cannot write " + path; return false; }
    const bool ok = detail::write_record(file_, kFileMagic, 8, encode_header(h));
    std::fflush(file_);
    if (!ok && why) *why = "cannot write " + path;
    return ok;
  }
  bool write(const Frame& f, Encoding enc) {
    if (!file_) return false;
    const bool ok = detail::write_record(file_, kFrameMagic, 4, encode_frame(f, header_, enc, prev_count_));
    prev_count_ = static_cast<long long>(f.x.size());
    std::fflush(file_);  // a crash keeps every frame written so far
    return ok;
  }
  void close() {
    if (file_) std::fclose(file_);
    file_ = nullptr;
  }

 private:
  Header header_;
  std::FILE* file_ = nullptr;
  long long prev_count_ = -1;
};

class Reader {
 public:
  ~Reader() { if (file_) std::fclose(file_); }
  /// Opens and checks the header. `why` explains a failure.
  bool open(const std::string& path, std::string* why) {
    path_ = path;
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) { if (why) *why = "cannot open " + path; return false; }
    char magic[8];
    if (std::fread(magic, 1, 8, file_) != 8 || std::memcmp(magic, kFileMagic, 8) != 0) {
      if (why) *why = path + " is not a Scincus snapshot file (bad magic)";
      return false;
    }
    std::vector<char> payload;
    if (!read_payload(payload, why)) return false;
    if (!decode_header(payload, header_, why)) { if (why) *why = path + ": " + *why; return false; }
    return true;
  }
  const Header& header() const { return header_; }
  /// Next frame: true on success; false at the end (why empty) or on an
  /// error (why says which: a checksum mismatch, a truncated frame).
  bool next(Frame& f, std::string* why) {
    if (why) why->clear();
    char magic[4];
    const std::size_t got = std::fread(magic, 1, 4, file_);
    if (got == 0) return false;
    if (got != 4 || std::memcmp(magic, kFrameMagic, 4) != 0) {
      if (why) *why = path_ + ": frame " + std::to_string(frames_) + ": bad frame marker";
      return false;
    }
    std::vector<char> payload;
    if (!read_payload(payload, why)) return false;
    f.r = last_r_;  // radii carry over from the previous frame unless this one stores them
    if (!decode_frame(payload, header_, f, why)) {
      if (why) *why = path_ + ": frame " + std::to_string(frames_) + ": " + *why;
      return false;
    }
    last_r_ = f.r;
    ++frames_;
    return true;
  }

 private:
  bool read_payload(std::vector<char>& payload, std::string* why) {
    std::uint32_t size = 0;
    std::uint64_t sum = 0;
    if (std::fread(&size, 4, 1, file_) != 1) { if (why) *why = path_ + ": truncated record"; return false; }
    payload.resize(size);
    if (std::fread(payload.data(), 1, size, file_) != size || std::fread(&sum, 8, 1, file_) != 1) {
      if (why) *why = path_ + ": record " + std::to_string(frames_) + " is truncated (the run stopped while writing it?)";
      return false;
    }
    if (fnv1a64(payload.data(), payload.size()) != sum) {
      if (why) *why = path_ + ": checksum mismatch in record " + std::to_string(frames_) + " (the file is damaged)";
      return false;
    }
    return true;
  }
  std::string path_;
  std::FILE* file_ = nullptr;
  Header header_;
  std::vector<float> last_r_;
  long long frames_ = 0;
};

}  // namespace scincus::snapshots
