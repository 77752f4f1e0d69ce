// The bed in LAMMPS. Per step LAMMPS computes the particle-particle
// (`pair_style granular`) and particle-wall (`fix wall/gran granular`)
// forces of the study's law with its own neighbour lists and domain
// decomposition; then fix external calls couple_step, which adds the
// particle-body contacts (the dem engine's geometry and law, on each
// process's own particles) and integrates as the dem engine does
// (symplectic Euler), so that the two engines differ only by LAMMPS's
// force arithmetic. README.md has the mapping of the law.
#define LAMMPS_LIB_MPI 1
#include "lammps_engine.h"

#include <dlfcn.h>
#include <lammps/library.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "scincus/dem/engine.h"
#include "scincus/error.h"

namespace scincus::contact {

namespace {

using dem::HertzCoulomb;

void finalize_mpi() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

// One MPI for the whole process, started by the first engine: as a plugin
// loaded with RTLD_LOCAL, Open MPI's own components would not find its
// symbols, so its library is promoted to global first.
void ensure_mpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized) return;
  for (const char* lib : {"libmpi.so.40", "libmpi.so"})
    if (dlopen(lib, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD)) break;
  MPI_Init(nullptr, nullptr);
  std::atexit(finalize_mpi);
}

void fix_external_callback(void* self, int64_t step, int nlocal, int* /*tags*/, double** /*x*/,
                           double** /*f_external*/) {
  static_cast<LammpsEngine*>(self)->couple_step(static_cast<long long>(step), nlocal);
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

constexpr const char* kCouplingFix = "scincus_coupling";

// The study's law as LAMMPS's granular coefficients for a contact of
// effective radius r_eff and mass m_eff (README: The law in LAMMPS).
std::string law_coefficients(const HertzCoulomb::Params& L, double r_eff, double m_eff, double mu) {
  return "hertz " + number(L.k / std::sqrt(r_eff)) + " " + number(L.G_n / (m_eff * std::sqrt(r_eff))) +
         " damping viscoelastic tangential linear_nohistory " + number(L.gamma_t_coef / L.G_n) + " " + number(mu) +
         " limit_damping";
}

}  // namespace

int LammpsEngine::mpi_rank() {
  ensure_mpi();
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int LammpsEngine::mpi_size() {
  ensure_mpi();
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

int LammpsEngine::library_version() {
  ensure_mpi();
  const char* args[] = {"scincus", "-log", "none", "-screen", "none", "-nocite"};
  void* h = lammps_open(6, const_cast<char**>(args), MPI_COMM_SELF, nullptr);
  const int v = lammps_version(h);
  lammps_close(h);
  return v;
}

LammpsEngine::LammpsEngine(LammpsBedConfig config) : cfg_(std::move(config)) {
  ensure_mpi();
  const std::string log = cfg_.log_path.empty() ? "none" : cfg_.log_path;
  const char* args[] = {"scincus", "-log", log.c_str(), "-screen", "none", "-nocite"};
  lmp_ = lammps_open(6, const_cast<char**>(args), MPI_COMM_WORLD, nullptr);
  if (!lmp_) throw SimulationError("lammps_bed: LAMMPS could not be started");
  for (const char* style : {"granular"})
    if (!lammps_has_style(lmp_, "pair", style))
      throw InputError(std::string("lammps_bed: this LAMMPS has no pair style '") + style +
                       "' (its GRANULAR package is needed)");
  if (!lammps_has_style(lmp_, "fix", "external") || !lammps_has_style(lmp_, "fix", "wall/gran"))
    throw InputError("lammps_bed: this LAMMPS lacks fix external or fix wall/gran");
}

LammpsEngine::~LammpsEngine() {
  if (lmp_) lammps_close(lmp_);
}

void LammpsEngine::command(const std::string& line) const {
  lammps_command(lmp_, line.c_str());
  if (lammps_has_error(lmp_)) {
    char msg[2048];
    lammps_get_last_error_message(lmp_, msg, sizeof msg);
    throw SimulationError("lammps_bed: LAMMPS refused `" + line + "`: " + msg);
  }
}

void LammpsEngine::set_particles(const dem::ParticleArrays& p) {
  const int n = static_cast<int>(p.size());
  radius_ = p.radius;
  id_ = p.id;
  if (static_cast<int>(id_.size()) != n) {
    id_.resize(n);
    for (int i = 0; i < n; ++i) id_[i] = i;
  }
  // One LAMMPS atom type per distinct radius: its pair coefficients are per
  // type pair (the study's mix has two).
  type_radius_ = radius_;
  std::sort(type_radius_.begin(), type_radius_.end());
  type_radius_.erase(std::unique(type_radius_.begin(), type_radius_.end()), type_radius_.end());
  if (static_cast<int>(type_radius_.size()) > cfg_.max_types)
    throw InputError("lammps_bed: the bed has " + std::to_string(type_radius_.size()) +
                     " distinct particle radii; LAMMPS takes the law's coefficients per pair of atom types and "
                     "this plugin maps at most " + std::to_string(cfg_.max_types) +
                     " radii to types (use a size mix of a few diameters)");
  type_of_.resize(n);
  for (int i = 0; i < n; ++i)
    type_of_[i] = 1 + static_cast<int>(std::lower_bound(type_radius_.begin(), type_radius_.end(), radius_[i]) -
                                       type_radius_.begin());
  const int ntypes = std::max<int>(1, static_cast<int>(type_radius_.size()));

  command("clear");  // also every fix and group
  wall_fixes_.clear();
  has_coupling_fix_ = false;
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  // shrink-wrapped with the container as the least extent: a particle
  // thrown above an open bed is followed, not lost
  command("boundary m m m");
  command("newton on");
  command("comm_modify vel yes");
  const dem::Container& c = cfg_.engine.container;
  double lo[3], hi[3];
  double rmax = 0;
  for (double r : radius_) rmax = std::max(rmax, r);
  for (int k = 0; k < 3; ++k) {
    lo[k] = c.lo[k];
    hi[k] = c.hi[k];
  }
  if (!c.lid) {
    double top = lo[2];
    for (int i = 0; i < n; ++i) top = std::max(top, p.z[i]);
    hi[2] = top;
  }
  for (int i = 0; i < n; ++i) {
    const double q[3] = {p.x[i], p.y[i], p.z[i]};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], q[k]);
      hi[k] = std::max(hi[k], q[k]);
    }
  }
  const double margin = 2 * rmax + cfg_.engine.skin + 1e-6;
  command("region scincus_box block " + number(lo[0] - margin) + " " + number(hi[0] + margin) + " " +
          number(lo[1] - margin) + " " + number(hi[1] + margin) + " " + number(lo[2] - margin) + " " +
          number(hi[2] + margin) + " units box");
  command("create_box " + std::to_string(ntypes) + " scincus_box");
  std::vector<int> tags(n);
  std::vector<double> x(3 * static_cast<std::size_t>(n)), v(x.size()), w(x.size()), mass(n);
  for (int i = 0; i < n; ++i) {
    tags[i] = i + 1;
    x[3 * i] = p.x[i]; x[3 * i + 1] = p.y[i]; x[3 * i + 2] = p.z[i];
    v[3 * i] = p.vx[i]; v[3 * i + 1] = p.vy[i]; v[3 * i + 2] = p.vz[i];
    w[3 * i] = p.wx[i]; w[3 * i + 1] = p.wy[i]; w[3 * i + 2] = p.wz[i];
    mass[i] = dem::sphere_mass(cfg_.engine.density, radius_[i]);
  }
  if (n > 0) {
    // every process passes every particle; each keeps those in its subdomain
    lammps_create_atoms(lmp_, n, tags.data(), type_of_.data(), x.data(), v.data(), nullptr, 1);
    const double total = lammps_get_natoms(lmp_);
    if (total != n)
      throw SimulationError("lammps_bed: LAMMPS created " + number(total) + " of " + std::to_string(n) + " particles");
    lammps_scatter_atoms(lmp_, const_cast<char*>("radius"), 1, 1, radius_.data());
    lammps_scatter_atoms(lmp_, const_cast<char*>("rmass"), 1, 1, mass.data());
    lammps_scatter_atoms(lmp_, const_cast<char*>("omega"), 1, 3, w.data());
  }

  // The law per type pair: LAMMPS computes F_n = sqrt(R delta) (K delta -
  // m Gam v_n), which is the study's k delta^1.5 + G_n v_n delta^0.5 with
  // K = k / sqrt(R) and Gam = G_n / (m sqrt(R)) (R, m: the pair's effective
  // radius and mass); friction min(mu F_n, x G_n sqrt(delta) |v_t|) with
  // x = gamma_t_coef / G_n; limit_damping: no attraction (the law's clamp).
  command("pair_style granular");
  for (int a = 1; a <= ntypes; ++a)
    for (int b = a; b <= ntypes; ++b) {
      const double ra = type_radius_.empty() ? 1.0 : type_radius_[a - 1];
      const double rb = type_radius_.empty() ? 1.0 : type_radius_[b - 1];
      const double ma = dem::sphere_mass(cfg_.engine.density, ra), mb = dem::sphere_mass(cfg_.engine.density, rb);
      const double reff = ra * rb / (ra + rb), meff = ma * mb / (ma + mb);
      command("pair_coeff " + std::to_string(a) + " " + std::to_string(b) + " " +
              law_coefficients(cfg_.law, reff, meff, cfg_.law.mu_pp));
    }
  command("timestep " + number(cfg_.engine.dt));
  command("neighbor " + number(cfg_.engine.skin) + " bin");
  command("neigh_modify delay 0 every 1 check yes");
  create_walls();
  steps_ = 0;
  time_ = 0;
  gathered_ = false;
  first_run_ = true;
}

void LammpsEngine::create_walls() {
  if (!lmp_) return;
  for (const std::string& f : wall_fixes_) command("unfix " + f);
  wall_fixes_.clear();
  if (has_coupling_fix_) command(std::string("unfix ") + kCouplingFix);
  has_coupling_fix_ = false;
  const dem::Container& c = cfg_.engine.container;
  const double mu = cfg_.engine.wall_friction_body ? cfg_.law.mu_bp : cfg_.law.mu_pp;
  for (std::size_t t = 0; t < type_radius_.size(); ++t) {
    const std::string group = "scincus_t" + std::to_string(t + 1);
    command("group " + group + " type " + std::to_string(t + 1));
    const double r = type_radius_[t], m = dem::sphere_mass(cfg_.engine.density, r);
    const std::string law = " wall/gran granular " + law_coefficients(cfg_.law, r, m, mu) + " ";
    auto wall = [&](const std::string& axis, const std::string& lo, const std::string& hi) {
      const std::string id = "scincus_wall_" + axis + std::to_string(t + 1);
      command("fix " + id + " " + group + law + axis + "plane " + lo + " " + hi);
      wall_fixes_.push_back(id);
    };
    if (c.side_x) wall("x", number(c.lo[0]), number(c.hi[0]));
    if (c.side_y) wall("y", number(c.lo[1]), number(c.hi[1]));
    if (c.floor || c.lid) wall("z", c.floor ? number(c.lo[2]) : "NULL", c.lid ? number(c.hi[2]) : "NULL");
  }
  // After the walls: fix external's post_force then sees their forces.
  command(std::string("fix ") + kCouplingFix + " all external pf/callback 1 1");
  lammps_set_fix_external_callback(lmp_, kCouplingFix, &fix_external_callback, this);
  has_coupling_fix_ = true;
  first_run_ = true;
}

void LammpsEngine::set_dt(double dt) {
  cfg_.engine.dt = dt;
  if (!radius_.empty() || has_coupling_fix_) command("timestep " + number(dt));
}

void LammpsEngine::set_gravity(const double g[3]) {
  for (int k = 0; k < 3; ++k) cfg_.engine.gravity[k] = g[k];
}

void LammpsEngine::set_container(const dem::Container& c) {
  cfg_.engine.container = c;
  if (has_coupling_fix_) create_walls();
}

void LammpsEngine::set_sleep(const dem::SleepConfig& sleep) {
  if (sleep.speed_m_s > 0)
    throw InputError("sleeping particles are the dem engine's: lammps_bed steps every particle (set 0)");
}

void LammpsEngine::run(int steps) {
  loads_.assign(bodies_.size(), dem::BodyLoad{});
  if (steps <= 0) return;
  body_matrix_.resize(bodies_.size());
  run_start_step_ = *static_cast<int64_t*>(lammps_extract_global(lmp_, "ntimestep"));
  fault_ = 0;
  command("run " + std::to_string(steps) + (first_run_ ? "" : " pre no post no"));
  // The log holds the set-up and the first run; one run per world step
  // would add lines at every step of a long run.
  if (first_run_ && !cfg_.log_path.empty()) command("log none");
  first_run_ = false;
  // The bodies' loads from every process's particles.
  constexpr std::size_t kPer = 13;  // force, torque, end_force, front_end_force, contacts
  std::vector<double> sum(kPer * loads_.size());
  for (std::size_t b = 0; b < loads_.size(); ++b) {
    for (int k = 0; k < 3; ++k) {
      sum[kPer * b + k] = loads_[b].force[k];
      sum[kPer * b + 3 + k] = loads_[b].torque[k];
      sum[kPer * b + 6 + k] = loads_[b].end_force[k];
      sum[kPer * b + 9 + k] = loads_[b].front_end_force[k];
    }
    sum[kPer * b + 12] = static_cast<double>(loads_[b].contacts);
  }
  if (!sum.empty()) MPI_Allreduce(MPI_IN_PLACE, sum.data(), static_cast<int>(sum.size()), MPI_DOUBLE, MPI_SUM,
                                  MPI_COMM_WORLD);
  for (std::size_t b = 0; b < loads_.size(); ++b) {
    for (int k = 0; k < 3; ++k) {
      loads_[b].force[k] = sum[kPer * b + k] / steps;
      loads_[b].torque[k] = sum[kPer * b + 3 + k] / steps;
      loads_[b].end_force[k] = sum[kPer * b + 6 + k] / steps;
      loads_[b].front_end_force[k] = sum[kPer * b + 9 + k] / steps;
    }
    loads_[b].contacts = static_cast<long long>(sum[kPer * b + 12]);
  }
  steps_ += steps;
  time_ += steps * cfg_.engine.dt;
  gathered_ = false;
  int fault = fault_;
  MPI_Allreduce(MPI_IN_PLACE, &fault, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (fault) {
    double speed = fault_speed_;
    MPI_Allreduce(MPI_IN_PLACE, &speed, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    std::ostringstream o;
    o << "lammps_bed: at t = " << time_ << " s a particle ";
    if (std::isfinite(speed))
      o << "moved at " << speed << " m/s, above max_particle_speed_m_s = " << cfg_.engine.max_speed
        << " (impossible energy: the time step is too coarse for the contact law, or a body was driven into the bed "
           "too fast)";
    else
      o << "reached a non-finite state (NaN)";
    throw SimulationError(o.str());
  }
}

void LammpsEngine::couple_step(long long step, int nlocal) {
  // A run's set-up (the first run, and any after a change) evaluates the
  // forces and calls fix external once before its first step: no step then.
  if (step <= run_start_step_) return;
  auto** x = static_cast<double**>(lammps_extract_atom(lmp_, "x"));
  auto** v = static_cast<double**>(lammps_extract_atom(lmp_, "v"));
  auto** w = static_cast<double**>(lammps_extract_atom(lmp_, "omega"));
  auto** f = static_cast<double**>(lammps_extract_atom(lmp_, "f"));
  auto** tq = static_cast<double**>(lammps_extract_atom(lmp_, "torque"));
  const auto* radius = static_cast<const double*>(lammps_extract_atom(lmp_, "radius"));
  const double dt = cfg_.engine.dt;
  const double* g = cfg_.engine.gravity;
  // The bodies where the dem engine has them in this sub-step: moved
  // kinematically from their pose at the start of run().
  const double t_sub = static_cast<double>(step - run_start_step_ - 1) * dt;
  std::vector<dem::BodyState>& at = bodies_at_step_;  // reused: no allocation per step
  at = bodies_;
  for (std::size_t b = 0; b < at.size(); ++b) {
    dem::detail::advance_body(at[b], t_sub);
    dem::detail::quat_to_matrix(at[b].q, body_matrix_[b].m);
    dem::detail::shape_aabb_half(at[b], body_matrix_[b].m, body_matrix_[b].half);
  }
  const double mu_bp = cfg_.law.mu_bp;
  const double rho43pi = cfg_.engine.density * (4.0 / 3.0) * M_PI;
  const double vmax2 = cfg_.engine.max_speed * cfg_.engine.max_speed;
  for (int i = 0; i < nlocal; ++i) {
    const double r = radius[i];
    double F[3] = {f[i][0], f[i][1], f[i][2]}, T[3] = {tq[i][0], tq[i][1], tq[i][2]};
    for (std::size_t b = 0; b < at.size(); ++b) {
      const dem::BodyState& B = at[b];
      const double* h = body_matrix_[b].half;
      if (std::fabs(x[i][0] - B.pos[0]) > h[0] + r || std::fabs(x[i][1] - B.pos[1]) > h[1] + r ||
          std::fabs(x[i][2] - B.pos[2]) > h[2] + r)
        continue;
      dem::detail::BodyContactPoint cp;
      if (!dem::detail::body_contact_point(B, body_matrix_[b].m, x[i], v[i], w[i], r, cp)) continue;
      double Fc[3], Tc[3];
      if (!dem::scalar_contact<HertzCoulomb>(cfg_.law, cp.delta, cp.n, cp.lever, cp.vrel, r, rho43pi * r * r * r,
                                              mu_bp, Fc, Tc))
        continue;
      for (int k = 0; k < 3; ++k) { F[k] += Fc[k]; T[k] += Tc[k]; }
      dem::BodyLoad& load = loads_[b];
      const double Fb[3] = {-Fc[0], -Fc[1], -Fc[2]};
      double Tb[3];
      dem::detail::cross(cp.rb, Fb, Tb);
      load.add_contact(B, cp.pl[0], Fb, Tb);
    }
    // symplectic Euler, as the dem engine: v, w from the forces at x, then x from the new v
    const double mass = rho43pi * r * r * r;
    const double im = 1.0 / mass;
    const double iI = 2.5 * im / (r * r);
    for (int k = 0; k < 3; ++k) v[i][k] = v[i][k] + dt * (F[k] * im + g[k]);
    for (int k = 0; k < 3; ++k) w[i][k] += dt * T[k] * iI;
    for (int k = 0; k < 3; ++k) x[i][k] = x[i][k] + dt * v[i][k];
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (!(v2 <= vmax2) && !fault_) {
      fault_ = 1;
      fault_speed_ = std::sqrt(v2);
    }
    // LAMMPS adds fix external's own force array after this call, and any
    // force after the integration is cleared before the next step's use.
  }
}

void LammpsEngine::gather() const {
  if (gathered_) return;
  const int n = count();
  x_.resize(3 * static_cast<std::size_t>(n));
  v_.resize(x_.size());
  w_.resize(x_.size());
  if (n > 0) {
    lammps_gather_atoms(lmp_, const_cast<char*>("x"), 1, 3, x_.data());
    lammps_gather_atoms(lmp_, const_cast<char*>("v"), 1, 3, v_.data());
    lammps_gather_atoms(lmp_, const_cast<char*>("omega"), 1, 3, w_.data());
  }
  for (auto* a : {&sx_, &sy_, &sz_, &svx_, &svy_, &svz_, &swx_, &swy_, &swz_}) a->resize(n);
  for (int i = 0; i < n; ++i) {
    sx_[i] = x_[3 * i]; sy_[i] = x_[3 * i + 1]; sz_[i] = x_[3 * i + 2];
    svx_[i] = v_[3 * i]; svy_[i] = v_[3 * i + 1]; svz_[i] = v_[3 * i + 2];
    swx_[i] = w_[3 * i]; swy_[i] = w_[3 * i + 1]; swz_[i] = w_[3 * i + 2];
  }
  gathered_ = true;
}

dem::ParticleArrays LammpsEngine::particles() const {
  gather();
  const int n = count();
  dem::ParticleArrays out;
  out.resize(n);
  for (int i = 0; i < n; ++i) {
    // id order when the ids are a permutation of 0..n-1 (as the dem engine)
    const int k = (id_[i] >= 0 && id_[i] < n) ? id_[i] : i;
    out.x[k] = sx_[i]; out.y[k] = sy_[i]; out.z[k] = sz_[i]; out.radius[k] = radius_[i];
    out.vx[k] = svx_[i]; out.vy[k] = svy_[i]; out.vz[k] = svz_[i];
    out.wx[k] = swx_[i]; out.wy[k] = swy_[i]; out.wz[k] = swz_[i];
    out.id[k] = id_[i];
  }
  return out;
}

dem::BedView LammpsEngine::view() const {
  gather();
  dem::BedView b;
  b.count = count();
  b.x = sx_.data(); b.y = sy_.data(); b.z = sz_.data(); b.radius = radius_.data();
  b.vx = svx_.data(); b.vy = svy_.data(); b.vz = svz_.data();
  b.wx = swx_.data(); b.wy = swy_.data(); b.wz = swz_.data();
  b.id = id_.data();
  b.container = cfg_.engine.container;
  b.density = cfg_.engine.density;
  b.time_s = time_;
  return b;
}

dem::ParticleContacts LammpsEngine::particle_contacts() const {
  // The dem engine's evaluation of the same law on this state (in the
  // view's order: set_particles keeps the order it is given).
  if (!cfg_.make_reference_engine) return {};
  gather();
  const int n = count();
  dem::ParticleArrays p;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    p.x[i] = sx_[i]; p.y[i] = sy_[i]; p.z[i] = sz_[i]; p.radius[i] = radius_[i];
    p.vx[i] = svx_[i]; p.vy[i] = svy_[i]; p.vz[i] = svz_[i];
    p.wx[i] = swx_[i]; p.wy[i] = swy_[i]; p.wz[i] = swz_[i];
    p.id[i] = id_[i];
  }
  std::unique_ptr<dem::EngineBase> ref = cfg_.make_reference_engine();
  ref->set_particles(p);
  ref->set_bodies(bodies_);
  return ref->particle_contacts();
}

dem::EngineStats LammpsEngine::stats() const {
  gather();
  dem::EngineStats s;
  s.steps = steps_;
  if (steps_ > 0) s.rebuilds = static_cast<long long>(lammps_get_thermo(lmp_, "nbuild"));
  const int n = count();
  double msum = 0;
  for (int i = 0; i < n; ++i) {
    const double m = dem::sphere_mass(cfg_.engine.density, radius_[i]);
    const double I = 0.4 * m * radius_[i] * radius_[i];
    const double v2 = svx_[i] * svx_[i] + svy_[i] * svy_[i] + svz_[i] * svz_[i];
    const double w2 = swx_[i] * swx_[i] + swy_[i] * swy_[i] + swz_[i] * swz_[i];
    s.kinetic_trans_J += 0.5 * m * v2;
    s.kinetic_J += 0.5 * m * v2 + 0.5 * I * w2;
    s.potential_gravity_J -=
        m * (cfg_.engine.gravity[0] * sx_[i] + cfg_.engine.gravity[1] * sy_[i] + cfg_.engine.gravity[2] * sz_[i]);
    s.max_speed = std::max(s.max_speed, std::sqrt(v2));
    msum += m;
  }
  s.mean_mass = n > 0 ? msum / n : 0;
  s.elastic_J = NAN;
  // LAMMPS's own memory, summed over the processes (MB).
  double mem[3] = {0, 0, 0};
  lammps_memory_usage(lmp_, mem);
  double total_mb = mem[0];
  MPI_Allreduce(MPI_IN_PLACE, &total_mb, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  s.bytes = static_cast<std::size_t>(total_mb * 1024.0 * 1024.0);
  // the half neighbour list's entries on every process (pairs)
  const int list = lammps_find_pair_neighlist(lmp_, "granular", 1, 0, 0);
  long long pairs = 0;
  if (list >= 0) {
    const int elements = lammps_neighlist_num_elements(lmp_, list);
    for (int e = 0; e < elements; ++e) {
      int atom = 0, count = 0;
      int* neighbors = nullptr;
      lammps_neighlist_element_neighbors(lmp_, list, e, &atom, &count, &neighbors);
      pairs += count;
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &pairs, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  s.pairs = pairs;
  return s;
}

double LammpsEngine::contact_duration_s(double m_eff, double r_eff, double v) const {
  return HertzCoulomb::contact_duration(cfg_.law, m_eff, r_eff, v);
}

// What LAMMPS computes: the slip always with the full radii.
std::string LammpsEngine::law_description() const {
  return HertzCoulomb::describe(cfg_.law) + " slip_velocity=full_radius";
}
std::string LammpsEngine::bed_law_description() const {
  return cfg_.engine.wall_friction_body ? HertzCoulomb::describe(cfg_.law) : HertzCoulomb::describe_without_bodies(cfg_.law);
}

void LammpsEngine::save_state(StateWriter&) const {
  throw InputError("lammps_bed: checkpoints are not supported (LAMMPS's own restart files are not coupled yet)");
}
void LammpsEngine::load_state(StateReader&) {
  throw InputError("lammps_bed: checkpoints are not supported (LAMMPS's own restart files are not coupled yet)");
}

}  // namespace scincus::contact
