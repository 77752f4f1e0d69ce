// The `snapshots` sensor: compact binary snapshots of bodies and particles
// (snapshot_format.h, README.md) so `scincus render` can draw the run later
// with any camera, and a long simulation need not carry the renderer.
#include <sys/stat.h>

#include <scincus/scincus.h>

#include "sensor/snapshots/world_capture.h"

namespace scincus::sensors {

class Snapshots : public SensorPlugin {
 public:
  explicit Snapshots(const ParamSet& p)
      : p_(p), clock_(p.real("rate_hz")), particles_(p.boolean("particles")),
        encoding_(p.choice("encoding") == "float32" ? snapshots::Encoding::Float32 : snapshots::Encoding::Quantized16) {}

  void setup(World& world) override {
    if (world.output_dir().empty()) return;
    path_ = world.output_path("snapshots/" + instance_name + ".scsnap");
    std::vector<snapshots::Plane> planes;
    if (p_.has("floor_z_m")) {
      snapshots::Plane pl;
      pl.offset = p_.real("floor_z_m");
      planes.push_back(pl);
    }
    header_ = snapshots::capture_header(world, planes);
    std::string why;
    if (!writer_.open(path_, header_, &why)) throw SimulationError("snapshots: " + why);
    open_ = true;
    clock_.due(world.time_s());
    write(world);
  }

  void sample(World& world) override {
    if (!open_ || !clock_.due(world.time_s())) return;
    write(world);
  }

  // The snapshot file is one stream with a running frame count: not resumable yet.
  bool supports_checkpoint() const override { return false; }

  void finish(World& world) override {
    if (!open_) return;
    writer_.close();
    world.summary().set(instance_name + "_file", path_);
    world.summary().set(instance_name + "_frames", static_cast<long long>(frames_));
  }

 private:
  void write(World& world) {
    snapshots::capture_frame(world, frame_, particles_);
    frame_.index = static_cast<std::uint32_t>(frames_++);
    if (!writer_.write(frame_, encoding_)) throw SimulationError("snapshots: cannot write " + path_);
  }

  ParamSet p_;
  SampleClock clock_;
  bool particles_;
  snapshots::Encoding encoding_;
  std::string path_;
  snapshots::Header header_;
  snapshots::Frame frame_;
  snapshots::Writer writer_;
  bool open_ = false;
  long long frames_ = 0;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(snapshots) {
  using namespace scincus;
  ParamDecl floor = real_param("floor_z_m", 0.0, "m",
                               "an extra floor to record for the renderer (the scene's rigid floors are recorded anyway)");
  floor.default_value.reset();
  floor.optional = true;
  PluginInfo info{
      kind::kSensor, "snapshots", "1.0",
      "compact binary snapshots of bodies and particles (DIR/snapshots/<name>.scsnap) for `scincus render`",
      {
          real_param("rate_hz", 30.0, "Hz", "snapshots per second of simulated time").range(0, 1e6).above(0),
          bool_param("particles", true, "include the DEM bed's particles"),
          choice_param("encoding", "compact", {"compact", "float32"},
                       "particle positions and speeds: compact (16-bit, 8 bytes a particle) or float32 (16 bytes)"),
          floor,
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<sensors::Snapshots>(p); }};
  info.outputs = {
      summary_key("<instance>_file", "", "path of the snapshot file (with an output directory)"),
      summary_key("<instance>_frames", "", "frames written: one at the start, then one every 1/rate_hz"),
      output_file("snapshots/<instance>.scsnap", "binary snapshots of bodies and particles for `scincus render`"),
  };
  registry.add(std::move(info));
}
