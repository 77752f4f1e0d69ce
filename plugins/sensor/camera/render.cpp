// The offscreen renderer (see render.h). OpenGL through OSMesa only: never
// link libGL or GLU next to it (the image comes out black without an error).
#define GL_GLEXT_PROTOTYPES 1
#include "render.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <fcntl.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl2.h>
#include <png.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <scincus/locomotion/swim.h>

namespace scincus::render {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ---- small vector and matrix helpers (column-major, OpenGL order) ----------
struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 v3(const double* p) { return {p[0], p[1], p[2]}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 normalize(V3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1.0 / n) * a : a;
}

void look_at(V3 eye, V3 target, V3 up, float* m) {
  const V3 f = normalize(target - eye);
  V3 s = cross(f, up);
  if (dot(s, s) < 1e-12) s = cross(f, V3{0, 1, 0});
  s = normalize(s);
  const V3 u = cross(s, f);
  const double r[16] = {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0,
                        -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
  for (int i = 0; i < 16; ++i) m[i] = static_cast<float>(r[i]);
}

void ortho(double l, double r, double b, double t, double n, double f, float* m) {
  std::fill(m, m + 16, 0.f);
  m[0] = static_cast<float>(2 / (r - l));
  m[5] = static_cast<float>(2 / (t - b));
  m[10] = static_cast<float>(-2 / (f - n));
  m[12] = static_cast<float>(-(r + l) / (r - l));
  m[13] = static_cast<float>(-(t + b) / (t - b));
  m[14] = static_cast<float>(-(f + n) / (f - n));
  m[15] = 1;
}

void perspective(double fovy_rad, double aspect, double n, double f, float* m) {
  std::fill(m, m + 16, 0.f);
  const double c = 1.0 / std::tan(0.5 * fovy_rad);
  m[0] = static_cast<float>(c / aspect);
  m[5] = static_cast<float>(c);
  m[10] = static_cast<float>((f + n) / (n - f));
  m[11] = -1;
  m[14] = static_cast<float>(2 * f * n / (n - f));
}

void mul4(const float* m, const double* v, double* out) {
  for (int r = 0; r < 4; ++r) out[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
}

// Body orientation quaternion (w, x, y, z) applied to a local vector.
V3 rotate(const double* q, V3 v) {
  const double w = q[0];
  const V3 u{q[1], q[2], q[3]};
  const V3 t = 2.0 * cross(u, v);
  return v + w * t + cross(u, t);
}

// ---- colours ------------------------------------------------------------------
// Viridis, as a 7-stop piecewise-linear table (close enough for a teaching image).
RGB viridis(double s) {
  static const float k[7][3] = {{0.267f, 0.005f, 0.329f}, {0.267f, 0.223f, 0.513f}, {0.190f, 0.407f, 0.556f},
                                {0.128f, 0.567f, 0.551f}, {0.208f, 0.718f, 0.473f}, {0.565f, 0.843f, 0.262f},
                                {0.993f, 0.906f, 0.144f}};
  s = std::min(1.0, std::max(0.0, s)) * 6.0;
  const int i = std::min(5, static_cast<int>(s));
  const float w = static_cast<float>(s - i);
  return {k[i][0] + w * (k[i + 1][0] - k[i][0]), k[i][1] + w * (k[i + 1][1] - k[i][1]),
          k[i][2] + w * (k[i + 1][2] - k[i][2])};
}
// Speed: dark sand at rest to hot orange-white when moving.
RGB heat(double s) {
  static const float k[4][3] = {{0.30f, 0.27f, 0.24f}, {0.70f, 0.25f, 0.10f}, {0.98f, 0.62f, 0.10f},
                                {1.00f, 0.97f, 0.80f}};
  s = std::min(1.0, std::max(0.0, s)) * 3.0;
  const int i = std::min(2, static_cast<int>(s));
  const float w = static_cast<float>(s - i);
  return {k[i][0] + w * (k[i + 1][0] - k[i][0]), k[i][1] + w * (k[i + 1][1] - k[i][1]),
          k[i][2] + w * (k[i + 1][2] - k[i][2])};
}
std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::lround(std::min(1.f, std::max(0.f, v)) * 255.f)); }

// ---- shapes ---------------------------------------------------------------------
struct BodyVertex {
  float p[3];
  float n[3];
  std::uint8_t c[4];
};
struct ParticleVertex {
  float p[4];  // x, y, z, radius
  std::uint8_t c[4];
};

void emit(std::vector<BodyVertex>& out, V3 p, V3 n, const std::uint8_t* c) {
  BodyVertex v;
  v.p[0] = static_cast<float>(p.x); v.p[1] = static_cast<float>(p.y); v.p[2] = static_cast<float>(p.z);
  v.n[0] = static_cast<float>(n.x); v.n[1] = static_cast<float>(n.y); v.n[2] = static_cast<float>(n.z);
  std::memcpy(v.c, c, 4);
  out.push_back(v);
}

// Triangles of a body's shape in the world frame.
// `inset` shrinks a prism a little (neighbouring segments overlap at their
// end discs: alternate insets keep their coincident faces from z-fighting).
void body_triangles(const snapshots::BodyInfo& b, const double* pose, const std::uint8_t* c,
                    std::vector<BodyVertex>& out, double inset = 0) {
  const V3 pos = v3(pose);
  const double* q = pose + 3;
  auto W = [&](V3 local) { return pos + rotate(q, local); };
  auto N = [&](V3 local) { return rotate(q, local); };
  auto tri = [&](V3 a, V3 na, V3 bb, V3 nb, V3 cc, V3 nc) {
    emit(out, W(a), N(na), c);
    emit(out, W(bb), N(nb), c);
    emit(out, W(cc), N(nc), c);
  };
  if (b.shape == 2) {  // segment prism: rectangle + half discs at the ends, extruded
    const double hl = 0.5 * b.length, r = 0.5 * b.width * (1 - inset), hh = 0.5 * b.height * (1 + inset);
    const int arc = 12;
    std::vector<V3> ring, normal;  // outline, counter-clockwise seen from +z
    for (int i = 0; i <= arc; ++i) {
      const double a = -0.5 * M_PI + M_PI * i / arc;
      ring.push_back({hl + r * std::cos(a), r * std::sin(a), 0});
      normal.push_back({std::cos(a), std::sin(a), 0});
    }
    for (int i = 0; i <= arc; ++i) {
      const double a = 0.5 * M_PI + M_PI * i / arc;
      ring.push_back({-hl + r * std::cos(a), r * std::sin(a), 0});
      normal.push_back({std::cos(a), std::sin(a), 0});
    }
    const std::size_t n = ring.size();
    const V3 up{0, 0, 1}, down{0, 0, -1};
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const V3 a = ring[i], bq = ring[j];
      const V3 at{a.x, a.y, hh}, ab{a.x, a.y, -hh}, bt{bq.x, bq.y, hh}, bb{bq.x, bq.y, -hh};
      tri(V3{0, 0, hh}, up, at, up, bt, up);
      tri(V3{0, 0, -hh}, down, bb, down, ab, down);
      tri(ab, normal[i], bb, normal[j], bt, normal[j]);
      tri(ab, normal[i], bt, normal[j], at, normal[i]);
    }
  } else if (b.shape == 1) {  // box
    const double h[3] = {b.half[0], b.half[1], b.half[2]};
    for (int axis = 0; axis < 3; ++axis)
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        double nn[3] = {0, 0, 0};
        nn[axis] = sgn;
        V3 corner[4];
        const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
          double p[3];
          p[axis] = sgn * h[axis];
          p[u] = su[k] * h[u];
          p[v] = sv[k] * h[v] * sgn;
          corner[k] = v3(p);
        }
        const V3 nv = v3(nn);
        tri(corner[0], nv, corner[1], nv, corner[2], nv);
        tri(corner[0], nv, corner[2], nv, corner[3], nv);
      }
  } else {  // sphere
    const int slices = 24, stacks = 14;
    const double r = b.radius;
    auto pt = [&](int i, int j) {
      const double th = M_PI * j / stacks, ph = 2 * M_PI * i / slices;
      return V3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    };
    for (int j = 0; j < stacks; ++j)
      for (int i = 0; i < slices; ++i) {
        const V3 a = pt(i, j), bq = pt(i + 1, j), cq = pt(i + 1, j + 1), d = pt(i, j + 1);
        tri(r * a, a, r * d, d, r * cq, cq);
        tri(r * a, a, r * cq, cq, r * bq, bq);
      }
  }
}

double body_top(const snapshots::BodyInfo& b, const double* pose) {
  const double z = pose[2];
  if (b.shape == 2) return z + 0.5 * b.height;
  if (b.shape == 1) return z + b.half[2];
  return z + b.radius;
}
// Upright shapes (as body_top): exact for spheres, the intruders that ask.
double body_bottom(const snapshots::BodyInfo& b, const double* pose) { return 2 * pose[2] - body_top(b, pose); }
double body_reach(const snapshots::BodyInfo& b) {
  if (b.shape == 2) return 0.5 * b.length + 0.5 * b.width;
  if (b.shape == 1) return std::sqrt(b.half[0] * b.half[0] + b.half[1] * b.half[1] + b.half[2] * b.half[2]);
  return b.radius;
}

std::vector<int> robot_bodies(const Header& h) {
  std::vector<int> r;
  for (std::int32_t s : h.robot_segments)
    if (s >= 0 && s < static_cast<int>(h.bodies.size())) r.push_back(s);
  if (r.empty())
    for (int i = 0; i < static_cast<int>(h.bodies.size()); ++i) r.push_back(i);
  return r;
}

// ---- GL helpers -------------------------------------------------------------------
GLuint compile(GLenum type, const char* src) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader does not compile: ") + log);
  }
  return s;
}
GLuint link(const char* vs, const char* fs) {
  GLuint p = glCreateProgram();
  GLuint a = compile(GL_VERTEX_SHADER, vs), b = compile(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, a);
  glAttachShader(p, b);
  glBindAttribLocation(p, 0, "a_pos");
  glBindAttribLocation(p, 1, "a_col");
  glBindAttribLocation(p, 2, "a_nrm");
  glLinkProgram(p);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: shader program does not link: ") + log);
  }
  glDeleteShader(a);
  glDeleteShader(b);
  return p;
}

const char* kParticleVS = R"(#version 330 compatibility
in vec4 a_pos;
in vec4 a_col;
uniform mat4 u_view;
uniform mat4 u_proj;
uniform float u_vp_h;
out vec4 v_col;
out vec3 v_eye;
out float v_r;
void main() {
  vec4 e = u_view * vec4(a_pos.xyz, 1.0);
  v_eye = e.xyz;
  v_r = a_pos.w;
  v_col = a_col;
  gl_Position = u_proj * e;
  gl_PointSize = max(1.0, a_pos.w * u_proj[1][1] * u_vp_h / gl_Position.w);
}
)";
const char* kParticleFS = R"(#version 330 compatibility
in vec4 v_col;
in vec3 v_eye;
in float v_r;
uniform mat4 u_proj;
uniform vec3 u_light;
uniform float u_lit;
uniform float u_alpha;
out vec4 o_col;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  p.y = -p.y;
  float d2 = dot(p, p);
  if (d2 > 1.0) discard;
  float nz = sqrt(1.0 - d2);
  vec3 n = vec3(p, nz);
  float diff = max(dot(n, u_light), 0.0);
  float spec = pow(max(dot(reflect(-u_light, n), vec3(0.0, 0.0, 1.0)), 0.0), 24.0);
  vec3 c = mix(v_col.rgb, v_col.rgb * (0.30 + 0.75 * diff) + 0.25 * spec, u_lit);
  vec4 clip = u_proj * vec4(v_eye.xy + p * v_r, v_eye.z + nz * v_r, 1.0);
  gl_FragDepth = 0.5 * clip.z / clip.w + 0.5;
  o_col = vec4(c, u_alpha);
}
)";
const char* kBodyVS = R"(#version 330 compatibility
in vec3 a_pos;
in vec4 a_col;
in vec3 a_nrm;
uniform mat4 u_view;
uniform mat4 u_proj;
out vec4 v_col;
out vec3 v_n;
void main() {
  v_col = a_col;
  v_n = mat3(u_view) * a_nrm;
  gl_Position = u_proj * u_view * vec4(a_pos, 1.0);
}
)";
const char* kBodyFS = R"(#version 330 compatibility
in vec4 v_col;
in vec3 v_n;
uniform vec3 u_light;
uniform float u_lit;
uniform float u_alpha;
out vec4 o_col;
void main() {
  float len = length(v_n);
  vec3 n = len > 0.0 ? v_n / len : vec3(0.0, 0.0, 1.0);
  float diff = abs(dot(n, u_light));
  float spec = pow(max(dot(reflect(-u_light, n), vec3(0.0, 0.0, 1.0)), 0.0), 32.0);
  float lit = len > 0.0 ? u_lit : 0.0;
  vec3 c = mix(v_col.rgb, v_col.rgb * (0.35 + 0.70 * diff) + 0.20 * spec, lit);
  o_col = vec4(c, u_alpha * v_col.a);
}
)";

// Particles that cannot be seen: off the image, or more than `slab` sphere
// diameters behind the front-most particle whose centre falls in the same
// screen cell (a cell is about one particle wide). A bed is dense, so what
// lies three diameters behind its visible surface is covered; drawing only
// the surface layers is what makes a 300k-particle frame cheap. Returns the
// new count; the kept particles keep their order.
std::size_t cull_hidden(ParticleVertex* v, std::size_t count, const float* view, const float* proj, int width,
                        int height, double slab_diameters, std::vector<float>& depth, std::vector<std::int32_t>& cell,
                        std::vector<float>& cell_min) {
  if (count < 2000) return count;
  double rsum = 0;
  for (std::size_t i = 0; i < count; ++i) rsum += v[i].p[3];
  const double rm = rsum / count;
  const bool persp = proj[11] != 0.f;
  depth.resize(count);
  cell.resize(count);
  // pixel diameter of a mean particle (at the mean depth in perspective)
  double dsum = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = v[i].p;
    const float ez = view[2] * p[0] + view[6] * p[1] + view[10] * p[2] + view[14];
    depth[i] = -ez;
    dsum += -ez;
  }
  const double mean_depth = dsum / count;
  const double d_px = persp ? 2 * rm * proj[5] * 0.5 * height / std::max(1e-9, mean_depth) : rm * proj[5] * height;
  const double cs = std::max(2.0, d_px);
  const int gx = static_cast<int>(std::ceil(width / cs)) + 1, gy = static_cast<int>(std::ceil(height / cs)) + 1;
  cell_min.assign(static_cast<std::size_t>(gx) * gy, std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < count; ++i) {
    const float* p = v[i].p;
    const float cx = proj[0] * (view[0] * p[0] + view[4] * p[1] + view[8] * p[2] + view[12]);
    const float cy = proj[5] * (view[1] * p[0] + view[5] * p[1] + view[9] * p[2] + view[13]);
    const float w = persp ? depth[i] : 1.f;
    if (w <= 0) { cell[i] = -2; continue; }  // behind the camera
    const double px = (cx / w * 0.5 + 0.5) * width, py = (0.5 - cy / w * 0.5) * height;
    const double rp = p[3] * proj[5] * 0.5 * height / w;
    if (px < -rp || px > width + rp || py < -rp || py > height + rp) { cell[i] = -2; continue; }
    const int ix = std::min(gx - 1, std::max(0, static_cast<int>(px / cs)));
    const int iy = std::min(gy - 1, std::max(0, static_cast<int>(py / cs)));
    const std::int32_t c = iy * gx + ix;
    cell[i] = c;
    cell_min[c] = std::min(cell_min[c], depth[i]);
  }
  const float slab = static_cast<float>(slab_diameters * 2 * rm);
  std::size_t k = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (cell[i] < 0 || depth[i] > cell_min[cell[i]] + slab) continue;
    v[k++] = v[i];
  }
  return k;
}

// What draw() asks the overlay to show; built into ImGui windows in finish().
struct OverlayRequest {
  Viewport vp;
  OverlaySpec spec;
  std::string scene;
  double t = 0, f = 0;
  bool has_gait = false;
  double speed = NAN, efficiency = NAN;
  bool intruder = false;
  double depth_m = NAN, vz_m_s = NAN, az_g = NAN;
  std::vector<float> t_hist, x_hist, depth_hist_m, az_hist_g;
  std::vector<std::vector<float>> joints;
};

}  // namespace

// ---- cameras ------------------------------------------------------------------------
View parse_view(const std::string& s) {
  if (s == "top") return View::Top;
  if (s == "side") return View::Side;
  if (s == "perspective") return View::Perspective;
  throw std::invalid_argument("unknown view '" + s + "' (top, side or perspective)");
}
const char* view_name(View v) {
  return v == View::Top ? "top" : v == View::Side ? "side" : "perspective";
}

bool Matrices::project(const double p[3], double& px, double& py) const {
  const double w4[4] = {p[0], p[1], p[2], 1};
  double e[4], c[4];
  mul4(view, w4, e);
  mul4(proj, e, c);
  if (c[3] <= 0) return false;
  px = (c[0] / c[3] * 0.5 + 0.5) * width;
  py = (0.5 - c[1] / c[3] * 0.5) * height;
  return true;
}

std::array<double, 3> robot_com(const Header& h, const Frame& f) {
  double s[3] = {0, 0, 0}, m = 0;
  for (int b : robot_bodies(h)) {
    const double mb = h.bodies[b].mass > 0 ? h.bodies[b].mass : 1.0;
    if (static_cast<std::size_t>(b) * 7 + 3 > f.body_pose.size()) continue;
    for (int k = 0; k < 3; ++k) s[k] += mb * f.body_pose[b * 7 + k];
    m += mb;
  }
  if (m <= 0) return {0, 0, 0};
  return {s[0] / m, s[1] / m, s[2] / m};
}

Bounds scene_bounds(const Header& h, const Frame& f) {
  Bounds b;
  const double inf = 1e300;
  for (int k = 0; k < 3; ++k) { b.lo[k] = inf; b.hi[k] = -inf; }
  auto grow = [&](const double* p, double r) {
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], p[k] - r);
      b.hi[k] = std::max(b.hi[k], p[k] + r);
    }
  };
  if (h.has_container) {
    double top = h.lid ? h.hi[2] : -inf;
    if (!h.lid) {
      if (std::isfinite(h.surface_z)) top = h.surface_z;
      for (std::size_t i = 0; i < f.z.size(); ++i) top = std::max(top, static_cast<double>(f.z[i] + f.r[i]));
      if (!(top > h.lo[2])) top = h.lo[2] + 0.1 * std::max(h.hi[0] - h.lo[0], h.hi[1] - h.lo[1]);
      top = std::min(top, h.hi[2]);
    }
    const double lo[3] = {h.lo[0], h.lo[1], h.lo[2]}, hi[3] = {h.hi[0], h.hi[1], top};
    grow(lo, 0);
    grow(hi, 0);
  }
  for (std::size_t i = 0; i < f.x.size() && !h.has_container; ++i) {
    const double p[3] = {f.x[i], f.y[i], f.z[i]};
    grow(p, f.r[i]);
  }
  double robot_len = h.robot_length;
  for (std::size_t i = 0; i < h.bodies.size() && i * 7 + 3 <= f.body_pose.size(); ++i) {
    grow(&f.body_pose[i * 7], body_reach(h.bodies[i]));
    robot_len = std::max(robot_len, 2 * body_reach(h.bodies[i]));
  }
  if (!(b.hi[0] >= b.lo[0])) {
    for (int k = 0; k < 3; ++k) { b.lo[k] = -0.5; b.hi[k] = 0.5; }
  }
  if (!h.has_container) {
    // Room to move: a robot on a floor swims out of a tight frame.
    const double m = std::max(0.1, 0.35 * robot_len);
    b.lo[0] -= m; b.hi[0] += m;
    b.lo[1] -= m; b.hi[1] += m;
  }
  return b;
}

CameraSpec freeze_camera(const CameraSpec& in, const Header& h, const Frame& f, int width, int height) {
  CameraSpec cam = in;
  const Bounds b = scene_bounds(h, f);
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const V3 size = v3(b.hi) - v3(b.lo);
  const V3 mid{0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), 0.5 * (b.lo[2] + b.hi[2])};
  const double radius = 0.5 * std::sqrt(dot(size, size)) + 1e-3;
  if (cam.view == View::Perspective) {
    const double fov = std::min(170.0, std::max(1.0, cam.fov_deg)) * M_PI / 180.0;
    if (!cam.has_target) {
      cam.target[0] = mid.x; cam.target[1] = mid.y; cam.target[2] = mid.z;
      cam.has_target = true;
    }
    if (!cam.has_position) {
      const double d = 1.05 * radius / std::sin(0.5 * std::min(fov, fov * aspect));
      const V3 e = v3(cam.target) + d * normalize(V3{-0.45, -1.0, 0.8});
      cam.position[0] = e.x; cam.position[1] = e.y; cam.position[2] = e.z;
      cam.has_position = true;
    }
    return cam;
  }
  if (!cam.has_center) {
    cam.center[0] = mid.x; cam.center[1] = mid.y; cam.center[2] = mid.z;
    cam.has_center = true;
  }
  if (!(cam.extent_m > 0)) {
    const double horiz = size.x, vert = cam.view == View::Top ? size.y : size.z;
    cam.extent_m = 1.08 * std::max(horiz, vert * aspect);
  }
  return cam;
}

Matrices camera_matrices(const CameraSpec& spec, const Header& h, const Frame& f, int width, int height) {
  Matrices m;
  m.width = width;
  m.height = height;
  const CameraSpec cam = freeze_camera(spec, h, f, width, height);
  const Bounds b = scene_bounds(h, f);
  const double aspect = static_cast<double>(width) / std::max(1, height);
  V3 c = v3(cam.center);
  const std::array<double, 3> com = robot_com(h, f);
  if (cam.follow_robot && !h.bodies.empty()) {
    c.x = com[0];
    if (cam.view == View::Top) c.y = com[1];
  }
  const V3 size = v3(b.hi) - v3(b.lo);
  const double radius = 0.5 * std::sqrt(dot(size, size)) + 1e-3;
  if (cam.view == View::Top || cam.view == View::Side) {
    const double hw = 0.5 * cam.extent_m, hh = hw / aspect;
    // Far enough to hold the scene and whatever is in view around it.
    const double reach = radius + std::fabs(c.x - 0.5 * (b.lo[0] + b.hi[0])) + std::fabs(c.y - 0.5 * (b.lo[1] + b.hi[1])) +
                         std::fabs(c.z - 0.5 * (b.lo[2] + b.hi[2])) + hw;
    const double dist = 2 * reach + 1.0;
    if (cam.view == View::Top) {
      const double top = std::max(b.hi[2], c.z);
      look_at(V3{c.x, c.y, top + dist}, V3{c.x, c.y, top}, V3{0, 1, 0}, m.view);
    } else {
      const double front = std::min(b.lo[1], c.y);
      look_at(V3{c.x, front - dist, c.z}, V3{c.x, front, c.z}, V3{0, 0, 1}, m.view);
    }
    ortho(-hw, hw, -hh, hh, 1e-3, 2 * dist + 2 * reach, m.proj);
    return m;
  }
  const double fov = std::min(170.0, std::max(1.0, cam.fov_deg)) * M_PI / 180.0;
  V3 target = v3(cam.target), eye = v3(cam.position);
  if (cam.follow_robot && !h.bodies.empty()) {
    const V3 shift{com[0] - target.x, com[1] - target.y, 0};
    target = target + shift;
    eye = eye + shift;
  }
  const double d = std::sqrt(dot(eye - target, eye - target));
  V3 up{0, 0, 1};
  if (std::fabs(dot(normalize(target - eye), up)) > 0.999) up = V3{0, 1, 0};
  look_at(eye, target, up, m.view);
  perspective(fov, aspect, std::max(1e-4, 0.01 * d), d + 4 * radius + 1.0, m.proj);
  return m;
}

// ---- overlay history ------------------------------------------------------------------
double OverlayHistory::x_at(double t) const {
  if (t_.empty()) return NAN;
  if (t <= t_.front()) return x_.front();
  const auto it = std::lower_bound(t_.begin(), t_.end(), t);
  if (it == t_.end()) return x_.back();
  const std::size_t i = static_cast<std::size_t>(it - t_.begin());
  if (i == 0) return x_.front();
  const double w = (t - t_[i - 1]) / std::max(1e-300, t_[i] - t_[i - 1]);
  return x_[i - 1] + w * (x_[i] - x_[i - 1]);
}

bool overlay_shows_intruder(const Header& h) {
  return !h.has_gait && std::isfinite(h.surface_z) && !h.bodies.empty();
}

void OverlayHistory::add_intruder(const Header& h, const Frame& f) {
  double lowest_m = 1e300;
  for (int b : robot_bodies(h)) {
    if (static_cast<std::size_t>(b) * 7 + 3 > f.body_pose.size()) continue;
    lowest_m = std::min(lowest_m, body_bottom(h.bodies[b], &f.body_pose[b * 7]));
  }
  if (lowest_m > 1e299) return;
  depth_m_ = h.surface_z - lowest_m;
  depth_hist_.push_back(static_cast<float>(depth_m_));
  const std::size_t n = z_.size();
  const double z_now = robot_com(h, f)[2];
  z_.push_back(z_now);
  if (n >= 1) {
    const double vz_before = vz_m_s_;
    vz_m_s_ = (z_now - z_[n - 1]) / std::max(1e-300, t_[n] - t_[n - 1]);
    if (n >= 2) az_g_ = (vz_m_s_ - vz_before) / std::max(1e-300, t_[n] - t_[n - 1]) / 9.81;
  }
  az_hist_.push_back(static_cast<float>(std::isfinite(az_g_) ? az_g_ : 0.0));
}

void OverlayHistory::add(const Header& h, const Frame& f) {
  const std::array<double, 3> com = robot_com(h, f);
  if (!t_.empty() && f.t <= t_.back()) return;  // frames arrive in time order
  t_.push_back(f.t);
  if (overlay_shows_intruder(h)) add_intruder(h, f);
  x_.push_back(com[0]);
  tf_.push_back(static_cast<float>(f.t));
  xf_.push_back(static_cast<float>(com[0]));
  joints_.resize(f.joint_angle.size());
  for (std::size_t j = 0; j < f.joint_angle.size(); ++j) joints_[j].push_back(f.joint_angle[j]);
  // Wavelength of the body wave now, from the segment centrelines (head first).
  std::vector<Eigen::Vector2d> line;
  for (std::int32_t s : h.robot_segments) {
    if (s < 0 || static_cast<std::size_t>(s) >= h.bodies.size() || h.bodies[s].shape != 2) continue;
    const double* pose = &f.body_pose[static_cast<std::size_t>(s) * 7];
    const double hl = 0.5 * h.bodies[s].length;
    for (int k = 0; k < 8; ++k) {
      const V3 p = v3(pose) + rotate(pose + 3, V3{hl - 2 * hl * k / 8.0, 0, 0});
      line.emplace_back(p.x, p.y);
    }
  }
  double lambda = NAN;
  if (line.size() >= 16) lambda = measure_wave_shape(line, h.has_gait ? h.gait_wavelengths : 1.0).wavelength_m;
  lambda_hist_.push_back(lambda);
  // Running figures over the last cycle (or the run so far when shorter).
  const double period = h.has_gait && h.gait_frequency_hz > 0 ? 1.0 / h.gait_frequency_hz : 1.0;
  const double t0 = std::max(t_.front(), f.t - period);
  if (f.t - t0 > 1e-9) speed_ = (com[0] - x_at(t0)) / (f.t - t0);
  double sum = 0;
  int n = 0;
  for (std::size_t i = t_.size(); i-- > 0 && t_[i] >= t0 - 1e-12;)
    if (std::isfinite(lambda_hist_[i])) { sum += lambda_hist_[i]; ++n; }
  lambda_ = n ? sum / n : NAN;
  efficiency_ = h.has_gait && h.gait_frequency_hz > 0 && lambda_ > 0 ? speed_ / (h.gait_frequency_hz * lambda_) : NAN;
}

// ---- the renderer -------------------------------------------------------------------------
struct Renderer::Impl {
  int w = 0, h = 0;
  OSMesaContext ctx = nullptr;
  std::vector<std::uint8_t> rgba, rgb;
  GLuint particle_prog = 0, body_prog = 0, vao = 0, pbuf = 0, bbuf = 0;
  ImGuiContext* imgui = nullptr;
  bool imgui_warm = false;
  std::vector<ParticleVertex> particles;
  std::vector<BodyVertex> tris, lines;
  std::vector<OverlayRequest> overlays;
  std::vector<float> depth, cell_min;
  std::vector<std::int32_t> cell;
  Timing timing;
  float point_max = 255;

  void make_current() {
    if (!OSMesaMakeCurrent(ctx, rgba.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
    ImGui::SetCurrentContext(imgui);
  }
  void set_matrices(GLuint prog, const Matrices& m, const Style& style, float alpha) {
    glUseProgram(prog);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_view"), 1, GL_FALSE, m.view);
    glUniformMatrix4fv(glGetUniformLocation(prog, "u_proj"), 1, GL_FALSE, m.proj);
    const float l[3] = {-0.35f, 0.45f, 0.82f};
    const float n = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    glUniform3f(glGetUniformLocation(prog, "u_light"), l[0] / n, l[1] / n, l[2] / n);
    glUniform1f(glGetUniformLocation(prog, "u_lit"), style.lighting ? 1.f : 0.f);
    glUniform1f(glGetUniformLocation(prog, "u_alpha"), alpha);
  }
  void draw_bodies(const std::vector<BodyVertex>& v, GLenum mode, std::size_t first, std::size_t count) {
    if (count == 0) return;
    glBindBuffer(GL_ARRAY_BUFFER, bbuf);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(count * sizeof(BodyVertex)), v.data() + first,
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(BodyVertex), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(BodyVertex),
                          reinterpret_cast<void*>(offsetof(BodyVertex, c)));
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, sizeof(BodyVertex),
                          reinterpret_cast<void*>(offsetof(BodyVertex, n)));
    glDrawArrays(mode, 0, static_cast<GLsizei>(count));
    glDisableVertexAttribArray(2);
  }
  void build_overlay(const OverlayRequest& r, int tile);
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::runtime_error("render: image size " + std::to_string(width) + "x" + std::to_string(height) +
                             " out of range (16 to 8192)");
  m.w = width;
  m.h = height;
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  m.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.ctx) throw std::runtime_error("render: OSMesa could not create an OpenGL context");
  m.rgba.assign(static_cast<std::size_t>(width) * height * 4, 0);
  m.rgb.assign(static_cast<std::size_t>(width) * height * 3, 0);
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  m.imgui = ImGui::CreateContext();
  m.make_current();
  m.particle_prog = link(kParticleVS, kParticleFS);
  m.body_prog = link(kBodyVS, kBodyFS);
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.pbuf);
  glGenBuffers(1, &m.bbuf);
  GLfloat range[2] = {1, 255};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
  m.point_max = range[1];

  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 4;
  st.WindowBorderSize = 0;
  const float px = std::max(11.f, 16.f * static_cast<float>(height) / 720.f);
  const char* fonts[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                         "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf"};
  bool loaded = false;
  for (const char* path : fonts) {
    if (access(path, R_OK) == 0 && io.Fonts->AddFontFromFileTTF(path, px)) {
      loaded = true;
      break;
    }
  }
  if (!loaded) {
    ImFontConfig cfg;
    cfg.SizePixels = std::round(px / 13.f) * 13.f;
    io.Fonts->AddFontDefault(&cfg);
  }
  ImGui_ImplOpenGL2_Init();
  if (previous) ImGui::SetCurrentContext(previous);
}

Renderer::~Renderer() {
  Impl& m = *impl_;
  if (m.ctx) {
    m.make_current();
    ImGui_ImplOpenGL2_Shutdown();
    ImGui::DestroyContext(m.imgui);
    glDeleteBuffers(1, &m.pbuf);
    glDeleteBuffers(1, &m.bbuf);
    glDeleteVertexArrays(1, &m.vao);
    glDeleteProgram(m.particle_prog);
    glDeleteProgram(m.body_prog);
    OSMesaDestroyContext(m.ctx);
  }
}

int Renderer::width() const { return impl_->w; }
int Renderer::height() const { return impl_->h; }
const Renderer::Timing& Renderer::timing() const { return impl_->timing; }

void Renderer::begin(const RGB& bg) {
  Impl& m = *impl_;
  m.make_current();
  m.timing = Timing();
  m.overlays.clear();
  glViewport(0, 0, m.w, m.h);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(bg[0], bg[1], bg[2], 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw(const Header& h, const Frame& f, const CameraSpec& cam, const Style& style,
                    const OverlayHistory* history, Viewport vp) {
  Impl& m = *impl_;
  m.make_current();
  auto t0 = Clock::now();
  if (vp.width <= 0 || vp.height <= 0) vp = Viewport{0, 0, m.w, m.h};
  const Matrices mat = camera_matrices(cam, h, f, vp.width, vp.height);

  // --- particles: colour and cut-away on the CPU, one interleaved buffer ---
  const std::size_t n = f.x.size();
  const std::vector<int> robot = robot_bodies(h);
  bool cut = style.cutaway != Cutaway::None && !robot.empty() && !h.bodies.empty() &&
             f.body_pose.size() >= h.bodies.size() * 7;
  CutSide side = style.cut_side;
  if (side == CutSide::Auto) side = cam.view == View::Side ? CutSide::Front : CutSide::Above;
  double cut_top = -1e300;
  V3 cut_centre{0, 0, 0}, cut_dir{0, -1, 0};
  if (cut) {
    for (int b : robot) {
      cut_top = std::max(cut_top, body_top(h.bodies[b], &f.body_pose[b * 7]));
      cut_centre = cut_centre + v3(&f.body_pose[b * 7]);
    }
    cut_centre = (1.0 / robot.size()) * cut_centre;
    if (cam.view == View::Perspective) {
      // Horizontal direction from the robot toward the camera (the inverse view's z axis).
      V3 back{mat.view[2], mat.view[6], 0};
      if (dot(back, back) > 1e-12) cut_dir = normalize(back);
    }
  }
  double zlo = 1e300, zhi = -1e300;
  if (style.particle_color == ParticleColor::Depth) {
    if (h.has_container) {
      zlo = h.lo[2];
      zhi = std::isfinite(h.surface_z) ? h.surface_z : -1e300;
    }
    if (!(zhi > zlo)) {
      zlo = 1e300;
      for (std::size_t i = 0; i < n; ++i) { zlo = std::min(zlo, double(f.z[i])); zhi = std::max(zhi, double(f.z[i])); }
    }
    if (!(zhi > zlo)) zhi = zlo + 1;
  }
  m.particles.resize(n);
  std::size_t opaque = 0, faded = n;  // opaque from the front, faded from the back
  std::uint8_t fixed[4] = {to_u8(style.particle_rgb[0]), to_u8(style.particle_rgb[1]), to_u8(style.particle_rgb[2]), 255};
  const double r2cut = style.cut_radius_m * style.cut_radius_m;
  for (std::size_t i = 0; i < n; ++i) {
    bool hidden = false;
    if (cut) {
      if (side == CutSide::Above) hidden = f.z[i] > cut_top + style.cut_margin_m;
      else hidden = (f.x[i] - cut_centre.x) * cut_dir.x + (f.y[i] - cut_centre.y) * cut_dir.y > style.cut_margin_m;
      if (hidden && r2cut > 0) {
        bool near = false;
        for (int b : robot) {
          const double dx = f.x[i] - f.body_pose[b * 7], dy = f.y[i] - f.body_pose[b * 7 + 1];
          if (dx * dx + dy * dy < r2cut) { near = true; break; }
        }
        hidden = near;
      }
    }
    if (hidden && style.cutaway == Cutaway::Hide) continue;
    ParticleVertex v;
    v.p[0] = f.x[i]; v.p[1] = f.y[i]; v.p[2] = f.z[i]; v.p[3] = f.r[i];
    if (style.particle_color == ParticleColor::Fixed) {
      std::memcpy(v.c, fixed, 4);
    } else {
      const RGB c = style.particle_color == ParticleColor::Depth
                        ? viridis((f.z[i] - zlo) / (zhi - zlo))
                        : heat(i < f.speed.size() ? f.speed[i] / std::max(1e-12, style.speed_max_m_s) : 0.0);
      v.c[0] = to_u8(c[0]); v.c[1] = to_u8(c[1]); v.c[2] = to_u8(c[2]); v.c[3] = 255;
    }
    if (hidden) m.particles[--faded] = v;
    else m.particles[opaque++] = v;
  }

  std::size_t drawn = n;  // opaque particles in [0, opaque), faded ones in [faded, drawn)
  if (style.cull_hidden) {
    opaque = cull_hidden(m.particles.data(), opaque, mat.view, mat.proj, vp.width, vp.height, 3.0, m.depth, m.cell,
                         m.cell_min);
    const std::size_t nf = n - faded;
    std::copy(m.particles.begin() + faded, m.particles.begin() + n, m.particles.begin() + opaque);
    const std::size_t kf = cull_hidden(m.particles.data() + opaque, nf, mat.view, mat.proj, vp.width, vp.height, 3.0,
                                       m.depth, m.cell, m.cell_min);
    faded = opaque;
    drawn = opaque + kf;
  }
  m.timing.particles_drawn += opaque + (drawn - faded);

  // --- bodies, container, floor ---
  m.tris.clear();
  m.lines.clear();
  int seg_index = 0;
  std::vector<int> seg_of(h.bodies.size(), -1);
  for (std::int32_t s : h.robot_segments)
    if (s >= 0 && static_cast<std::size_t>(s) < h.bodies.size()) seg_of[s] = seg_index++;
  for (std::size_t b = 0; b < h.bodies.size() && b * 7 + 7 <= f.body_pose.size(); ++b) {
    RGB c = style.body_rgb;
    if (h.bodies[b].robot || seg_of[b] >= 0) {
      const int k = seg_of[b];
      if (k == 0 && h.robot_segments.size() > 1) c = style.head_rgb;
      else {
        c = style.segment_rgb;
        if (style.alternate_segments && k % 2 == 1)
          for (float& v : c) v *= 0.78f;
      }
      if (h.robot_segments.size() == 1) c = style.head_rgb;
    }
    const std::uint8_t cc[4] = {to_u8(c[0]), to_u8(c[1]), to_u8(c[2]), 255};
    body_triangles(h.bodies[b], &f.body_pose[b * 7], cc, m.tris, seg_of[b] >= 0 && seg_of[b] % 2 == 1 ? 0.006 : 0.0);
  }
  const std::size_t body_tris = m.tris.size();
  const Bounds bounds = scene_bounds(h, f);
  bool floor = style.floor == FloorMode::On || (style.floor == FloorMode::Auto && !h.has_container);
  double floor_z = style.floor_z_m;
  if (style.floor == FloorMode::Auto && !h.planes.empty()) {
    floor = true;
    floor_z = h.planes[0].offset / (std::fabs(h.planes[0].normal[2]) > 0 ? h.planes[0].normal[2] : 1.0);
  }
  if (floor) {
    const double span = 20 * std::max({bounds.hi[0] - bounds.lo[0], bounds.hi[1] - bounds.lo[1], 0.5});
    const double cx = 0.5 * (bounds.lo[0] + bounds.hi[0]), cy = 0.5 * (bounds.lo[1] + bounds.hi[1]);
    const std::uint8_t cc[4] = {to_u8(style.floor_rgb[0]), to_u8(style.floor_rgb[1]), to_u8(style.floor_rgb[2]), 255};
    const V3 up{0, 0, 1};
    const V3 a{cx - span, cy - span, floor_z}, b{cx + span, cy - span, floor_z}, c{cx + span, cy + span, floor_z},
        d{cx - span, cy + span, floor_z};
    emit(m.tris, a, up, cc); emit(m.tris, b, up, cc); emit(m.tris, c, up, cc);
    emit(m.tris, a, up, cc); emit(m.tris, c, up, cc); emit(m.tris, d, up, cc);
    if (style.floor_grid_m > 0) {
      const double g = style.floor_grid_m, half = 3 * std::max(bounds.hi[0] - bounds.lo[0], bounds.hi[1] - bounds.lo[1]);
      const std::uint8_t gc[4] = {to_u8(style.floor_rgb[0] * 0.82f), to_u8(style.floor_rgb[1] * 0.82f),
                                  to_u8(style.floor_rgb[2] * 0.82f), 255};
      const V3 none{0, 0, 0};
      const double x0 = std::floor((cx - half) / g) * g, y0 = std::floor((cy - half) / g) * g;
      for (double x = x0; x <= cx + half; x += g) {
        emit(m.lines, V3{x, cy - half, floor_z}, none, gc);
        emit(m.lines, V3{x, cy + half, floor_z}, none, gc);
      }
      for (double y = y0; y <= cy + half; y += g) {
        emit(m.lines, V3{cx - half, y, floor_z}, none, gc);
        emit(m.lines, V3{cx + half, y, floor_z}, none, gc);
      }
    }
  }
  if (style.container && h.has_container) {
    const double lo[3] = {h.lo[0], h.lo[1], h.lo[2]};
    double top = h.lid ? h.hi[2] : (std::isfinite(h.surface_z) ? h.surface_z : -1e300);
    if (!h.lid)
      for (std::size_t i = 0; i < n; ++i) top = std::max(top, static_cast<double>(f.z[i] + f.r[i]));
    if (!(top > h.lo[2])) top = bounds.hi[2];
    const double hi[3] = {h.hi[0], h.hi[1], std::min(top, h.hi[2])};
    const std::uint8_t cc[4] = {60, 60, 66, 255};
    const V3 none{0, 0, 0};
    for (int e = 0; e < 12; ++e) {
      // The 12 edges: 4 along each axis.
      const int axis = e / 4, u = (axis + 1) % 3, v = (axis + 2) % 3;
      double p0[3], p1[3];
      p0[u] = p1[u] = (e & 1) ? hi[u] : lo[u];
      p0[v] = p1[v] = (e & 2) ? hi[v] : lo[v];
      p0[axis] = lo[axis];
      p1[axis] = hi[axis];
      emit(m.lines, v3(p0), none, cc);
      emit(m.lines, v3(p1), none, cc);
    }
  }
  m.timing.prepare_s += seconds_since(t0);

  // --- GL ---
  t0 = Clock::now();
  const int gl_y = m.h - vp.y - vp.height;  // GL viewports count from the bottom
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, gl_y, vp.width, vp.height);
  glBindVertexArray(m.vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  // floor first, pushed back so the grid and bodies lying on it win
  m.set_matrices(m.body_prog, mat, style, 1.f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.f, 4.f);
  m.draw_bodies(m.tris, GL_TRIANGLES, body_tris, m.tris.size() - body_tris);
  glDisable(GL_POLYGON_OFFSET_FILL);
  m.draw_bodies(m.lines, GL_LINES, 0, m.lines.size());
  m.draw_bodies(m.tris, GL_TRIANGLES, 0, body_tris);

  if (drawn > 0) {
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_POINT_SPRITE);
    glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_UPPER_LEFT);
    m.set_matrices(m.particle_prog, mat, style, 1.f);
    glUniform1f(glGetUniformLocation(m.particle_prog, "u_vp_h"), static_cast<float>(vp.height));
    glBindBuffer(GL_ARRAY_BUFFER, m.pbuf);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(drawn * sizeof(ParticleVertex)), m.particles.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glDisableVertexAttribArray(2);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(ParticleVertex), reinterpret_cast<void*>(0));
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ParticleVertex),
                          reinterpret_cast<void*>(offsetof(ParticleVertex, c)));
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(opaque));
    if (faded < drawn) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glUniform1f(glGetUniformLocation(m.particle_prog, "u_alpha"), style.fade_alpha);
      glDrawArrays(GL_POINTS, static_cast<GLint>(faded), static_cast<GLsizei>(drawn - faded));
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
    glDisable(GL_PROGRAM_POINT_SIZE);
    glDisable(GL_POINT_SPRITE);
  }
  if (style.robot_xray && body_tris > 0 && drawn > 0) {
    // The robot again over everything, ghosted: X-ray through the bed.
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    m.set_matrices(m.body_prog, mat, style, style.xray_alpha);
    m.draw_bodies(m.tris, GL_TRIANGLES, 0, body_tris);
    glDisable(GL_BLEND);
  }
  glUseProgram(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glViewport(0, 0, m.w, m.h);
  m.timing.gl_s += seconds_since(t0);

  if (style.overlay.enabled) {
    OverlayRequest r;
    r.vp = vp;
    r.spec = style.overlay;
    r.scene = h.scene;
    r.t = f.t;
    r.has_gait = h.has_gait;
    r.f = h.gait_frequency_hz;
    if (history) {
      r.speed = history->forward_speed_m_s();
      r.efficiency = history->wave_efficiency();
      std::size_t first = 0;
      const auto& th = history->t();
      if (style.overlay.plot_window_s > 0)
        while (first < th.size() && th[first] < f.t - style.overlay.plot_window_s) ++first;
      r.t_hist.assign(th.begin() + first, th.end());
      r.x_hist.assign(history->com_x().begin() + first, history->com_x().end());
      for (const auto& j : history->joints()) r.joints.emplace_back(j.begin() + std::min(first, j.size()), j.end());
      r.intruder = overlay_shows_intruder(h) && history->depth_history_m().size() == th.size();
      if (r.intruder) {
        r.depth_m = history->depth_m();
        r.vz_m_s = history->vertical_speed_m_s();
        r.az_g = history->vertical_acceleration_g();
        r.depth_hist_m.assign(history->depth_history_m().begin() + first, history->depth_history_m().end());
        r.az_hist_g.assign(history->acceleration_history_g().begin() + first, history->acceleration_history_g().end());
      }
    }
    m.overlays.push_back(std::move(r));
  }
}

namespace {
void plot_panel(const char* label, const std::vector<float>& t, const std::vector<std::vector<float>>& ys,
                float scale, const char* unit, ImVec2 size, bool symmetric) {
  ImGui::TextUnformatted(label);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  dl->AddRectFilled(p0, p1, IM_COL32(20, 22, 28, 200));
  dl->AddRect(p0, p1, IM_COL32(120, 120, 130, 255));
  if (t.size() < 2) return;
  float lo = 1e30f, hi = -1e30f;
  for (const auto& y : ys)
    for (float v : y) { lo = std::min(lo, v * scale); hi = std::max(hi, v * scale); }
  if (symmetric) { hi = std::max(std::fabs(lo), std::fabs(hi)); lo = -hi; }
  if (!(hi > lo)) { hi = lo + 1; lo -= 1; }
  const float pad = 0.08f * (hi - lo);
  lo -= pad; hi += pad;
  const float t0 = t.front(), t1 = std::max(t.back(), t0 + 1e-6f);
  if (lo < 0 && hi > 0) {
    const float yz = p1.y - (0 - lo) / (hi - lo) * size.y;
    dl->AddLine(ImVec2(p0.x, yz), ImVec2(p1.x, yz), IM_COL32(90, 90, 100, 255));
  }
  const int stride = std::max<int>(1, static_cast<int>(t.size() / static_cast<std::size_t>(std::max(8.f, size.x))));
  for (std::size_t k = 0; k < ys.size(); ++k) {
    const auto& y = ys[k];
    ImU32 col = IM_COL32(120, 200, 255, 255);
    if (ys.size() > 1) {
      const float hue = 0.85f * k / std::max<std::size_t>(1, ys.size() - 1);
      float r, g, b;
      ImGui::ColorConvertHSVtoRGB(hue, 0.7f, 1.0f, r, g, b);
      col = ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, 1));
    }
    std::vector<ImVec2> pts;
    for (std::size_t i = 0; i < y.size() && i < t.size(); i += stride)
      pts.emplace_back(p0.x + (t[i] - t0) / (t1 - t0) * size.x, p1.y - (y[i] * scale - lo) / (hi - lo) * size.y);
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, 0, 1.5f);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", hi - pad, unit);
  dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(200, 200, 200, 255), buf);
  std::snprintf(buf, sizeof buf, "%.3g", lo + pad);
  dl->AddText(ImVec2(p0.x + 3, p1.y - ImGui::GetFontSize() - 1), IM_COL32(200, 200, 200, 255), buf);
  std::snprintf(buf, sizeof buf, "t = %.3g s", t1);  // a 0.05 s impact as well as a 10 s swim
  const ImVec2 ts = ImGui::CalcTextSize(buf);
  dl->AddText(ImVec2(p1.x - ts.x - 3, p1.y - ImGui::GetFontSize() - 1), IM_COL32(200, 200, 200, 255), buf);
}
}  // namespace

void Renderer::Impl::build_overlay(const OverlayRequest& r, int tile) {
  const OverlaySpec& s = r.spec;
  const float pad = 8.f * std::max(0.6f, r.vp.height / 720.f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  char name[64];
  const bool text = s.title || s.time || s.frequency || s.speed || s.efficiency || !s.label.empty();
  if (text) {
    std::snprintf(name, sizeof name, "##scincus_info_%d", tile);
    ImGui::SetNextWindowPos(ImVec2(r.vp.x + pad, r.vp.y + pad));
    ImGui::SetNextWindowBgAlpha(0.62f);
    ImGui::Begin(name, nullptr, flags);
    ImGui::SetWindowFontScale(static_cast<float>(s.font_scale));
    if (s.title) {
      ImGui::SetWindowFontScale(static_cast<float>(1.25 * s.font_scale));
      ImGui::TextUnformatted(r.scene.c_str());
      ImGui::SetWindowFontScale(static_cast<float>(s.font_scale));
    }
    if (!s.label.empty()) ImGui::TextUnformatted(s.label.c_str());
    if (s.time) ImGui::Text(r.t < 1 ? "t = %.4f s" : "t = %.2f s", r.t);  // an impact lasts 0.05 s
    if (s.frequency && r.has_gait) ImGui::Text("f = %.2f Hz", r.f);
    if (s.speed && r.has_gait) {
      if (std::isfinite(r.speed)) ImGui::Text("v_x = %+.2f cm/s (last cycle)", 100 * r.speed);
      else ImGui::TextUnformatted("v_x = -");
    }
    if (s.efficiency && r.has_gait) {
      if (std::isfinite(r.efficiency)) ImGui::Text("wave efficiency = %.2f", r.efficiency);
      else ImGui::TextUnformatted("wave efficiency = -");
    }
    if (s.speed && r.intruder) {
      if (r.depth_m >= 0) ImGui::Text("depth = %.1f mm below the surface", 1000 * r.depth_m);
      else ImGui::Text("%.1f mm above the surface", -1000 * r.depth_m);
      if (std::isfinite(r.vz_m_s)) ImGui::Text("v_z = %+.2f m/s", r.vz_m_s);
      if (std::isfinite(r.az_g)) ImGui::Text("a_z = %+.1f g", r.az_g);
    }
    ImGui::End();
  }
  const bool joints = s.joint_plot && !r.joints.empty();
  if (s.com_plot || joints) {
    std::snprintf(name, sizeof name, "##scincus_plots_%d", tile);
    const ImVec2 size(std::max(120.f, 0.26f * r.vp.width), std::max(40.f, 0.11f * r.vp.height));
    ImGui::SetNextWindowPos(ImVec2(r.vp.x + r.vp.width - pad, r.vp.y + pad), 0, ImVec2(1, 0));
    ImGui::SetNextWindowBgAlpha(0.62f);
    ImGui::Begin(name, nullptr, flags);
    ImGui::SetWindowFontScale(static_cast<float>(s.font_scale));
    if (s.com_plot && r.intruder) {
      plot_panel("depth below the surface (mm)", r.t_hist, {r.depth_hist_m}, 1000.f, "mm", size, false);
      plot_panel("vertical acceleration (g)", r.t_hist, {r.az_hist_g}, 1.f, "g", size, false);
    } else if (s.com_plot) {
      plot_panel("centre of mass x (cm)", r.t_hist, {r.x_hist}, 100.f, "cm", size, false);
    }
    if (joints) plot_panel("joint angles (deg)", r.t_hist, r.joints, 180.f / static_cast<float>(M_PI), "deg", size, true);
    ImGui::End();
  }
}

const std::vector<std::uint8_t>& Renderer::finish() {
  Impl& m = *impl_;
  m.make_current();
  auto t0 = Clock::now();
  if (!m.overlays.empty()) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(m.w), static_cast<float>(m.h));
    io.DeltaTime = 1.f / 30.f;
    // Auto-sized windows measure themselves in their first frame and show
    // from the second: run one silent frame first.
    for (int pass = m.imgui_warm ? 1 : 0; pass < 2; ++pass) {
      ImGui_ImplOpenGL2_NewFrame();
      ImGui::NewFrame();
      for (std::size_t i = 0; i < m.overlays.size(); ++i) m.build_overlay(m.overlays[i], static_cast<int>(i));
      if (pass == 0) ImGui::EndFrame();
      else ImGui::Render();
    }
    m.imgui_warm = true;
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  }
  glFinish();
  m.timing.overlay_s = seconds_since(t0);
  t0 = Clock::now();
  const std::size_t px = static_cast<std::size_t>(m.w) * m.h;
  const std::uint8_t* s = m.rgba.data();
  std::uint8_t* d = m.rgb.data();
  for (std::size_t i = 0; i < px; ++i, s += 4, d += 3) {
    d[0] = s[0];
    d[1] = s[1];
    d[2] = s[2];
  }
  m.timing.readback_s = seconds_since(t0);
  return m.rgb;
}

// ---- output ---------------------------------------------------------------------------------
bool write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height, int level,
               std::string* why) {
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) {
    if (why) *why = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    std::fclose(fp);
    if (why) *why = "libpng failed writing " + path;
    return false;
  }
  png_init_io(png, fp);
  png_set_compression_level(png, level);
  png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(y) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  const bool ok = std::fclose(fp) == 0;
  if (!ok && why) *why = "cannot finish " + path;
  return ok;
}

std::string find_program(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::string dir = p.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string cand = dir + "/" + name;
    struct stat st;
    if (stat(cand.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(cand.c_str(), X_OK) == 0) return cand;
    start = end + 1;
  }
  return "";
}

VideoPipe::~VideoPipe() {
  std::string ignored;
  close(&ignored);
}

bool VideoPipe::open(const std::string& ffmpeg, const std::string& path, int width, int height, double fps, int crf,
                     std::string* why) {
  const std::string exe = find_program(ffmpeg);
  if (exe.empty()) {
    if (why)
      *why = "a video was asked for but ffmpeg ('" + ffmpeg +
             "') was not found on PATH: install it (Debian: apt-get install ffmpeg) or switch the video off";
    return false;
  }
  if (width % 2 || height % 2) {
    if (why) *why = "video size " + std::to_string(width) + "x" + std::to_string(height) +
                    " must be even in both directions (H.264 yuv420p)";
    return false;
  }
  int fds[2];
  if (pipe(fds) != 0) {
    if (why) *why = std::string("cannot create a pipe: ") + std::strerror(errno);
    return false;
  }
  char size[32], rate[32], crfs[16];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::snprintf(crfs, sizeof crfs, "%d", crf);
  std::vector<std::string> args = {exe, "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
                                   "-pix_fmt", "rgb24", "-s", size, "-framerate", rate, "-i", "pipe:0", "-an",
                                   "-c:v", "libx264", "-preset", "veryfast", "-crf", crfs, "-pix_fmt", "yuv420p",
                                   "-movflags", "+faststart", path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    if (why) *why = std::string("cannot start ffmpeg: ") + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    dup2(fds[0], 0);
    ::close(fds[0]);
    ::close(fds[1]);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  ::close(fds[0]);
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  // A dead ffmpeg must make write() fail, not kill the run.
  signal(SIGPIPE, SIG_IGN);
  fd_ = fds[1];
  pid_ = pid;
  frame_bytes_ = static_cast<std::size_t>(width) * height * 3;
  frames_ = 0;
  path_ = path;
  return true;
}

bool VideoPipe::write(const std::vector<std::uint8_t>& rgb) {
  if (fd_ < 0 || rgb.size() < frame_bytes_) return false;
  std::size_t done = 0;
  while (done < frame_bytes_) {
    const ssize_t k = ::write(fd_, rgb.data() + done, frame_bytes_ - done);
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(k);
  }
  ++frames_;
  return true;
}

bool VideoPipe::close(std::string* why) {
  if (fd_ < 0) return true;
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (why)
    *why = "ffmpeg failed writing " + path_ + " (" +
           (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                              : "signal " + std::to_string(WTERMSIG(status))) +
           ")";
  return false;
}

}  // namespace scincus::render
