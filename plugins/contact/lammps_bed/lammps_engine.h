#pragma once
// A granular bed stepped by LAMMPS (its C library interface, over the MPI
// processes of the run) behind the DEM engine's contract (dem::EngineBase),
// so that the dem plugin's scene side (bed, bodies, outputs) runs unchanged
// on it. README.md says what is LAMMPS's and what is Scincus's in a step.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scincus/dem/types.h"
#include "hertz_coulomb/hertz_coulomb.h"  // the law LAMMPS expresses (plugins/dem_law)

namespace scincus::contact {

struct LammpsBedConfig {
  dem::EngineConfig engine;
  dem::HertzCoulomb::Params law;
  // neighbour lists: checked every step, rebuilt when a particle has moved
  // half the skin (engine.skin), as the dem engine does
  int max_types = 16;
  std::string log_path;  // LAMMPS's log file; empty: none  // distinct particle radii (LAMMPS atom types) accepted
  // A Scincus engine of the same law for what LAMMPS does not report: each
  // particle's contact force and count for snapshots (particle_contacts).
  std::function<std::unique_ptr<dem::EngineBase>()> make_reference_engine;
};

/// The LAMMPS side of the bed. Every MPI process of the run holds one and
/// calls every method in the same order (the collective calls match): the
/// World and its bodies are the same on every process.
class LammpsEngine final : public dem::EngineBase {
 public:
  explicit LammpsEngine(LammpsBedConfig config);
  ~LammpsEngine() override;
  LammpsEngine(const LammpsEngine&) = delete;
  LammpsEngine& operator=(const LammpsEngine&) = delete;

  static int mpi_rank();
  static int mpi_size();
  /// The LAMMPS library's version (yyyymmdd).
  static int library_version();

  const char* law_name() const override { return dem::HertzCoulomb::kName; }
  void set_particles(const dem::ParticleArrays& particles) override;
  dem::ParticleArrays particles() const override;
  int count() const override { return static_cast<int>(radius_.size()); }
  void set_dt(double dt) override;
  double dt() const override { return cfg_.engine.dt; }
  void set_gravity(const double g[3]) override;
  void set_threads(int) override {}  // LAMMPS runs on MPI processes, one thread each
  void set_container(const dem::Container& c) override;
  void set_sleep(const dem::SleepConfig& sleep) override;
  void set_bodies(const std::vector<dem::BodyState>& bodies) override { bodies_ = bodies; }
  void run(int steps) override;
  const std::vector<dem::BodyLoad>& body_loads() const override { return loads_; }
  double time_s() const override { return time_; }
  dem::EngineStats stats() const override;
  double contact_duration_s(double m_eff, double r_eff, double v) const override;
  dem::BedView view() const override;
  dem::ParticleContacts particle_contacts() const override;
  std::string law_description() const override;
  std::string bed_law_description() const override;
  void save_state(StateWriter&) const override;
  void load_state(StateReader&) override;

  /// One LAMMPS step's coupling, called by fix external after LAMMPS's
  /// pair and wall forces: body contacts of the local particles, then the
  /// integration (public for the C callback only).
  void couple_step(long long step, int nlocal);

 private:
  void command(const std::string& line) const;
  void create_walls();
  void gather() const;

  LammpsBedConfig cfg_;
  void* lmp_ = nullptr;
  // the particles as set (LAMMPS atom tag k + 1 is entry k)
  std::vector<double> radius_;
  std::vector<std::int32_t> id_;
  std::vector<int> type_of_;         // LAMMPS type of entry k
  std::vector<double> type_radius_;  // radius of type t + 1
  std::vector<std::string> wall_fixes_;
  std::vector<dem::BodyState> bodies_;
  std::vector<dem::BodyLoad> loads_;
  long long run_start_step_ = 0, steps_ = 0;
  double time_ = 0;
  struct BodyFrame {
    double m[9];     // rotation body -> world in this sub-step
    double half[3];  // half extents of its world-axis bounding box
  };
  std::vector<BodyFrame> body_matrix_;
  std::vector<dem::BodyState> bodies_at_step_;  // the bodies moved to the current sub-step
  bool first_run_ = true, has_coupling_fix_ = false;
  // the last fault seen in couple_step on this process (speed or NaN)
  int fault_ = 0;
  double fault_speed_ = 0;
  // gathered state (tag order), refreshed after every run
  mutable std::vector<double> x_, v_, w_;
  mutable std::vector<double> sx_, sy_, sz_, svx_, svy_, svz_, swx_, swy_, swz_;
  mutable bool gathered_ = false;
};

}  // namespace scincus::contact
