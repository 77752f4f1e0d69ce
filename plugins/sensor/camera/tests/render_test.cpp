// Acceptance tests of the camera sensor and `scincus render`:
// small scenes of known geometry rendered through the CLI, then the PNGs read
// back and checked pixel by pixel against the camera's projection computed
// here, independently of the renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "sensor/snapshots/snapshot_format.h"
#include "test_util.h"

namespace {

using namespace scincus::test;

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> px;
  bool ok() const { return w > 0; }
  const unsigned char* at(int x, int y) const { return &px[(static_cast<std::size_t>(y) * w + x) * 3]; }
};

Image load_png(const std::string& path) {
  Image im;
  int n = 0;
  unsigned char* d = stbi_load(path.c_str(), &im.w, &im.h, &n, 3);
  if (!d) return Image();
  im.px.assign(d, d + static_cast<std::size_t>(im.w) * im.h * 3);
  stbi_image_free(d);
  return im;
}

// |colour - rgb| <= tol in every channel, at (x, y) rounded.
::testing::AssertionResult colour_is(const Image& im, double x, double y, int r, int g, int b, int tol = 3) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  if (ix < 0 || iy < 0 || ix >= im.w || iy >= im.h) return ::testing::AssertionFailure() << "pixel off the image";
  const unsigned char* p = im.at(ix, iy);
  if (std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "pixel (" << ix << ", " << iy << ") is (" << int(p[0]) << ", " << int(p[1])
                                       << ", " << int(p[2]) << "), expected (" << r << ", " << g << ", " << b << ")";
}

int count_not(const Image& im, int x0, int y0, int x1, int y1, int r, int g, int b) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = im.at(x, y);
      if (std::abs(p[0] - r) > 3 || std::abs(p[1] - g) > 3 || std::abs(p[2] - b) > 3) ++n;
    }
  return n;
}

// The robot of docs/model.md §3 lying straight on a floor (no gait): 7 segments,
// 0.48 m, centred at the origin, head at +x; one frame at t = 0.
std::string robot_scene(const std::string& camera) {
  return "name: render_test\n"
         "world: {dt_s: 1.0e-3, duration_s: 0.002}\n"
         "robot: {type: segmented, segments: 7, motion: free_heave, center_m: [0, 0, 0.027]}\n"
         "contacts:\n  rigid_floor: {friction: 0.3}\n"
         "sensors:\n  camera: {rate_hz: 1, width: 320, height: 240, lighting: false, alternate_segments: false,\n"
         "           floor: off, background_rgb: [1, 1, 1], head_rgb: [1, 0, 0], segment_rgb: [0, 0, 1],\n"
         "           " + camera + "}\n";
}

// Runs a scene text; returns the run directory.
std::string run_scene_text(const std::string& tag, const std::string& yaml, int expect_exit = 0,
                           std::string* output = nullptr, const std::string& extra = "") {
  const std::string dir = make_temp_dir(tag);
  write_text(dir + "/scene.yaml", yaml);
  CommandResult r = run_scincus("run " + dir + "/scene.yaml --out " + dir + "/run --quiet " + extra);
  EXPECT_EQ(r.exit_code, expect_exit) << r.output;
  if (output) *output = r.output;
  return dir + "/run";
}

const double kSeg = 0.48 / 7;
double segment_x(int i) { return 0.24 - (i + 0.5) * kSeg; }

TEST(Render, TopViewPutsSegmentsWhereTheProjectionSays) {
  const std::string run = run_scene_text("top", robot_scene("view: top, center_m: [0, 0, 0], extent_m: 0.6, overlay: false"));
  const Image im = load_png(run + "/camera/frame_00000.png");
  ASSERT_TRUE(im.ok());
  ASSERT_EQ(im.w, 320);
  ASSERT_EQ(im.h, 240);
  // Orthographic from above: 0.6 m across 320 px, +x right, +y up.
  const double scale = 320 / 0.6;
  auto px = [&](double x) { return 160 + x * scale; };
  auto py = [&](double y) { return 120 - y * scale; };
  EXPECT_TRUE(colour_is(im, px(segment_x(0)), py(0), 255, 0, 0)) << "head";
  for (int i = 1; i < 7; ++i) EXPECT_TRUE(colour_is(im, px(segment_x(i)), py(0), 0, 0, 255)) << "segment " << i;
  // Half discs at the ends: the tail's rounded end reaches x = -0.24 - w/2.
  EXPECT_TRUE(colour_is(im, px(-0.24 - 0.010), py(0), 0, 0, 255));
  EXPECT_TRUE(colour_is(im, px(-0.24 - 0.020), py(0), 255, 255, 255));
  // Across the body: 0.028 m wide.
  EXPECT_TRUE(colour_is(im, px(0), py(0.011), 0, 0, 255));
  EXPECT_TRUE(colour_is(im, px(0), py(0.020), 255, 255, 255));
  EXPECT_TRUE(colour_is(im, 5, 5, 255, 255, 255));
  EXPECT_TRUE(colour_is(im, 315, 235, 255, 255, 255));
  EXPECT_TRUE(colour_is(im, px(0), py(0.1), 255, 255, 255));
}

TEST(Render, SideViewShowsTheProfile) {
  const std::string run =
      run_scene_text("side", robot_scene("view: side, center_m: [0, 0, 0.027], extent_m: 0.6, overlay: false"));
  const Image im = load_png(run + "/camera/frame_00000.png");
  ASSERT_TRUE(im.ok());
  const double scale = 320 / 0.6;
  auto px = [&](double x) { return 160 + x * scale; };
  auto py = [&](double z) { return 120 - (z - 0.027) * scale; };
  EXPECT_TRUE(colour_is(im, px(segment_x(3)), py(0.027), 0, 0, 255));
  EXPECT_TRUE(colour_is(im, px(segment_x(0)), py(0.045), 255, 0, 0));
  EXPECT_TRUE(colour_is(im, px(0), py(0.054 + 0.01), 255, 255, 255));  // above the 0.054 m tall body
  EXPECT_TRUE(colour_is(im, px(0), py(-0.01), 255, 255, 255));         // below it (floor off)
}

// Pixel of a world point for a look-at camera with a vertical field of view,
// written out here rather than taken from the renderer.
void perspective_pixel(const double eye[3], const double target[3], double fov_deg, int w, int h, const double p[3],
                       double& x, double& y) {
  double f[3], s[3], u[3], d[3];
  double n = 0;
  for (int k = 0; k < 3; ++k) { f[k] = target[k] - eye[k]; n += f[k] * f[k]; }
  n = std::sqrt(n);
  for (double& v : f) v /= n;
  const double up[3] = {0, 0, 1};
  s[0] = f[1] * up[2] - f[2] * up[1]; s[1] = f[2] * up[0] - f[0] * up[2]; s[2] = f[0] * up[1] - f[1] * up[0];
  n = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (double& v : s) v /= n;
  u[0] = s[1] * f[2] - s[2] * f[1]; u[1] = s[2] * f[0] - s[0] * f[2]; u[2] = s[0] * f[1] - s[1] * f[0];
  for (int k = 0; k < 3; ++k) d[k] = p[k] - eye[k];
  const double xe = s[0] * d[0] + s[1] * d[1] + s[2] * d[2];
  const double ye = u[0] * d[0] + u[1] * d[1] + u[2] * d[2];
  const double ze = f[0] * d[0] + f[1] * d[1] + f[2] * d[2];  // distance in front
  const double t = std::tan(0.5 * fov_deg * M_PI / 180);
  const double aspect = static_cast<double>(w) / h;
  x = (0.5 + 0.5 * xe / (ze * t * aspect)) * w;
  y = (0.5 - 0.5 * ye / (ze * t)) * h;
}

TEST(Render, PerspectiveCameraProjectsSegmentCentres) {
  const std::string run = run_scene_text(
      "persp", robot_scene("view: perspective, position_m: [0.25, -0.45, 0.35], target_m: [0, 0, 0.027], fov_deg: 40, "
                           "overlay: false"));
  const Image im = load_png(run + "/camera/frame_00000.png");
  ASSERT_TRUE(im.ok());
  const double eye[3] = {0.25, -0.45, 0.35}, target[3] = {0, 0, 0.027};
  for (int i = 0; i < 7; ++i) {
    const double top[3] = {segment_x(i), 0, 0.054};  // centre of the segment's top face
    double x, y;
    perspective_pixel(eye, target, 40, 320, 240, top, x, y);
    if (i == 0) EXPECT_TRUE(colour_is(im, x, y, 255, 0, 0)) << "head";
    else EXPECT_TRUE(colour_is(im, x, y, 0, 0, 255)) << "segment " << i;
  }
  const double above[3] = {0, 0, 0.15};
  double x, y;
  perspective_pixel(eye, target, 40, 320, 240, above, x, y);
  EXPECT_TRUE(colour_is(im, x, y, 255, 255, 255));
}

TEST(Render, OverlayDrawsItsPanelsAndEachPartSwitches) {
  const std::string on = run_scene_text("ovl_on", robot_scene("view: top, center_m: [0, 0, 0], extent_m: 0.6"));
  const std::string off = run_scene_text("ovl_off", robot_scene("view: top, center_m: [0, 0, 0], extent_m: 0.6, overlay: false"));
  const std::string text_only = run_scene_text(
      "ovl_text", robot_scene("view: top, center_m: [0, 0, 0], extent_m: 0.6, overlay_com_plot: false, overlay_joint_plot: false"));
  const Image a = load_png(on + "/camera/frame_00000.png"), b = load_png(off + "/camera/frame_00000.png"),
              c = load_png(text_only + "/camera/frame_00000.png");
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  // the text panel at the top left, the plots at the top right
  EXPECT_GT(count_not(a, 0, 0, 80, 40, 255, 255, 255), 500);
  EXPECT_GT(count_not(a, 240, 0, 320, 40, 255, 255, 255), 500);
  EXPECT_EQ(count_not(b, 0, 0, 80, 40, 255, 255, 255), 0);
  EXPECT_EQ(count_not(b, 240, 0, 320, 40, 255, 255, 255), 0);
  EXPECT_GT(count_not(c, 0, 0, 80, 40, 255, 255, 255), 500);
  EXPECT_EQ(count_not(c, 240, 0, 320, 40, 255, 255, 255), 0);
}

// A synthetic snapshot: one robot body (a segment prism, top at z = 0.04)
// under a layer of particles at z = 0.06 and above one at z = 0.01.
std::string write_cutaway_snapshot(const std::string& dir) {
  using namespace scincus::snapshots;
  Header h;
  h.scene = "cutaway";
  BodyInfo b;
  b.name = "segment_0";
  b.shape = 2;
  b.robot = 1;
  b.length = 0.1;
  b.width = 0.03;
  b.height = 0.02;
  b.mass = 1;
  h.bodies.push_back(b);
  h.robot_segments.push_back(0);
  h.has_container = 1;
  h.lo[0] = h.lo[1] = -0.15;
  h.hi[0] = h.hi[1] = 0.15;
  h.hi[2] = 1000;
  h.floor = h.side_x = h.side_y = 1;
  h.surface_z = 0.065;
  Frame f;
  f.body_pose = {0, 0, 0.03, 1, 0, 0, 0};
  for (double z : {0.01, 0.06})
    for (int i = 0; i < 38; ++i)
      for (int j = 0; j < 38; ++j) {
        f.x.push_back(static_cast<float>(-0.148 + 0.008 * i));
        f.y.push_back(static_cast<float>(-0.148 + 0.008 * j));
        f.z.push_back(static_cast<float>(z));
        f.r.push_back(0.0045f);
        f.speed.push_back(0.f);
      }
  const std::string path = dir + "/cut.scsnap";
  Writer w;
  std::string why;
  EXPECT_TRUE(w.open(path, h, &why)) << why;
  EXPECT_TRUE(w.write(f, Encoding::Float32));
  f.t = 0.1;
  EXPECT_TRUE(w.write(f, Encoding::Quantized16));
  w.close();
  return path;
}

TEST(Render, CutawayHidesOrFadesTheParticlesAboveTheRobot) {
  const std::string dir = make_temp_dir("cut");
  const std::string snap = write_cutaway_snapshot(dir);
  const std::string common = " --view top --flat --no-overlay --color fixed --center 0,0,0 --extent 0.3 --width 200 "
                             "--height 200 --quiet --end 0.05";
  for (const char* mode : {"none", "hide", "fade"}) {
    CommandResult r = run_scincus("render " + snap + " --out " + dir + "/" + mode + " --cutaway " + mode + common);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const Image none = load_png(dir + "/none/frame_00000.png"), hide = load_png(dir + "/hide/frame_00000.png"),
              fade = load_png(dir + "/fade/frame_00000.png");
  ASSERT_TRUE(none.ok() && hide.ok() && fade.ok());
  // Particle colour (fixed sand 0.85, 0.72, 0.50) and the head colour (0.90, 0.25, 0.20).
  const int sand[3] = {217, 184, 128}, head[3] = {230, 64, 51};
  // Over the robot: a particle of the top layer sits at (0.004, 0.004); look between particles too.
  EXPECT_TRUE(colour_is(none, 100 + 0.004 * 200 / 0.3, 100 - 0.004 * 200 / 0.3, sand[0], sand[1], sand[2]));
  EXPECT_TRUE(colour_is(hide, 100 + 0.004 * 200 / 0.3, 100 - 0.004 * 200 / 0.3, head[0], head[1], head[2]));
  EXPECT_TRUE(colour_is(hide, 100, 100, head[0], head[1], head[2]));
  const unsigned char* p = fade.at(100 + 3, 100 - 3);
  EXPECT_GT(p[0], sand[0] + 2);  // a blend: redder than sand, less red than the head
  EXPECT_LT(p[1], sand[1] - 20);
  EXPECT_GT(p[1], head[1] + 10);
  // Away from the robot the lower layer still shows when hidden; it is sand coloured.
  EXPECT_TRUE(colour_is(hide, 100 + 0.100 * 200 / 0.3, 100 - 0.004 * 200 / 0.3, sand[0], sand[1], sand[2]));
  // Only one frame: --end 0.05 drops the second.
  EXPECT_FALSE(file_exists(dir + "/none/frame_00001.png"));
}

TEST(Render, SnapshotsRenderLaterAndDamageIsDetected) {
  const std::string yaml =
      "name: snap_test\n"
      "world: {dt_s: 1.0e-3, duration_s: 0.1}\n"
      "robot: {type: segmented, segments: 5, center_m: [0, 0, 0.027]}\n"
      "gait: {type: traveling_wave, frequency_hz: 1.0, A_over_lambda: 0.2}\n"
      "contacts:\n  rigid_floor: {friction: 0.3}\n"
      "sensors:\n  snapshots: {rate_hz: 50}\n";
  const std::string run = run_scene_text("snap", yaml);
  const std::string file = run + "/snapshots/snapshots.scsnap";
  ASSERT_TRUE(file_exists(file));
  CommandResult r = run_scincus("render " + run + " --view side --width 160 --height 120 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int frames = 0;
  while (file_exists(run + "/render_side/frame_" + std::string(frames < 10 ? "0000" : "000") + std::to_string(frames) + ".png")) ++frames;
  EXPECT_EQ(frames, 6);  // t = 0, 0.02, ..., 0.1
  // Flip one byte in the last frame: the checksum catches it.
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const std::streamoff size = f.tellg();
    f.seekp(size - 20);
    char c = 0;
    f.seekg(size - 20);
    f.read(&c, 1);
    c ^= 0x5a;
    f.seekp(size - 20);
    f.write(&c, 1);
  }
  r = run_scincus("render " + run + " --view top --width 160 --height 120 --quiet --out " + run + "/damaged");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;
  // Bad input names the problem.
  r = run_scincus("render " + run + " --view sideways");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sideways"), std::string::npos) << r.output;
  r = run_scincus("render /nonexistent_run_dir");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Render, VideoHasTheFramesAndSizeAskedFor) {
  if (system("ffprobe -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffprobe not installed";
  const std::string yaml =
      "name: video_test\n"
      "world: {dt_s: 1.0e-3, duration_s: 0.2}\n"
      "robot: {type: segmented, segments: 7, center_m: [0, 0, 0.027]}\n"
      "gait: {type: traveling_wave, frequency_hz: 1.0, A_over_lambda: 0.2}\n"
      "contacts:\n  rigid_floor: {friction: 0.3}\n"
      "sensors:\n  camera: {rate_hz: 50, width: 192, height: 108, view: perspective, video: true, png: false, fps: 25}\n";
  const std::string run = run_scene_text("video", yaml);
  const std::string summary = read_text(run + "/summary.json");
  const double frames = json_number(summary, "camera_frames");
  EXPECT_EQ(frames, 11);  // t = 0, 0.02, ..., 0.2
  CommandResult r = run_command("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=nb_read_frames,width,height,codec_name,pix_fmt -of csv=p=0 " + run + "/camera.mp4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("h264,192,108,yuv420p,11"), std::string::npos) << r.output;
  EXPECT_FALSE(file_exists(run + "/camera/frame_00000.png"));
}

// The live path: the camera reads the DEM bed through the world service
// dem::BedView. Skipped when the dem plugin is not part of the build.
TEST(Render, CameraDrawsTheLiveBedAndCutsItAway) {
  CommandResult plugins = run_scincus("plugins");
  if (plugins.output.find("contact/dem ") == std::string::npos) GTEST_SKIP() << "the dem plugin is not built";
  std::string yaml =
      "name: live_bed\n"
      "world: {dt_s: 1.0e-5, duration_s: 2.0e-5}\n"
      "robot: {type: segmented, segments: 7, motion: fixed_depth, center_m: [0.3, 0.1, 0.04]}\n"  // 1.4 bead diameters above the floor
      "contacts:\n  dem:\n    units: m\n    container: [0.6, 0.2, 0]\n    particles:\n";
  char line[160];
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 20; ++j) {
      std::snprintf(line, sizeof line, "      - {position_m: [%.4f, %.4f, 0.075], diameter_m: 0.009}\n", 0.005 + 0.01 * i,
                    0.005 + 0.01 * j);
      yaml += line;
    }
  const std::string cam = "{rate_hz: 1, view: top, center_m: [0.3, 0.1, 0], extent_m: 0.6, width: 320, height: 160, "
                          "lighting: false, overlay: false, particle_color: fixed, alternate_segments: false, "
                          "segment_rgb: [0, 0, 1], head_rgb: [1, 0, 0], ";
  yaml += "sensors:\n  camera: " + cam + "cutaway: none}\n  cut: {type: camera, " + cam.substr(1) + "cutaway: hide}\n";
  const std::string run = run_scene_text("live", yaml);
  const Image none = load_png(run + "/camera/frame_00000.png"), hide = load_png(run + "/cut/frame_00000.png");
  ASSERT_TRUE(none.ok() && hide.ok());
  const double scale = 320 / 0.6;
  const double x = 160 + (0.305 - 0.3) * scale, y = 80 - (0.105 - 0.1) * scale;  // a particle's centre, over segment 3
  EXPECT_TRUE(colour_is(none, x, y, 217, 184, 128));
  EXPECT_TRUE(colour_is(hide, x, y, 0, 0, 255));
  EXPECT_TRUE(colour_is(hide, 160 + (0.3 + 0.24 - 0.5 * kSeg - 0.3) * scale, 80, 255, 0, 0));  // the head
}

TEST(Render, MissingFfmpegIsAClearError) {
  std::string out;
  run_scene_text("noffmpeg", robot_scene("video: true, ffmpeg: /nonexistent/ffmpeg"), 2, &out);
  EXPECT_NE(out.find("ffmpeg"), std::string::npos) << out;
  EXPECT_NE(out.find("not found"), std::string::npos) << out;
  EXPECT_NE(out.find("sensors.camera.video"), std::string::npos) << out;
}

}  // namespace
