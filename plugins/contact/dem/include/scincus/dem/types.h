#pragma once
// Scincus DEM: the types shared by the `dem` contact plugin, the pair-law
// plugins (kind "dem_law") and any plugin that reads the bed.
//
// Layering:
//   * a pair law is a small struct (see README.md, "Writing a pair law");
//   * `Engine<Law>` (engine.h) is the whole DEM loop as a template over it, so
//     the law is inlined into the contact kernel (no virtual call per contact);
//   * a law library registers a plugin of kind "dem_law" deriving from
//     `LawPlugin`; its `make_engine` instantiates `Engine<Law>` and returns it
//     as an `EngineBase` (virtual calls once per step, never per contact);
//   * the `dem` contact plugin builds and prepares the bed through EngineBase.
//
// Units: SI throughout (m, kg, s, N, rad).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scincus/body.h"
#include "scincus/plugin.h"
#include "scincus/state.h"

namespace scincus::dem {

/// The rectangular container: floor at lo[2], side walls at lo/hi in x and y,
/// an optional lid at hi[2]. A wall that is switched off does not push.
struct Container {
  double lo[3] = {0, 0, 0};
  double hi[3] = {1, 1, 1};
  bool floor = true;
  bool side_x = true;  // walls at x = lo[0] and x = hi[0]
  bool side_y = true;  // walls at y = lo[1] and y = hi[1]
  bool lid = false;    // wall at z = hi[2]
};

/// Particle data for import and export, in one order (SoA). `id` is the
/// particle's stable number (the engine reorders particles in memory).
struct ParticleArrays {
  std::vector<double> x, y, z, radius, vx, vy, vz, wx, wy, wz;
  std::vector<std::int32_t> id;
  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &z, &radius, &vx, &vy, &vz, &wx, &wy, &wz}) a->resize(n);
    id.resize(n);
  }
  void push(double px, double py, double pz, double r, double pvx = 0, double pvy = 0,
            double pvz = 0, double pwx = 0, double pwy = 0, double pwz = 0) {
    x.push_back(px); y.push_back(py); z.push_back(pz); radius.push_back(r);
    vx.push_back(pvx); vy.push_back(pvy); vz.push_back(pvz);
    wx.push_back(pwx); wy.push_back(pwy); wz.push_back(pwz);
    id.push_back(static_cast<std::int32_t>(id.size()));
  }
};

/// What the engine knows of a World body for contacts: shape and state at
/// the start of `run`. Inside a run of several sub-steps the body moves
/// kinematically with these velocities.
struct BodyState {
  int shape = 0;  // 0 sphere, 1 box, 2 segment prism (scincus::ShapeKind order)
  double radius = 0;             // sphere
  double half[3] = {0, 0, 0};    // box half extents (body frame)
  double length = 0, width = 0, height = 0;  // segment prism (body.h)
  double pos[3] = {0, 0, 0};     // centre of mass, world
  double q[4] = {1, 0, 0, 0};    // orientation quaternion w, x, y, z (body -> world)
  double v[3] = {0, 0, 0};       // linear velocity of the centre of mass
  double w[3] = {0, 0, 0};       // angular velocity, world frame
  // m: the surface offset inward (signed distance + inset), so a body can
  // grow to its size among the particles (the dem plugin's `insertion: grow`)
  double inset = 0;
};

/// What the bed did to one body during `run`: force and torque about the
/// body's centre of mass, averaged over the sub-steps of the run.
struct BodyLoad {
  double force[3] = {0, 0, 0};
  double torque[3] = {0, 0, 0};
  long long contacts = 0;  // particle contacts summed over the sub-steps
  // The part of `force` from contacts on a segment prism's end caps (beyond
  // its straight part): what a lone rod meets and a segment of a chain, whose
  // ends are joined to its neighbours', mostly does not.
  double end_force[3] = {0, 0, 0};
  // The part of `end_force` on the cap at the body's +x end (a chain's head
  // front): with it, which cap of a lone rod ploughs and which trails.
  double front_end_force[3] = {0, 0, 0};

  // One contact's force Fb and torque Tb on body b, at the body-frame axial
  // coordinate x_body_m of its contact point (a segment prism's caps lie
  // beyond half its length, the front one on +x).
  void add_contact(const BodyState& b, double x_body_m, const double Fb[3], const double Tb[3]) {
    for (int k = 0; k < 3; ++k) { force[k] += Fb[k]; torque[k] += Tb[k]; }
    if (b.shape == 2 && std::fabs(x_body_m) > 0.5 * b.length) {
      for (int k = 0; k < 3; ++k) end_force[k] += Fb[k];
      if (x_body_m > 0)
        for (int k = 0; k < 3; ++k) front_end_force[k] += Fb[k];
    }
    ++contacts;
  }
};

/// A World service (World::find_service<dem::BodyLoadsView>()): the bed's
/// loads on the World bodies in the last step, (*loads)[k] on body (*handles)[k].
struct BodyLoadsView {
  static constexpr const char* kServiceName = "scincus.dem.BodyLoadsView/2";  // 2: BodyLoad::front_end_force
  const std::vector<BodyLoad>* loads = nullptr;
  const std::vector<BodyHandle>* handles = nullptr;
  const BodyLoad* find(BodyHandle h) const {
    if (!loads || !handles) return nullptr;
    for (std::size_t k = 0; k < handles->size() && k < loads->size(); ++k)
      if ((*handles)[k] == h) return &(*loads)[k];
    return nullptr;
  }
};

struct EngineConfig {
  Container container;
  double density = 1060.0;        // kg/m^3, every particle
  double gravity[3] = {0, 0, -9.81};
  double dt = 1e-5;               // s, one engine step
  double skin = 4e-4;             // m, Verlet skin
  int threads = 1;
  double max_speed = 20.0;        // m/s; faster is a fault ("impossible energy")
  bool wall_friction_body = false;  // container walls use mu_bp (else mu_pp)
  // The rolling part of a particle-particle or particle-wall slip from the
  // full radii (r_i w_i + r_j w_j, as LAMMPS's pair granular and fix
  // wall/gran) instead of the contact point's levers r - delta/2 (the
  // default; the torque lever is r - delta/2 either way).
  bool slip_at_full_radius = false;
};

/// Sleeping particles (an approximation, off unless speed_m_s > 0): at each
/// neighbour rebuild a particle slower than speed_m_s (translation, and its
/// rim's speed r |w|) for `checks` rebuilds in a row, farther than
/// body_distance_m from every body's bounding sphere, falls asleep: its
/// velocity is set to zero and it is neither integrated nor given pair forces
/// with other sleepers, so a still bed costs only its neighbour lists. It
/// wakes at a rebuild when a body's bounding sphere comes within
/// body_distance_m or a touching awake neighbour is faster than speed_m_s,
/// and at once when a body touches it. Rebuilds come at least every
/// check_every_steps (counted from step 0). Not with tangential history.
struct SleepConfig {
  double speed_m_s = 0;        // 0: no particle sleeps
  double body_distance_m = 0;  // m from a body's bounding sphere: never asleep closer
  int checks = 4;              // consecutive slow rebuilds before sleeping
  int check_every_steps = 200; // a rebuild (and check) at least this often, so a still bed also sleeps
};

/// Counters and energies (on demand; not in the hot loop).
struct EngineStats {
  long long steps = 0;
  long long rebuilds = 0;
  long long pairs = 0;          // entries of the half neighbour list
  double kinetic_J = 0;         // translational + rotational
  double kinetic_trans_J = 0;
  double potential_gravity_J = 0;  // sum m g.(-x)
  double elastic_J = 0;         // sum of the law's elastic energy (NaN if the law has none)
  double max_speed = 0;
  double mean_mass = 0;
  std::size_t bytes = 0;        // heap held by the engine's arrays
  // Wall time spent in each phase of the steps since the engine was made
  // (thread 0's clock; a phase includes waiting for the slowest thread).
  double pair_forces_wall_s = 0;
  double body_contacts_wall_s = 0;
  double neighbor_rebuild_wall_s = 0;
  double integration_wall_s = 0;
  long long asleep = 0;                // particles asleep now (SleepConfig)
  double asleep_fraction_mean = 0;     // mean over the sleep checks so far (0 without)
  // Largest share of the neighbour list's pairs that one thread holds (its
  // share of the pair-force work; 1/threads when balanced).
  double busiest_thread_pair_share = 0;
};

/// The bed as other plugins see it: World::find_service<dem::BedView>().
/// `count` particles in the engine's current memory order (which changes when
/// the neighbour list is rebuilt): read the view each time you use it and
/// identify particles by `id`. Valid between steps. Particle i's quantities
/// are x[i * stride], y[i * stride], ... (the DEM engine keeps each particle's
/// state in one record, stride 10; another engine may give 1): read them
/// with x_at(i) and the like. `id` has stride 1.
struct BedView {
  static constexpr const char* kServiceName = "scincus.dem.BedView/2";
  int count = 0;
  int stride = 1;  // doubles from one particle's x (y, z, radius, ...) to the next's
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* radius = nullptr;
  const double* vx = nullptr;
  const double* vy = nullptr;
  const double* vz = nullptr;
  const double* wx = nullptr;
  const double* wy = nullptr;
  const double* wz = nullptr;
  const std::int32_t* id = nullptr;
  Container container;
  double density = 0;       // kg/m^3
  double surface_z = NAN;   // levelled surface height of a prepared bed (m); NaN otherwise
  double packing_fraction = NAN;
  double time_s = 0;        // engine time

  double x_at(int i) const { return x[at(i)]; }
  double y_at(int i) const { return y[at(i)]; }
  double z_at(int i) const { return z[at(i)]; }
  double radius_at(int i) const { return radius[at(i)]; }
  double vx_at(int i) const { return vx[at(i)]; }
  double vy_at(int i) const { return vy[at(i)]; }
  double vz_at(int i) const { return vz[at(i)]; }
  double wx_at(int i) const { return wx[at(i)]; }
  double wy_at(int i) const { return wy[at(i)]; }
  double wz_at(int i) const { return wz[at(i)]; }

 private:
  std::size_t at(int i) const { return static_cast<std::size_t>(stride) * static_cast<std::size_t>(i); }
};

/// Each particle's contacts now (EngineBase::particle_contacts), in the
/// engine's memory order (as BedView): the total contact force on it (N;
/// other particles, container walls and bodies, gravity excluded) and how
/// many surfaces it touches (overlap > 0).
struct ParticleContacts {
  std::vector<double> fx, fy, fz;
  std::vector<std::int32_t> count;
};

/// The engine seen from outside: one virtual call per step (or per run of
/// steps), never per particle or per contact.
class EngineBase {
 public:
  virtual ~EngineBase() = default;
  virtual const char* law_name() const = 0;
  virtual void set_particles(const ParticleArrays& particles) = 0;
  /// Current particles, in id order.
  virtual ParticleArrays particles() const = 0;
  virtual int count() const = 0;
  virtual void set_dt(double dt) = 0;
  virtual double dt() const = 0;
  virtual void set_gravity(const double g[3]) = 0;
  virtual void set_threads(int threads) = 0;
  virtual void set_container(const Container& c) = 0;
  /// Throws InputError for a law with tangential history (SleepConfig).
  virtual void set_sleep(const SleepConfig& sleep) = 0;
  /// Bodies the particles touch (replaces the previous set).
  virtual void set_bodies(const std::vector<BodyState>& bodies) = 0;
  /// Advances `steps` engine steps; bodies move kinematically meanwhile and
  /// body_loads() then holds the force and torque averaged over the steps.
  /// Throws scincus::SimulationError on a fault.
  virtual void run(int steps) = 0;
  virtual const std::vector<BodyLoad>& body_loads() const = 0;
  virtual double time_s() const = 0;
  virtual EngineStats stats() const = 0;
  /// Undamped contact duration of the law for a head-on contact of reduced
  /// mass m_eff, effective radius r_eff and approach speed v (s).
  virtual double contact_duration_s(double m_eff, double r_eff, double v) const = 0;
  virtual BedView view() const = 0;
  /// Every particle's contact force and contact count, evaluated by the law
  /// on the current positions and velocities (with contact history: the
  /// springs as the last step left them): the forces the next step starts
  /// from. On demand and serial (one pass over a cell grid built for the
  /// call, O(particles)), for snapshots: the step loop keeps no per-particle
  /// force, so it costs the simulation nothing.
  virtual ParticleContacts particle_contacts() const = 0;
  /// Canonical text of the law and its parameters (logs).
  virtual std::string law_description() const = 0;
  /// The part of law_description() that a bed preparation depends on (the
  /// bed cache key): beds are poured without bodies, so a body-only
  /// parameter such as mu_bp matters only when the walls use it.
  virtual std::string bed_law_description() const = 0;
  /// Everything a resumed run needs to continue bit-identically at the same
  /// thread count: particles in memory order, the neighbour list's reference
  /// positions, time and counters. load_state rebuilds the list from those.
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

/// A plugin of kind "dem_law". Its factory returns one of these; the `dem`
/// plugin calls make_engine. Implement it with LawPluginT<Law> (engine.h).
class LawPlugin : public PluginBase {
 public:
  // Bump when EngineBase/BedView/BodyState/BodyLoad/EngineStats/EngineConfig change (5: particle_contacts;
  // 6: phase wall times; 7: sleeping particles; 8: EngineConfig::slip_at_full_radius; 9:
  // BodyLoad::front_end_force).
  static constexpr int kAbi = 9;
  virtual int abi() const { return kAbi; }
  virtual std::unique_ptr<EngineBase> make_engine(const EngineConfig& config) const = 0;
  virtual std::string description() const = 0;
};

/// Mass and moment of inertia of a solid sphere.
inline double sphere_mass(double density, double r) { return density * (4.0 / 3.0) * M_PI * r * r * r; }

}  // namespace scincus::dem
