#pragma once
// The offscreen renderer of the camera sensor and of `scincus render`:
// OSMesa (software OpenGL, no display, no GPU), particles as sphere impostors
// (point sprites shaded per pixel, with per-pixel depth), bodies as meshes of
// their shapes, the container outline, a rigid floor with a grid, and a
// Dear ImGui overlay. It draws the snapshot structures of
// sensor/snapshots/snapshot_format.h, so a live frame and a replayed one go
// through the same code.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sensor/snapshots/snapshot_format.h"

namespace scincus::render {

using snapshots::Frame;
using snapshots::Header;
using RGB = std::array<float, 3>;

enum class View { Top, Side, Perspective };
enum class ParticleColor { Depth, Speed, Fixed };
enum class Cutaway { None, Hide, Fade };
enum class CutSide { Auto, Above, Front };
enum class FloorMode { Auto, On, Off };

View parse_view(const std::string& s);  // throws std::invalid_argument
const char* view_name(View v);

struct CameraSpec {
  View view = View::Top;
  bool has_center = false;   // top/side: the point at the middle of the image
  double center[3] = {0, 0, 0};
  double extent_m = 0;       // top/side: visible width in metres (0: fit the scene)
  bool has_position = false; // perspective
  double position[3] = {0, 0, 0};
  bool has_target = false;
  double target[3] = {0, 0, 0};
  double fov_deg = 40;       // perspective: vertical field of view
  bool follow_robot = false; // the view moves with the robot's centre of mass (x, y)
};

struct OverlaySpec {
  bool enabled = true;
  bool title = true;        // scene name
  bool time = true;         // simulated time
  bool frequency = true;    // gait frequency
  bool speed = true;        // running forward speed (last cycle)
  bool efficiency = true;   // running wave efficiency
  bool com_plot = true;     // centre of mass x(t)
  bool joint_plot = true;   // joint angles against time
  double plot_window_s = 0; // plots show the last window (0: the whole run)
  double font_scale = 1.0;
  std::string label;        // extra line under the title (a tile's caption)
};

struct Style {
  RGB background = {1.0f, 1.0f, 1.0f};
  ParticleColor particle_color = ParticleColor::Depth;
  RGB particle_rgb = {0.85f, 0.72f, 0.50f};  // fixed colour (sand)
  double speed_max_m_s = 0.05;               // colour scale top for `speed`
  Cutaway cutaway = Cutaway::None;
  CutSide cut_side = CutSide::Auto;
  double cut_margin_m = 0.0;   // the cut plane sits this far beyond the robot
  double cut_radius_m = 0.0;   // >0: only particles this close (in plan) to a robot body are cut
  float fade_alpha = 0.15f;    // opacity of faded particles
  RGB segment_rgb = {0.20f, 0.45f, 0.85f};
  RGB head_rgb = {0.90f, 0.25f, 0.20f};
  RGB body_rgb = {0.60f, 0.62f, 0.66f};  // bodies that are not the robot's
  bool alternate_segments = true;  // alternate light and dark segments
  bool robot_xray = false;  // the robot shows through the particles (ghosted)
  float xray_alpha = 0.55f;
  bool container = true;
  FloorMode floor = FloorMode::Auto;  // auto: drawn when there is no DEM container
  double floor_z_m = 0.0;
  double floor_grid_m = 0.05;  // grid spacing (0: none)
  RGB floor_rgb = {0.86f, 0.86f, 0.84f};
  bool lighting = true;  // false: flat colours (exact, for tests)
  bool cull_hidden = true;  // skip particles buried behind the visible surface (and off the image)
  OverlaySpec overlay;
};

/// View and projection of one image, column-major (OpenGL order).
struct Matrices {
  float view[16];
  float proj[16];
  int width = 0, height = 0;
  /// Pixel (column, row from the top) of a world point; false when behind the camera.
  bool project(const double p[3], double& px, double& py) const;
};

/// Axis-aligned bounds of what the camera frames: the container (bed) or,
/// without one, the robot and bodies with a margin.
struct Bounds {
  double lo[3], hi[3];
};
Bounds scene_bounds(const Header& h, const Frame& f);
/// The camera with every automatic choice (centre, extent, position, target)
/// made for this frame: freeze it on the first frame so the view stays put.
CameraSpec freeze_camera(const CameraSpec& cam, const Header& h, const Frame& f, int width, int height);
Matrices camera_matrices(const CameraSpec& cam, const Header& h, const Frame& f, int width, int height);

/// The running figures of the overlay, built up frame by frame.
class OverlayHistory {
 public:
  void add(const Header& h, const Frame& f);
  double time_s() const { return t_.empty() ? 0 : t_.back(); }
  double forward_speed_m_s() const { return speed_; }  // NaN until it can be measured
  double wave_efficiency() const { return efficiency_; }
  double wavelength_m() const { return lambda_; }
  const std::vector<float>& t() const { return tf_; }
  const std::vector<float>& com_x() const { return xf_; }
  const std::vector<std::vector<float>>& joints() const { return joints_; }
  // An intruder (no gait, a bed surface: the impact): how deep its lowest
  // point is below the levelled surface, its vertical speed and acceleration
  // (finite differences of the frames' positions; g = 9.81 m s^-2).
  double depth_m() const { return depth_m_; }
  double vertical_speed_m_s() const { return vz_m_s_; }
  double vertical_acceleration_g() const { return az_g_; }
  const std::vector<float>& depth_history_m() const { return depth_hist_; }
  const std::vector<float>& acceleration_history_g() const { return az_hist_; }

 private:
  double x_at(double t) const;
  void add_intruder(const Header& h, const Frame& f);
  std::vector<double> t_, x_, z_, lambda_hist_;
  std::vector<float> tf_, xf_, depth_hist_, az_hist_;
  std::vector<std::vector<float>> joints_;
  double speed_ = NAN, efficiency_ = NAN, lambda_ = NAN;
  double depth_m_ = NAN, vz_m_s_ = NAN, az_g_ = NAN;
};

/// Whether the overlay shows an intruder's depth and acceleration (no gait,
/// a levelled bed surface, bodies) rather than a swimmer's speed.
bool overlay_shows_intruder(const Header& h);

/// Centre of mass of the robot's bodies (all bodies if the robot has none).
std::array<double, 3> robot_com(const Header& h, const Frame& f);

/// A pixel rectangle of the image, origin at the top left.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

/// One OSMesa context with its own framebuffer and ImGui context.
class Renderer {
 public:
  Renderer(int width, int height);  // throws std::runtime_error if OSMesa fails
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  int width() const;
  int height() const;

  /// Starts a frame (clears to `background`).
  void begin(const RGB& background);
  /// Draws a scene into a viewport (the whole image when `vp` is empty);
  /// `history` (may be null) feeds the overlay.
  void draw(const Header& h, const Frame& f, const CameraSpec& cam, const Style& style,
            const OverlayHistory* history, Viewport vp = {});
  /// Finishes the frame: the overlay, then the pixels as RGB rows from the top.
  const std::vector<std::uint8_t>& finish();

  /// Seconds spent in the last frame's stages (for the benchmark).
  struct Timing {
    double prepare_s = 0, gl_s = 0, overlay_s = 0, readback_s = 0;
    std::size_t particles_drawn = 0;
  };
  const Timing& timing() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// PNG (libpng, zlib level `level`: 1 is fast). False with a reason on failure.
bool write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width, int height, int level,
               std::string* why);

/// The program on PATH (or the path itself when it holds a '/'); empty if not found.
std::string find_program(const std::string& name);

/// An MP4 written by ffmpeg (libx264, yuv420p), raw RGB frames fed to its stdin.
class VideoPipe {
 public:
  ~VideoPipe();
  /// Starts ffmpeg; false with a clear reason if it is missing or refuses.
  bool open(const std::string& ffmpeg, const std::string& path, int width, int height, double fps, int crf,
            std::string* why);
  bool write(const std::vector<std::uint8_t>& rgb);
  /// Waits for ffmpeg; false with its exit status if it failed.
  bool close(std::string* why);
  bool is_open() const { return fd_ >= 0; }
  long long frames() const { return frames_; }

 private:
  int fd_ = -1;
  int pid_ = -1;
  std::size_t frame_bytes_ = 0;
  long long frames_ = 0;
  std::string path_;
};

}  // namespace scincus::render
