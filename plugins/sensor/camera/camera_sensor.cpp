// The `camera` sensor: renders the world offscreen (OSMesa, no display, no
// GPU) at a rate of simulated time, with a Dear ImGui overlay, to PNG frames
// and an MP4 fed to ffmpeg through a pipe. See README.md.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <scincus/scincus.h>

#include "camera_params.h"
#include "render.h"
#include "sensor/snapshots/world_capture.h"

namespace scincus::sensors {

class Camera : public SensorPlugin {
 public:
  explicit Camera(const ParamSet& p) : p_(p) {
    render::camera_from_params(p, cam_, style_, out_);
    clock_ = SampleClock(out_.rate_hz);
  }

  void setup(World& world) override {
    if (world.output_dir().empty()) return;  // nothing to write: render nothing
    const std::string folder = out_.folder.empty() ? instance_name : out_.folder;
    dir_ = world.output_dir() + "/" + folder;
    if (out_.png) make_directories(dir_);
    header_ = snapshots::capture_header(world);
    try {
      renderer_ = std::make_unique<render::Renderer>(out_.width, out_.height);
    } catch (const std::exception& e) {
      throw p_.error("view", e.what());
    }
    if (out_.video) {
      std::string why;
      const double fps = out_.fps > 0 ? out_.fps : out_.rate_hz;
      video_path_ = world.output_dir() + "/" + folder + ".mp4";
      if (!video_.open(out_.ffmpeg, video_path_, out_.width, out_.height, fps, out_.crf, &why))
        throw p_.error("video", why);
    }
    clock_.due(world.time_s());
    render(world);
  }

  void sample(World& world) override {
    if (!renderer_ || !clock_.due(world.time_s())) return;
    render(world);
  }

  // A video goes through one ffmpeg process that a resumed run cannot rejoin.
  bool supports_checkpoint() const override { return false; }

  void finish(World& world) override {
    if (!renderer_) return;
    Summary& s = world.summary();
    std::string why;
    if (video_.is_open() && !video_.close(&why)) world.log(World::LogLevel::Warning, "camera", why);
    const std::string key = instance_name;
    s.set(key + "_frames", static_cast<long long>(frames_));
    if (!video_path_.empty()) s.set(key + "_video", video_path_);
    if (frames_ > 0) {
      s.set(key + "_render_ms_per_frame", 1e3 * render_s_ / frames_);
      s.set(key + "_write_ms_per_frame", 1e3 * write_s_ / frames_);
    }
  }

 private:
  void render(World& world) {
    using Clock = std::chrono::steady_clock;
    auto t0 = Clock::now();
    snapshots::capture_frame(world, frame_);
    frame_.index = static_cast<std::uint32_t>(frames_);
    if (frames_ == 0) cam_ = render::freeze_camera(cam_, header_, frame_, out_.width, out_.height);
    history_.add(header_, frame_);
    renderer_->begin(style_.background);
    renderer_->draw(header_, frame_, cam_, style_, &history_);
    const std::vector<std::uint8_t>& rgb = renderer_->finish();
    auto t1 = Clock::now();
    if (out_.png && frames_ % out_.png_every == 0) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%05lld.png", frames_);
      std::string why;
      if (!render::write_png(dir_ + name, rgb, out_.width, out_.height, out_.png_level, &why))
        throw SimulationError("camera: " + why);
    }
    if (video_.is_open() && !video_.write(rgb)) {
      std::string why;
      video_.close(&why);
      throw SimulationError("camera: ffmpeg stopped taking frames for " + video_path_ + (why.empty() ? "" : ": " + why));
    }
    auto t2 = Clock::now();
    render_s_ += std::chrono::duration<double>(t1 - t0).count();
    write_s_ += std::chrono::duration<double>(t2 - t1).count();
    ++frames_;
  }

  ParamSet p_;
  render::CameraSpec cam_;
  render::Style style_;
  render::CameraOutput out_;
  SampleClock clock_;
  std::string dir_, video_path_;
  snapshots::Header header_;
  snapshots::Frame frame_;
  render::OverlayHistory history_;
  std::unique_ptr<render::Renderer> renderer_;
  render::VideoPipe video_;
  long long frames_ = 0;
  double render_s_ = 0, write_s_ = 0;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(camera) {
  using namespace scincus;
  PluginInfo info{kind::kSensor, "camera", "1.0",
                  "offscreen renders (OSMesa) with a Dear ImGui overlay to PNG frames and MP4",
                  render::camera_param_decls(),
                  [](const ParamSet& p) -> std::unique_ptr<PluginBase> {
                    return std::make_unique<sensors::Camera>(p);
                  }};
  info.outputs = {
      summary_key("<instance>_frames", "", "frames rendered (with an output directory)"),
      summary_key("<instance>_video", "", "with video: true: path of the MP4"),
      summary_key("<instance>_render_ms_per_frame", "ms", "wall-clock time to render a frame, mean"),
      summary_key("<instance>_write_ms_per_frame", "ms", "wall-clock time to write a frame (PNG, video pipe), mean"),
      output_file("<instance>/frame_<j>.png",
                  "with png: true: every png_every-th frame from frame_00000.png (folder: `folder` if set)"),
      output_file("<instance>.mp4", "with video: true: the MP4 (ffmpeg, libx264; named `folder` if set)"),
  };
  registry.add(std::move(info));
}
