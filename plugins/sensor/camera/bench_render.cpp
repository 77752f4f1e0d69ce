// bench_render_frame: milliseconds per 1280x720 frame (with the overlay) for
// synthetic beds of N particles: the study's full bed (188 x 62 PD filled
// 24 PD deep: about 300k) and a reduced one (about 20k), each with the
// seven-segment robot buried in it. Prints JSON.
//   bench_render_frame [--frames K] [--width W] [--height H] [--particles N]...
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "render.h"

using namespace scincus;

namespace {

// CPU time of the whole process (all of llvmpipe's threads).
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// A bed of about n particles filling the study's container shape (188 x 62
// PD footprint scaled to n), on a jittered lattice at packing ~0.6, with a
// buried seven-segment robot bent into a wave.
void synthetic_scene(long long n, snapshots::Header& h, snapshots::Frame& f) {
  const double pd = 0.00587;
  const double a = 1.12 * pd;  // lattice spacing
  // the study's container shape (188 x 62 x 24), scaled to hold n particles
  const double s = std::cbrt(static_cast<double>(n) / (188.0 * 62 * 24));
  const int nx = std::max(4, static_cast<int>(std::lround(188 * s))), ny = std::max(4, static_cast<int>(std::lround(62 * s)));
  const int nz = std::max(2, static_cast<int>(std::ceil(static_cast<double>(n) / (nx * ny))));
  h = snapshots::Header();
  h.scene = "bench_" + std::to_string(n);
  h.has_container = 1;
  h.lo[0] = h.lo[1] = h.lo[2] = 0;
  h.hi[0] = nx * a;
  h.hi[1] = ny * a;
  h.hi[2] = 1e3;
  h.floor = h.side_x = h.side_y = 1;
  h.surface_z = nz * a;
  h.has_gait = 1;
  h.gait_frequency_hz = 0.5;
  f = snapshots::Frame();
  unsigned long long st = 12345;
  auto rnd = [&]() {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  long long placed = 0;
  for (int k = 0; k < nz && placed < n; ++k)
    for (int j = 0; j < ny && placed < n; ++j)
      for (int i = 0; i < nx && placed < n; ++i, ++placed) {
        f.x.push_back(static_cast<float>((i + 0.5 + 0.1 * (rnd() - 0.5)) * a));
        f.y.push_back(static_cast<float>((j + 0.5 + 0.1 * (rnd() - 0.5)) * a));
        f.z.push_back(static_cast<float>((k + 0.5) * a));
        f.r.push_back(static_cast<float>(rnd() < 0.5 ? 0.5 * 0.00581 : 0.5 * 0.00593));
        f.speed.push_back(static_cast<float>(0.01 * rnd()));
      }
  const int segs = 7;
  const double L = 0.48, seg = L / segs;
  const double cx = 0.5 * h.hi[0], cy = 0.5 * h.hi[1], cz = std::max(0.03, h.surface_z - 0.04 - 0.027);
  for (int i = 0; i < segs; ++i) {
    snapshots::BodyInfo b;
    b.name = "segment_" + std::to_string(i);
    b.shape = 2;
    b.robot = 1;
    b.length = seg;
    b.width = 0.028;
    b.height = 0.054;
    b.mass = 0.83 / segs;
    h.bodies.push_back(b);
    h.robot_segments.push_back(i);
    const double x = cx + 0.5 * L - (i + 0.5) * seg, yaw = 0.5 * std::sin(2 * M_PI * i / segs);
    const double y = cy + 0.05 * std::sin(2 * M_PI * i / segs);
    const double pose[7] = {x, y, cz, std::cos(0.5 * yaw), 0, 0, std::sin(0.5 * yaw)};
    f.body_pose.insert(f.body_pose.end(), pose, pose + 7);
  }
  h.robot_length = L;
  h.segment_length = seg;
  h.joints = segs - 1;
  f.joint_angle.assign(segs - 1, 0.2f);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 5, width = 1280, height = 720;
  std::vector<long long> counts;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (a == "--width" && i + 1 < argc) width = std::atoi(argv[++i]);
    else if (a == "--height" && i + 1 < argc) height = std::atoi(argv[++i]);
    else if (a == "--particles" && i + 1 < argc) counts.push_back(std::atoll(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_render_frame [--frames K] [--width W] [--height H] [--particles N]...\n");
      return 2;
    }
  }
  if (counts.empty()) counts = {300000, 20000};
  render::Renderer renderer(width, height);
  std::printf("{\n  \"width\": %d, \"height\": %d, \"frames\": %d,\n  \"cases\": [\n", width, height, frames);
  bool first = true;
  for (long long n : counts) {
    snapshots::Header h;
    snapshots::Frame f;
    synthetic_scene(n, h, f);
    struct Case {
      const char* name;
      render::View view;
      render::Cutaway cut;
    } cases[] = {{"top_cutaway", render::View::Top, render::Cutaway::Hide},
                 {"top", render::View::Top, render::Cutaway::None},
                 {"perspective", render::View::Perspective, render::Cutaway::None},
                 {"perspective_fade", render::View::Perspective, render::Cutaway::Fade}};
    for (const Case& c : cases) {
      render::CameraSpec cam;
      cam.view = c.view;
      render::Style style;
      style.cutaway = c.cut;
      style.robot_xray = c.view == render::View::Top;
      render::OverlayHistory hist;
      double total = 0, png_total = 0, cpu_total = 0;
      std::size_t drawn = 0;
      render::Renderer::Timing sum;
      for (int k = -1; k < frames; ++k) {  // one warm-up frame
        f.t = 0.1 * (k + 1);
        hist.add(h, f);
        const double c0 = cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        renderer.begin(style.background);
        renderer.draw(h, f, cam, style, &hist);
        const std::vector<std::uint8_t>& rgb = renderer.finish();
        const auto t1 = std::chrono::steady_clock::now();
        const double c1 = cpu_seconds();
        std::string why;
        render::write_png("/tmp/bench_render_frame.png", rgb, width, height, 1, &why);
        const auto t2 = std::chrono::steady_clock::now();
        if (k < 0) continue;
        total += std::chrono::duration<double>(t1 - t0).count();
        cpu_total += c1 - c0;
        drawn = renderer.timing().particles_drawn;
        png_total += std::chrono::duration<double>(t2 - t1).count();
        const auto& tm = renderer.timing();
        sum.prepare_s += tm.prepare_s; sum.gl_s += tm.gl_s; sum.overlay_s += tm.overlay_s; sum.readback_s += tm.readback_s;
      }
      std::printf("%s    {\"particles\": %lld, \"view\": \"%s\", \"ms_per_frame\": %.2f, \"ms_png_level1\": %.2f, "
                  "\"drawn\": %zu, \"cpu_ms_per_frame\": %.2f, \"ms_prepare\": %.2f, \"ms_gl\": %.2f, \"ms_overlay_and_finish\": %.2f, \"ms_readback\": %.2f}",
                  first ? "" : ",\n", static_cast<long long>(f.x.size()), c.name, 1e3 * total / frames,
                  1e3 * png_total / frames, drawn, 1e3 * cpu_total / frames, 1e3 * sum.prepare_s / frames, 1e3 * sum.gl_s / frames,
                  1e3 * sum.overlay_s / frames, 1e3 * sum.readback_s / frames);
      first = false;
      std::fflush(stdout);
    }
  }
  std::printf("\n  ]\n}\n");
  return 0;
}
