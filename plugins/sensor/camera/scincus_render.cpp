// `scincus render RUN_DIR [RUN_DIR...] [options]`: renders the snapshots a
// run saved (the `snapshots` sensor) with any camera, after the run. Several
// runs are drawn side by side, synchronised on simulated time.
// Exit codes: 0 done; 2 bad input (arguments, missing or damaged snapshots,
// ffmpeg missing for a video); 1 an internal error.
#include <dirent.h>
#include <sys/stat.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render.h"

namespace {

using namespace scincus;

const char* kUsage =
    "usage: scincus render RUN_DIR [RUN_DIR...] [options]\n"
    "Renders the snapshots a run saved (sensor `snapshots`: RUN_DIR/snapshots/*.scsnap).\n"
    "Several runs are drawn side by side, in step on simulated time.\n"
    "  --view top|side|perspective   camera (default top)\n"
    "  --out DIR                     frames go to DIR (default RUN_DIR/render_VIEW)\n"
    "  --video FILE.mp4              also write a video (ffmpeg, libx264, yuv420p)\n"
    "  --no-png                      no PNG frames (with --video)\n"
    "  --width W --height H          image size in pixels (default 1280 x 720)\n"
    "  --fps F                       video frame rate (default: the snapshot rate: real time)\n"
    "  --every N                     render every N-th snapshot\n"
    "  --start S --end S             simulated time window (s)\n"
    "  --center X,Y,Z --extent M     top/side: middle of the image and visible width (m)\n"
    "  --position X,Y,Z --target X,Y,Z --fov DEG   perspective camera\n"
    "  --follow                      the view moves with the robot\n"
    "  --cutaway none|hide|fade      particles above (or, side view, in front of) the robot\n"
    "  --cutaway-side auto|above|front  --cutaway-margin M  --cutaway-radius M\n"
    "  --color depth|speed|fixed     particle colours  (--speed-max V, m/s)\n"
    "  --xray                        the robot also drawn ghosted through the bed\n"
    "  --floor auto|on|off  --floor-z Z\n"
    "  --no-overlay  --no-plots  --label TEXT (one per run)  --title TEXT\n"
    "  --flat                        no lighting (flat colours)\n"
    "  --snapshots FILE              the snapshot file (default: the first in RUN_DIR/snapshots)\n"
    "  --quiet\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct InputFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void make_dirs(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i)
    if (i == path.size() || path[i] == '/') ::mkdir(path.substr(0, i).c_str(), 0755);
}

bool is_dir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string find_snapshot_file(const std::string& run) {
  if (!is_dir(run)) return run;  // a snapshot file given directly
  for (const std::string& dir : {run + "/snapshots", run}) {
    DIR* d = opendir(dir.c_str());
    if (!d) continue;
    std::vector<std::string> names;
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 7 && n.compare(n.size() - 7, 7, ".scsnap") == 0) names.push_back(n);
    }
    closedir(d);
    if (!names.empty()) {
      std::sort(names.begin(), names.end());
      return dir + "/" + names.front();
    }
  }
  throw InputFailure(run + ": no snapshots (*.scsnap) in " + run + "/snapshots: run the scene with the "
                     "`snapshots` sensor (sensors: {snapshots: {rate_hz: 30}}) or --set sensors.snapshots.rate_hz=30");
}

void parse_vec3(const std::string& s, double* v, const std::string& opt) {
  if (std::sscanf(s.c_str(), "%lf,%lf,%lf", &v[0], &v[1], &v[2]) != 3)
    throw UsageError(opt + " takes X,Y,Z (three numbers separated by commas), got '" + s + "'");
}

double parse_real(const std::string& s, const std::string& opt) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError(opt + " takes a number, got '" + s + "'");
  return v;
}

struct Run {
  std::string path;
  std::unique_ptr<snapshots::Reader> reader;
  snapshots::Frame frame, next;
  bool has_next = false;
  render::OverlayHistory history;
  render::CameraSpec cam;
  bool frozen = false;
  std::string label;
};

bool read_next(Run& r, snapshots::Frame& f) {
  std::string why;
  if (r.reader->next(f, &why)) return true;
  if (!why.empty()) throw InputFailure(why);
  return false;
}

int run_main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> runs, labels;
  render::CameraSpec cam;
  render::Style style;
  std::string out_dir, video, snapshot_file, title;
  bool png = true, quiet = false, have_view = false;
  int width = 1280, height = 720, every = 1;
  double fps = 0, t_start = -1e300, t_end = 1e300;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--view") {
      try {
        cam.view = render::parse_view(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--view: ") + e.what());
      }
      have_view = true;
    } else if (a == "--out") out_dir = value();
    else if (a == "--video") video = value();
    else if (a == "--no-png") png = false;
    else if (a == "--width") width = static_cast<int>(parse_real(value(), a));
    else if (a == "--height") height = static_cast<int>(parse_real(value(), a));
    else if (a == "--fps") fps = parse_real(value(), a);
    else if (a == "--every") every = std::max(1, static_cast<int>(parse_real(value(), a)));
    else if (a == "--start") t_start = parse_real(value(), a);
    else if (a == "--end") t_end = parse_real(value(), a);
    else if (a == "--center") { parse_vec3(value(), cam.center, a); cam.has_center = true; }
    else if (a == "--extent") cam.extent_m = parse_real(value(), a);
    else if (a == "--position") { parse_vec3(value(), cam.position, a); cam.has_position = true; }
    else if (a == "--target") { parse_vec3(value(), cam.target, a); cam.has_target = true; }
    else if (a == "--fov") cam.fov_deg = parse_real(value(), a);
    else if (a == "--follow") cam.follow_robot = true;
    else if (a == "--cutaway") {
      const std::string v = value();
      if (v == "none") style.cutaway = render::Cutaway::None;
      else if (v == "hide") style.cutaway = render::Cutaway::Hide;
      else if (v == "fade") style.cutaway = render::Cutaway::Fade;
      else throw UsageError("--cutaway takes none, hide or fade, got '" + v + "'");
    } else if (a == "--cutaway-side") {
      const std::string v = value();
      if (v == "auto") style.cut_side = render::CutSide::Auto;
      else if (v == "above") style.cut_side = render::CutSide::Above;
      else if (v == "front") style.cut_side = render::CutSide::Front;
      else throw UsageError("--cutaway-side takes auto, above or front, got '" + v + "'");
    } else if (a == "--cutaway-margin") style.cut_margin_m = parse_real(value(), a);
    else if (a == "--cutaway-radius") style.cut_radius_m = parse_real(value(), a);
    else if (a == "--color") {
      const std::string v = value();
      if (v == "depth") style.particle_color = render::ParticleColor::Depth;
      else if (v == "speed") style.particle_color = render::ParticleColor::Speed;
      else if (v == "fixed") style.particle_color = render::ParticleColor::Fixed;
      else throw UsageError("--color takes depth, speed or fixed, got '" + v + "'");
    } else if (a == "--speed-max") style.speed_max_m_s = parse_real(value(), a);
    else if (a == "--xray") style.robot_xray = true;
    else if (a == "--floor") {
      const std::string v = value();
      if (v == "auto") style.floor = render::FloorMode::Auto;
      else if (v == "on") style.floor = render::FloorMode::On;
      else if (v == "off") style.floor = render::FloorMode::Off;
      else throw UsageError("--floor takes auto, on or off, got '" + v + "'");
    } else if (a == "--floor-z") style.floor_z_m = parse_real(value(), a);
    else if (a == "--no-overlay") style.overlay.enabled = false;
    else if (a == "--no-plots") style.overlay.com_plot = style.overlay.joint_plot = false;
    else if (a == "--label") labels.push_back(value());
    else if (a == "--title") title = value();
    else if (a == "--flat") style.lighting = false;
    else if (a == "--snapshots") snapshot_file = value();
    else if (a == "--quiet") quiet = true;
    else if (a.rfind("--", 0) == 0) throw UsageError("unknown option " + a);
    else runs.push_back(a);
  }
  (void)have_view;
  if (runs.empty()) throw UsageError("name a run directory");
  if (width < 16 || height < 16 || width > 8192 || height > 8192) throw UsageError("image size out of range (16 to 8192)");
  if (!snapshot_file.empty() && runs.size() > 1) throw UsageError("--snapshots takes one run");

  std::vector<Run> rs(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    Run& r = rs[k];
    r.path = !snapshot_file.empty() ? snapshot_file : find_snapshot_file(runs[k]);
    r.reader = std::make_unique<snapshots::Reader>();
    std::string why;
    if (!r.reader->open(r.path, &why)) throw InputFailure(why);
    r.cam = cam;
    r.label = k < labels.size() ? labels[k] : (runs.size() > 1 ? runs[k] : "");
    while (r.label.size() > 1 && r.label.back() == '/') r.label.pop_back();
    if (k >= labels.size() && runs.size() > 1) r.label = r.label.substr(r.label.rfind('/') + 1);
    if (!read_next(r, r.frame)) throw InputFailure(r.path + ": no frames");
    r.has_next = read_next(r, r.next);
  }
  // The first run sets the clock; the snapshot rate gives the default fps.
  double rate = 30;
  if (rs[0].has_next && rs[0].next.t > rs[0].frame.t) rate = 1.0 / (rs[0].next.t - rs[0].frame.t);
  if (!(fps > 0)) fps = rate / every;

  if (out_dir.empty()) out_dir = (is_dir(runs[0]) ? runs[0] : std::string(".")) + "/render_" + render::view_name(cam.view);
  if (png) make_dirs(out_dir);
  render::Renderer renderer(width, height);
  render::VideoPipe pipe;
  if (!video.empty()) {
    std::string why;
    const std::size_t slash = video.rfind('/');
    if (slash != std::string::npos) make_dirs(video.substr(0, slash));
    if (!pipe.open("ffmpeg", video, width, height, fps, 20, &why)) throw InputFailure(why);
  }
  const int n = static_cast<int>(rs.size());
  long long index = 0, written = 0;
  double render_s = 0, write_s = 0;
  while (true) {
    const double t = rs[0].frame.t;
    if (t > t_end + 1e-12) break;
    for (int k = 0; k < n; ++k) {
      Run& r = rs[k];
      // Other runs advance to their last frame at or before t.
      while (k > 0 && r.has_next && r.next.t <= t + 1e-9) {
        r.history.add(r.reader->header(), r.frame);
        std::swap(r.frame, r.next);
        r.has_next = read_next(r, r.next);
      }
      r.history.add(r.reader->header(), r.frame);
    }
    if (t >= t_start - 1e-12 && index % every == 0) {
      auto t0 = std::chrono::steady_clock::now();
      renderer.begin(style.background);
      for (int k = 0; k < n; ++k) {
        Run& r = rs[k];
        render::Viewport vp{k * width / n, 0, (k + 1) * width / n - k * width / n, height};
        if (!r.frozen) {
          r.cam = render::freeze_camera(r.cam, r.reader->header(), r.frame, vp.width, vp.height);
          r.frozen = true;
        }
        render::Style s = style;
        s.overlay.label = r.label;
        snapshots::Header h = r.reader->header();
        if (!title.empty()) h.scene = title;
        renderer.draw(h, r.frame, r.cam, s, &r.history, vp);
      }
      const std::vector<std::uint8_t>& rgb = renderer.finish();
      auto t1 = std::chrono::steady_clock::now();
      std::string why;
      if (png) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05lld.png", written);
        if (!render::write_png(out_dir + name, rgb, width, height, 1, &why)) throw InputFailure(why);
      }
      if (pipe.is_open() && !pipe.write(rgb)) {
        pipe.close(&why);
        throw InputFailure("ffmpeg stopped taking frames" + (why.empty() ? "" : ": " + why));
      }
      render_s += std::chrono::duration<double>(t1 - t0).count();
      write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      ++written;
      if (!quiet && isatty(2))
        std::fprintf(stderr, "\rscincus render: t = %.2f s, %lld frames", t, written);
    }
    ++index;
    if (!rs[0].has_next) break;
    std::swap(rs[0].frame, rs[0].next);
    rs[0].has_next = read_next(rs[0], rs[0].next);
  }
  std::string why;
  if (pipe.is_open() && !pipe.close(&why)) throw InputFailure(why);
  if (!quiet) {
    if (isatty(2)) std::fputc('\n', stderr);
    std::fprintf(stderr, "scincus render: %lld frames (%s view, %dx%d), %.1f ms render + %.1f ms write per frame%s%s%s\n",
                 written, render::view_name(cam.view), width, height, written ? 1e3 * render_s / written : 0.0,
                 written ? 1e3 * write_s / written : 0.0, png ? " -> " : "", png ? out_dir.c_str() : "",
                 video.empty() ? "" : (" and " + video).c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_main(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "scincus render: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const InputFailure& e) {
    std::fprintf(stderr, "scincus render: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus render: internal error: %s\n", e.what());
    return 1;
  }
}
