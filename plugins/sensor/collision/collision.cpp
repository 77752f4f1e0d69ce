// Collision sensor for the validation scenes: watches one particle of the DEM
// bed (World service dem::BedView) against another particle or against the container
// wall nearest to it, and reports the first contact's coefficient of
// restitution and duration.
//
//   overlap(t) = r_a + r_b - |x_a - x_b|     (pair)
//              = r_a - distance to the wall  (wall: the nearest active wall)
//   contact start/end: linear interpolation of the overlap's sign change
//   between samples (every world step);
//   restitution = -(v_n after) / (v_n before), v_n the normal relative speed
//   sampled just before the contact and just after it.
#include <cmath>
#include <limits>
#include <scincus/scincus.h>

#include "scincus/dem/types.h"

namespace scincus::sensors {

class Collision : public SensorPlugin {
 public:
  bool supports_checkpoint() const override { return true; }
  explicit Collision(const ParamSet& p) : a_(p.integer("particle")), b_(p.integer("other")) {}

  void setup(World& world) override {
    bed_ = world.find_service<dem::BedView>();
    if (!bed_) throw InputError("collision sensor: needs a dem contact plugin (no 'dem.bed' service)");
    if (a_ < 0 || a_ >= bed_->count || b_ >= bed_->count)
      throw InputError("collision sensor: particle index out of range (the bed has " +
                       std::to_string(bed_->count) + " particles)");
    series_ = world.open_series(instance_name, {"t_s", "overlap_m", "normal_speed_m_s"});
    sample_state(world.time_s(), prev_overlap_, prev_vn_);
    prev_t_ = world.time_s();
  }

  void sample(World& world) override {
    double ov, vn;
    const double t = world.time_s();
    sample_state(t, ov, vn);
    series_.append({t, ov, vn});
    if (state_ == 0 && prev_overlap_ <= 0 && ov > 0) {
      t_start_ = prev_t_ + (t - prev_t_) * (-prev_overlap_) / (ov - prev_overlap_);
      v_before_ = prev_vn_;
      state_ = 1;
    } else if (state_ == 1 && ov <= 0) {
      t_end_ = prev_t_ + (t - prev_t_) * prev_overlap_ / (prev_overlap_ - ov);
      v_after_ = vn;
      state_ = 2;
    }
    prev_overlap_ = ov;
    prev_vn_ = vn;
    prev_t_ = t;
  }

  void save_state(StateWriter& out) const override {
    out.value<std::int32_t>(state_);
    for (double v : {prev_overlap_, prev_vn_, prev_t_, t_start_, t_end_, v_before_, v_after_}) out.value(v);
  }
  void load_state(StateReader& in) override {
    state_ = in.value<std::int32_t>();
    for (double* v : {&prev_overlap_, &prev_vn_, &prev_t_, &t_start_, &t_end_, &v_before_, &v_after_}) in.value(*v);
  }

  void finish(World& world) override {
    Summary& s = world.summary();
    if (state_ == 2) {
      s.set("restitution_coefficient", -v_after_ / v_before_);
      s.set("contact_duration_s", t_end_ - t_start_);
    } else {
      s.set("restitution_coefficient", std::numeric_limits<double>::quiet_NaN());
      s.set("contact_duration_s", std::numeric_limits<double>::quiet_NaN());
    }
    s.set("approach_speed_m_s", v_before_);
  }

 private:
  int find(long long id) const {
    for (int i = 0; i < bed_->count; ++i)
      if (bed_->id[i] == id) return i;
    throw SimulationError("collision sensor: particle " + std::to_string(id) + " not in the bed");
  }
  // overlap and approach speed (positive while approaching)
  void sample_state(double, double& overlap, double& vn) const {
    const int i = find(a_);
    const double x[3] = {bed_->x_at(i), bed_->y_at(i), bed_->z_at(i)}, v[3] = {bed_->vx_at(i), bed_->vy_at(i), bed_->vz_at(i)};
    if (b_ >= 0) {
      const int j = find(b_);
      const double d[3] = {x[0] - bed_->x_at(j), x[1] - bed_->y_at(j), x[2] - bed_->z_at(j)};
      const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      overlap = bed_->radius_at(i) + bed_->radius_at(j) - dist;
      const double dv[3] = {v[0] - bed_->vx_at(j), v[1] - bed_->vy_at(j), v[2] - bed_->vz_at(j)};
      vn = -(dv[0] * d[0] + dv[1] * d[1] + dv[2] * d[2]) / dist;
      return;
    }
    const dem::Container& c = bed_->container;
    double best = std::numeric_limits<double>::infinity();
    vn = 0;
    auto wall = [&](bool on, int axis, double sign, double plane) {
      if (!on) return;
      const double dist = sign * (x[axis] - plane);
      if (dist < best) { best = dist; vn = -sign * v[axis]; }
    };
    wall(c.floor, 2, 1, c.lo[2]);
    wall(c.lid, 2, -1, c.hi[2]);
    wall(c.side_x, 0, 1, c.lo[0]);
    wall(c.side_x, 0, -1, c.hi[0]);
    wall(c.side_y, 1, 1, c.lo[1]);
    wall(c.side_y, 1, -1, c.hi[1]);
    overlap = bed_->radius_at(i) - best;
  }

  long long a_, b_;
  const dem::BedView* bed_ = nullptr;
  Series series_;
  int state_ = 0;
  double prev_overlap_ = 0, prev_vn_ = 0, prev_t_ = 0;
  double t_start_ = NAN, t_end_ = NAN, v_before_ = NAN, v_after_ = NAN;
};

}  // namespace scincus::sensors

SCINCUS_PLUGIN_LIBRARY(collision) {
  using namespace scincus;
  PluginInfo info{
      kind::kSensor, "collision", "1.0",
      "first contact of a DEM particle with another or with the nearest wall: restitution and duration",
      {
          int_param("particle", 0, "id of the watched particle").at_least(0),
          int_param("other", 1, "id of the other particle; -1: the container wall nearest to it").at_least(-1),
      },
      [](const ParamSet& p) -> std::unique_ptr<PluginBase> { return std::make_unique<sensors::Collision>(p); }};
  info.outputs = {
      series_column("t_s", "s", "simulated time (every step)"),
      series_column("overlap_m", "m", "overlap: r_a + r_b - |x_a - x_b| (pair), r_a - distance to the wall"),
      series_column("normal_speed_m_s", "m/s", "normal relative speed, positive while approaching"),
      summary_key("restitution_coefficient", "1",
                  "-(v_n after) / (v_n before) of the first contact (null without a complete contact)"),
      summary_key("contact_duration_s", "s", "duration of the first contact (null without a complete contact)"),
      summary_key("approach_speed_m_s", "m/s", "normal approach speed just before the contact (null: none)"),
  };
  registry.add(std::move(info));
}
