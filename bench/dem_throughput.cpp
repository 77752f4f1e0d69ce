// bench/dem_throughput: DEM throughput on a settled bed.
//
//   dem_throughput [--data FILE.data | --particles N] [--steps S] [--threads T]
//                  [--dt 1e-5] [--skin 4e-4] [--law hertz_coulomb|linear_spring]
//                  [--tangential viscous|history] [--no-cache] [--tile NX NY]
//
// --data loads a LAMMPS sphere data file (the LAMMPS/LIGGGHTS decks' bed1x.data: container =
// the file's box, walls on all six faces, as in those decks); --tile NX NY
// replicates it NX x NY times side by side (a larger bed: 4 x 4 of bed1x is
// 311k particles; the copies do not overlap since each keeps r from its walls). --particles
// prepares (or loads from the bed cache) a bed of about N particles of the
// study's mix in a container of the study's proportions 188 x 62 PD, filled
// 24 PD deep, scaled to N. The law is the study's (docs/model.md §1).
// Prints one JSON line: particles, steps, threads, wall_s, particle_steps_per_s,
// bytes_per_particle (heap held by the engine's arrays, counted exactly),
// rss_bytes_per_particle (resident-set growth from before the bed was
// loaded), neighbour rebuilds and pairs, kinetic energy at start and end,
// the wall time of the pair forces, rebuilds and integration, and a checksum
// of the end state.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <type_traits>
#include <sys/stat.h>
#include <unistd.h>

#include "contact/dem/include/scincus/dem/bed.h"
#include "contact/dem/include/scincus/dem/engine.h"
#include "dem_law/hertz_coulomb/hertz_coulomb.h"
#include "dem_law/linear_spring/linear_spring.h"
#include "lammps_data.h"

using namespace scincus::dem;

static long rss_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, res = 0;
  f >> pages >> res;
  return res * sysconf(_SC_PAGESIZE);
}

static void mkdirs(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i)
    if (i == path.size() || path[i] == '/') mkdir(path.substr(0, i).c_str(), 0755);
}

// FNV-1a over the bytes of the end state (positions, velocities, angular
// velocities, in id order): equal checksums mean the same state bit for bit,
// so a faster path can be checked against the plain one from this benchmark.
static unsigned long long state_checksum(const ParticleArrays& p) {
  unsigned long long h = 1469598103934665603ull;
  for (const auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz})
    for (double v : *a) {
      unsigned char b[sizeof v];
      std::memcpy(b, &v, sizeof v);
      for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    }
  return h;
}

template <class Law>
static int run(int argc, char** argv) {
  std::string data;
  long long want = 0;
  int steps = 2000, threads = 1;
  double dt = 1e-5, skin = 4e-4;
  bool cache = true;
  int tile_x = 1, tile_y = 1;
  std::string tangential = "viscous";
  for (int a = 1; a < argc; ++a) {
    std::string k = argv[a];
    auto val = [&]() -> std::string {
      if (a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", k.c_str()); std::exit(2); }
      return argv[++a];
    };
    if (k == "--data") data = val();
    else if (k == "--particles") want = std::atoll(val().c_str());
    else if (k == "--steps") steps = std::atoi(val().c_str());
    else if (k == "--threads") threads = std::atoi(val().c_str());
    else if (k == "--dt") dt = std::atof(val().c_str());
    else if (k == "--skin") skin = std::atof(val().c_str());
    else if (k == "--no-cache") cache = false;
    else if (k == "--tile") { tile_x = std::atoi(val().c_str()); tile_y = std::atoi(val().c_str()); }
    else if (k == "--law") val();
    else if (k == "--tangential") tangential = val();
    else { std::fprintf(stderr, "unknown argument %s\n", k.c_str()); return 2; }
  }
  if (data.empty() && want <= 0) { std::fprintf(stderr, "give --data FILE or --particles N\n"); return 2; }
  const long rss0 = rss_bytes();
  typename Law::Params lp;
  if (tangential == "history") {
    if constexpr (std::is_same_v<Law, HertzCoulomb>) lp.history = true;
    else { std::fprintf(stderr, "--tangential history: hertz_coulomb only\n"); return 2; }
  } else if (tangential != "viscous") {
    std::fprintf(stderr, "--tangential: viscous or history\n");
    return 2;
  }
  EngineConfig cfg;
  cfg.dt = dt;
  cfg.skin = skin;
  cfg.threads = threads;
  ParticleArrays parts;
  double prep_s = 0, phi = NAN;
  bool from_cache = false;
  if (!data.empty()) {
    bench::LammpsBed bed = bench::read_lammps_data(data);
    cfg.density = bed.density;
    parts = bench::tile_bed(bed, tile_x, tile_y, cfg.container);
  } else {
    const double pd = 0.00587;
    BedSpec s;
    // 188 x 62 x 24 PD at packing ~0.6 holds ~ 188*62*24*0.6/(pi/6) particles; scale by the cube root
    const double full = 188.0 * 62 * 24 * 0.6 / (M_PI / 6);
    const double scale = std::cbrt(want / full);
    s.container.hi[0] = 188 * pd * scale;
    s.container.hi[1] = 62 * pd * scale;
    s.container.hi[2] = 1.0;
    s.fill_depth = 24 * pd * scale;
    s.skin = skin;
    s.prep_dt = dt;
    s.law = Law::describe(lp);
    cfg.container = s.container;
    const std::string dir = default_cache_dir();
    const std::string key = bed_key(s), path = dir + "/" + cache_file_name(key);
    PrepReport rep;
    std::string why;
    if (cache && load_bed(path, key, parts, rep, &why)) {
      from_cache = true;
    } else {
      Engine<Law> prep(cfg, lp);
      prep.set_threads(threads);
      rep = prepare_bed(prep, s, [](const std::string& l) { std::fprintf(stderr, "%s\n", l.c_str()); });
      parts = prep.particles();
      if (cache) { mkdirs(dir); save_bed(path, key, parts, rep); }
    }
    prep_s = rep.wall_s;
    phi = rep.packing_fraction;
  }
  Engine<Law> e(cfg, lp);
  e.set_particles(parts);
  parts = ParticleArrays();
  const double ke0 = e.stats().kinetic_J;
  e.run(1);  // first neighbour build, outside the timing
  const EngineStats before = e.stats();
  const long long rb0 = before.rebuilds;
  const auto t0 = std::chrono::steady_clock::now();
  e.run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long rss1 = rss_bytes();
  const EngineStats st = e.stats();
  const int n = e.count();
  const unsigned long long checksum = state_checksum(e.particles());
  // JSON has no NaN: a loaded bed's packing fraction is not computed.
  char packing[32] = "null";
  if (std::isfinite(phi)) std::snprintf(packing, sizeof packing, "%.4f", phi);
  const std::string packing_text = packing;
  std::printf(
      "{\"particles\": %d, \"steps\": %d, \"threads\": %d, \"wall_s\": %.4f, \"particle_steps_per_s\": %.4g, "
      "\"bytes_per_particle\": %.1f, \"rss_bytes_per_particle\": %.1f, \"rebuilds\": %lld, \"pairs_per_particle\": %.3f, "
      "\"ke_start_J\": %.8g, \"ke_end_J\": %.8g, \"law\": \"%s\", \"dt_s\": %g, \"skin_m\": %g, \"bed\": \"%s\", "
      "\"bed_prep_wall_s\": %.2f, \"bed_from_cache\": %s, \"packing_fraction\": %s, \"pair_forces_wall_s\": %.4f, "
      "\"neighbor_rebuild_wall_s\": %.4f, \"integration_wall_s\": %.4f, \"state_checksum\": \"%016llx\"}\n",
      n, steps, threads, wall, static_cast<double>(n) * steps / wall, static_cast<double>(st.bytes) / n,
      static_cast<double>(rss1 - rss0) / n, st.rebuilds - rb0, static_cast<double>(st.pairs) / n, ke0,
      st.kinetic_J, Law::kName, dt, skin, data.empty() ? "prepared" : data.c_str(), prep_s,
      from_cache ? "true" : "false", packing_text.c_str(), st.pair_forces_wall_s - before.pair_forces_wall_s,
      st.neighbor_rebuild_wall_s - before.neighbor_rebuild_wall_s, st.integration_wall_s - before.integration_wall_s, checksum);
  return 0;
}

int main(int argc, char** argv) {
  std::string law = "hertz_coulomb";
  for (int a = 1; a + 1 < argc; ++a)
    if (std::strcmp(argv[a], "--law") == 0) law = argv[a + 1];
  try {
    if (law == "hertz_coulomb") return run<HertzCoulomb>(argc, argv);
    if (law == "linear_spring") return run<LinearSpring>(argc, argv);
    std::fprintf(stderr, "unknown law %s\n", law.c_str());
    return 2;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "dem_throughput: %s\n", ex.what());
    return 3;
  }
}
