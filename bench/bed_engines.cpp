// bench/bed_engines: one settled bed stepped by the dem engine and by the
// lammps_bed plugin's LAMMPS engine, world step by world step as the dem
// scene side drives either (run(steps_per_run), then the bed's view), for
// strong scaling: threads for dem, MPI processes for LAMMPS.
//
//   bed_engines --engine dem|lammps [--data FILE.data] [--tile NX NY] [--steps S]
//               [--steps-per-run K] [--threads T] [--dt 1e-5] [--skin 4e-4] [--no-view]
//
// --no-view: no view after each run, as in a scene whose sensors do not read
// the bed (the dem scene side then skips lammps_bed's gather).
//   mpirun -np 2 bed_engines --engine lammps ...
//
// The bed: a LAMMPS sphere data file (the peers' bed1x.data by default path
// given), tiled NX x NY side by side, walls on all six faces, the study's law
// with slip_velocity full_radius (what LAMMPS computes). Prints one JSON line
// (first process only): engine, processes, threads, particles, steps,
// wall_s, particle_steps_per_s, kinetic energy at the end.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "contact/dem/include/scincus/dem/engine.h"
#include "contact/lammps_bed/lammps_engine.h"
#include "dem_law/hertz_coulomb/hertz_coulomb.h"
#include "lammps_data.h"

using namespace scincus::dem;

int main(int argc, char** argv) {
  std::string engine = "dem", data;
  int steps = 1000, per_run = 1, threads = 1, tile_x = 1, tile_y = 1;
  bool view_each_run = true;
  double dt = 1e-5, skin = 4e-4;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto val = [&]() -> std::string {
      if (a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", k.c_str()); std::exit(2); }
      return argv[++a];
    };
    if (k == "--engine") engine = val();
    else if (k == "--data") data = val();
    else if (k == "--tile") { tile_x = std::atoi(val().c_str()); tile_y = std::atoi(val().c_str()); }
    else if (k == "--steps") steps = std::atoi(val().c_str());
    else if (k == "--steps-per-run") per_run = std::atoi(val().c_str());
    else if (k == "--threads") threads = std::atoi(val().c_str());
    else if (k == "--dt") dt = std::atof(val().c_str());
    else if (k == "--skin") skin = std::atof(val().c_str());
    else if (k == "--no-view") view_each_run = false;
    else { std::fprintf(stderr, "unknown argument %s\n", k.c_str()); return 2; }
  }
  if (data.empty() || (engine != "dem" && engine != "lammps") || steps < 1 || per_run < 1 || tile_x < 1 || tile_y < 1) {
    std::fprintf(stderr, "usage: bed_engines --engine dem|lammps --data FILE.data [--tile NX NY] [--steps S] "
                         "[--steps-per-run K] [--threads T]\n");
    return 2;
  }
  try {
    const bench::LammpsBed bed = bench::read_lammps_data(data);
    EngineConfig cfg;
    cfg.dt = dt;
    cfg.skin = skin;
    cfg.threads = threads;
    cfg.density = bed.density;
    cfg.slip_at_full_radius = true;
    const ParticleArrays parts = bench::tile_bed(bed, tile_x, tile_y, cfg.container);
    const HertzCoulomb::Params law;
    std::unique_ptr<EngineBase> e;
    if (engine == "dem") {
      e = std::make_unique<Engine<HertzCoulomb>>(cfg, law);
    } else {
      scincus::contact::LammpsBedConfig lc;
      lc.engine = cfg;
      lc.law = law;
      e = std::make_unique<scincus::contact::LammpsEngine>(lc);
    }
    const int processes = engine == "lammps" ? scincus::contact::LammpsEngine::mpi_size() : 1;
    const int rank = engine == "lammps" ? scincus::contact::LammpsEngine::mpi_rank() : 0;
    e->set_particles(parts);
    e->set_threads(threads);
    e->run(per_run);  // set-up and the first neighbour build, outside the timing
    e->view();
    const auto t0 = std::chrono::steady_clock::now();
    int done = 0;
    while (done < steps) {
      const int k = std::min(per_run, steps - done);
      e->run(k);
      if (view_each_run) e->view();  // what the dem scene side reads after every world step for a reader
      done += k;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const EngineStats st = e->stats();
    if (rank == 0)
      std::printf("{\"engine\": \"%s\", \"processes\": %d, \"threads\": %d, \"particles\": %d, \"steps\": %d, "
                  "\"steps_per_run\": %d, \"view_each_run\": %s, \"wall_s\": %.4f, \"particle_steps_per_s\": %.4g, "
                  "\"kinetic_J\": %.8g}\n",
                  engine.c_str(), processes, threads, e->count(), steps, per_run, view_each_run ? "true" : "false", wall,
                  static_cast<double>(e->count()) * steps / wall, st.kinetic_J);
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bed_engines: %s\n", ex.what());
    return 3;
  }
}
