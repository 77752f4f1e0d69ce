#pragma once
// Bed preparation ("as poured"), packing fraction and the bed cache.
// Works through EngineBase only, so it is law-independent; header-only so
// that tests and benchmarks use exactly the plugin's code.
#include <chrono>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "types.h"

namespace scincus::dem {

/// Everything that determines a prepared bed (its cache key).
struct BedSpec {
  Container container;             // lo/hi in m; hi[2] is the lid height if `lid`
  double fill_depth = 0.14;        // m above the floor
  std::vector<double> diameters = {0.00581, 0.00593};  // m
  std::vector<double> fractions = {0.5, 0.5};          // number fractions
  double density = 1060;           // kg/m^3
  double gravity = 9.81;           // m/s^2 along -z
  long long seed = 1;
  double prep_dt = 1e-5;           // s
  double skin = 4e-4;              // m
  double settle_ke_ratio = 1e-4;   // settled: mean KE per particle < ratio * m g d
  double settle_min_s = 0.3;
  double settle_max_s = 3.0;
  double relax_s = 0.02;           // after levelling
  std::string law;                 // EngineBase::bed_law_description()
  int threads = 1;                 // not part of the key (round-off only)
};

struct PrepReport {
  int particles = 0;
  int poured = 0;
  double settle_time_s = 0;  // simulated
  double wall_s = 0;
  double packing_fraction = NAN;
  double surface_z = NAN;
  double ke_ratio = NAN;     // final mean KE / (m g d)
  bool converged = false;
  bool from_cache = false;
  long long steps = 0;
};

/// 64-bit FNV-1a.
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

inline std::string bed_key(const BedSpec& s) {
  std::string k = "scincus-bed-v1";
  char b[128];
  auto num = [&](const char* name, double v) {
    std::snprintf(b, sizeof b, " %s=%.17g", name, v);
    k += b;
  };
  const Container& c = s.container;
  num("lo0", c.lo[0]); num("lo1", c.lo[1]); num("lo2", c.lo[2]);
  num("hi0", c.hi[0]); num("hi1", c.hi[1]); num("hi2", c.hi[2]);
  num("floor", c.floor); num("side_x", c.side_x); num("side_y", c.side_y); num("lid", c.lid);
  num("fill", s.fill_depth);
  for (double d : s.diameters) num("d", d);
  for (double f : s.fractions) num("f", f);
  num("rho", s.density); num("g", s.gravity); num("seed", static_cast<double>(s.seed));
  num("dt", s.prep_dt); num("skin", s.skin); num("ke", s.settle_ke_ratio);
  num("tmin", s.settle_min_s); num("tmax", s.settle_max_s); num("relax", s.relax_s);
  k += " law=" + s.law;
  return k;
}

/// Deterministic uniform [0, 1) from a 64-bit state (splitmix64).
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 0x1234567ull) {}
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

inline double mean_volume(const BedSpec& s) {
  double v = 0, f = 0;
  for (std::size_t k = 0; k < s.diameters.size(); ++k) {
    const double fk = k < s.fractions.size() ? s.fractions[k] : 0;
    v += fk * M_PI / 6 * std::pow(s.diameters[k], 3);
    f += fk;
  }
  return v / f;
}

inline double mean_diameter(const BedSpec& s) {
  double d = 0, f = 0;
  for (std::size_t k = 0; k < s.diameters.size(); ++k) {
    const double fk = k < s.fractions.size() ? s.fractions[k] : 0;
    d += fk * s.diameters[k];
    f += fk;
  }
  return d / f;
}

/// The pour: a jittered simple-cubic lattice (spacing 1.06 d_max) above the
/// floor holding enough particles to fill `fill_depth` at a packing fraction
/// of 0.66 (more than random close packing, so the settled surface lies
/// above the fill height and levelling removes the excess), with the size
/// mix shuffled over the sites and small random velocities (|v_i| <= 0.05 m/s).
inline ParticleArrays pour(const BedSpec& s) {
  const Container& c = s.container;
  double dmax = 0;
  for (double d : s.diameters) dmax = std::max(dmax, d);
  const double a = 1.06 * dmax;
  const double L = c.hi[0] - c.lo[0], W = c.hi[1] - c.lo[1];
  const int nx = std::max(1, static_cast<int>(std::floor(L / a))), ny = std::max(1, static_cast<int>(std::floor(W / a)));
  const long long target = static_cast<long long>(std::ceil(0.66 * L * W * s.fill_depth / mean_volume(s)));
  Rng rng(static_cast<std::uint64_t>(s.seed));
  // exact counts per size, shuffled
  std::vector<double> radii;
  radii.reserve(target);
  double fsum = 0;
  for (double f : s.fractions) fsum += f;
  long long assigned = 0;
  for (std::size_t k = 0; k < s.diameters.size(); ++k) {
    const double fk = k < s.fractions.size() ? s.fractions[k] : 0;
    long long nk = (k + 1 == s.diameters.size()) ? target - assigned
                                                 : static_cast<long long>(std::llround(target * fk / fsum));
    nk = std::max(0LL, std::min(nk, target - assigned));
    for (long long q = 0; q < nk; ++q) radii.push_back(0.5 * s.diameters[k]);
    assigned += nk;
  }
  for (std::size_t i = radii.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.next() % i);
    std::swap(radii[i - 1], radii[j]);
  }
  // centre the lattice in the footprint
  const double ox = c.lo[0] + 0.5 * (L - (nx - 1) * a), oy = c.lo[1] + 0.5 * (W - (ny - 1) * a);
  const double jitter = 1e-4;
  ParticleArrays p;
  long long placed = 0;
  for (int iz = 0; placed < target; ++iz)
    for (int iy = 0; iy < ny && placed < target; ++iy)
      for (int ix = 0; ix < nx && placed < target; ++ix) {
        const double x = ox + ix * a + jitter * (2 * rng.uniform() - 1);
        const double y = oy + iy * a + jitter * (2 * rng.uniform() - 1);
        const double z = c.lo[2] + 0.5 * a + iz * a + jitter * (2 * rng.uniform() - 1);
        const double vx = 0.05 * (2 * rng.uniform() - 1), vy = 0.05 * (2 * rng.uniform() - 1),
                     vz = 0.05 * (2 * rng.uniform() - 1);
        p.push(x, y, z, radii[placed], vx, vy, vz);
        ++placed;
      }
  return p;
}

/// Packing fraction in a box: sum of the volumes of spheres whose centre is
/// inside, over the box volume (unbiased for a homogeneous packing).
inline double packing_fraction(const ParticleArrays& p, const double lo[3], const double hi[3]) {
  double v = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i] >= lo[0] && p.x[i] < hi[0] && p.y[i] >= lo[1] && p.y[i] < hi[1] && p.z[i] >= lo[2] &&
        p.z[i] < hi[2])
      v += 4.0 / 3.0 * M_PI * std::pow(p.radius[i], 3);
  const double vol = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  return vol > 0 ? v / vol : NAN;
}

/// The bulk region of a bed: 2 mean diameters in from the side walls and
/// the floor, and 2 below the levelled surface (1 each when the bed is small).
inline double bulk_packing_fraction(const ParticleArrays& p, const BedSpec& s) {
  const double d = mean_diameter(s);
  const Container& c = s.container;
  for (double m : {2.0, 1.0, 0.0}) {
    const double lo[3] = {c.lo[0] + m * d, c.lo[1] + m * d, c.lo[2] + m * d};
    const double hi[3] = {c.hi[0] - m * d, c.hi[1] - m * d, c.lo[2] + s.fill_depth - m * d};
    if (hi[0] - lo[0] > 3 * d && hi[1] - lo[1] > 3 * d && hi[2] - lo[2] > 3 * d) return packing_fraction(p, lo, hi);
  }
  const double lo[3] = {c.lo[0], c.lo[1], c.lo[2]};
  const double hi[3] = {c.hi[0], c.hi[1], c.lo[2] + s.fill_depth};
  return packing_fraction(p, lo, hi);
}

/// Thrown by prepare_bed when its `stop` callback asks it to stop.
struct BedPreparationStopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Pours, settles, levels and relaxes a bed in `engine` (whose container,
/// law and threads are already set). `log` gets progress lines (may be
/// empty); `stop` (may be empty) is polled every kStopPollSteps steps, and
/// when it returns true the preparation throws BedPreparationStopped.
inline PrepReport prepare_bed(EngineBase& engine, const BedSpec& s,
                              const std::function<void(const std::string&)>& log = {},
                              const std::function<bool()>& stop = {}) {
  // A step of a full-size bed takes ~20 ms on 2 cores: this keeps a stop
  // within half a second. With no bodies in the bed, running in pieces
  // gives exactly the steps of one long run.
  constexpr int kStopPollSteps = 25;
  auto run_polled = [&](int steps, double t_s) {
    for (int done = 0; done < steps; done += kStopPollSteps) {
      if (stop && stop()) {
        char why[160];
        std::snprintf(why, sizeof why, "stopped while preparing the bed (%.3f s of the pour simulated)", t_s);
        throw BedPreparationStopped(why);
      }
      engine.run(std::min(kStopPollSteps, steps - done));
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  PrepReport rep;
  ParticleArrays p = pour(s);
  rep.poured = static_cast<int>(p.size());
  engine.set_particles(p);
  // below a few thousand particles a parallel region costs more than the work
  engine.set_threads(std::max(1, std::min(s.threads, static_cast<int>(p.size()) / 4000)));
  engine.set_bodies({});
  const double g[3] = {0, 0, -s.gravity};
  engine.set_gravity(g);
  engine.set_dt(s.prep_dt);
  const double d = mean_diameter(s);
  const double chunk_s = 0.01;
  const int chunk = std::max(1, static_cast<int>(std::lround(chunk_s / s.prep_dt)));
  double t = 0;
  char line[256];
  while (true) {
    run_polled(chunk, t);
    t += chunk * s.prep_dt;
    rep.steps += chunk;
    const EngineStats st = engine.stats();
    rep.ke_ratio = (st.kinetic_J / std::max(1, engine.count())) / (st.mean_mass * s.gravity * d);
    if (log && std::fmod(t + 1e-9, 0.1) < chunk_s) {
      std::snprintf(line, sizeof line, "settling t=%.2f s  KE/(N m g d)=%.3g  (%d particles)", t,
                    rep.ke_ratio, engine.count());
      log(line);
    }
    if (t >= s.settle_min_s && rep.ke_ratio < s.settle_ke_ratio) {
      rep.converged = true;
      break;
    }
    if (t >= s.settle_max_s) break;
  }
  rep.settle_time_s = t;
  // level: remove the particles whose centre is above the fill height
  const double top = s.container.lo[2] + s.fill_depth;
  ParticleArrays all = engine.particles(), kept;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.z[i] <= top)
      kept.push(all.x[i], all.y[i], all.z[i], all.radius[i], all.vx[i], all.vy[i], all.vz[i], all.wx[i],
                all.wy[i], all.wz[i]);
  engine.set_particles(kept);
  const int relax = static_cast<int>(std::lround(s.relax_s / s.prep_dt));
  if (relax > 0) run_polled(relax, t);
  rep.steps += relax;
  const ParticleArrays fin = engine.particles();
  rep.particles = static_cast<int>(fin.size());
  rep.packing_fraction = bulk_packing_fraction(fin, s);
  rep.surface_z = top;
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::snprintf(line, sizeof line,
                  "bed prepared: %d particles (%d poured), packing fraction %.4f, settled %.2f s simulated, %.1f s wall%s",
                  rep.particles, rep.poured, rep.packing_fraction, rep.settle_time_s, rep.wall_s,
                  rep.converged ? "" : " (settling criterion not reached by settle_max_s)");
    log(line);
  }
  return rep;
}

// ---- cache ----------------------------------------------------------------

/// $SCINCUS_CACHE_DIR/beds, else $XDG_CACHE_HOME/scincus/beds, else ~/.cache/scincus/beds.
inline std::string default_cache_dir() {
  if (const char* e = std::getenv("SCINCUS_CACHE_DIR"); e && *e) return std::string(e) + "/beds";
  if (const char* e = std::getenv("XDG_CACHE_HOME"); e && *e) return std::string(e) + "/scincus/beds";
  if (const char* e = std::getenv("HOME"); e && *e) return std::string(e) + "/.cache/scincus/beds";
  return ".scincus-cache/beds";
}

inline std::string cache_file_name(const std::string& key) {
  const std::uint64_t h = fnv1a(key.data(), key.size());
  char b[64];
  std::snprintf(b, sizeof b, "bed-%016llx.bin", static_cast<unsigned long long>(h));
  return b;
}

namespace detail {
inline void put_bytes(std::vector<char>& out, const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  out.insert(out.end(), c, c + n);
}
}  // namespace detail

/// Writes the bed (atomically: temporary file, then rename). Returns false on an I/O error.
inline bool save_bed(const std::string& path, const std::string& key, const ParticleArrays& p,
                     const PrepReport& rep) {
  std::vector<char> buf;
  const char magic[8] = {'S', 'C', 'B', 'E', 'D', '0', '0', '1'};
  detail::put_bytes(buf, magic, 8);
  const std::uint64_t klen = key.size(), n = p.size();
  detail::put_bytes(buf, &klen, 8);
  detail::put_bytes(buf, key.data(), key.size());
  detail::put_bytes(buf, &n, 8);
  const double meta[5] = {rep.surface_z, rep.packing_fraction, rep.settle_time_s, rep.wall_s,
                          static_cast<double>(rep.poured)};
  detail::put_bytes(buf, meta, sizeof meta);
  for (const auto* a : {&p.x, &p.y, &p.z, &p.radius, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz})
    detail::put_bytes(buf, a->data(), n * sizeof(double));
  const std::uint64_t sum = fnv1a(buf.data(), buf.size());
  detail::put_bytes(buf, &sum, 8);
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long long>(
                                              std::chrono::steady_clock::now().time_since_epoch().count()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
  if (std::fclose(f) != 0 || !ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

/// A bed key's part that the law does not write: the container, the fill,
/// the beads and the preparation.
inline std::string bed_key_without_law(const std::string& key) {
  const auto at = key.find(" law=");
  return at == std::string::npos ? key : key.substr(0, at);
}

/// The law a bed key was poured with (empty if the key names none).
inline std::string bed_key_law(const std::string& key) {
  const auto at = key.find(" law=");
  return at == std::string::npos ? std::string() : key.substr(at + 5);
}

/// The first field (" name=value") in which two bed keys' law-free parts
/// differ, as "name: file value, this run value"; empty when they agree.
inline std::string bed_key_difference(const std::string& file_key, const std::string& run_key) {
  auto fields = [](const std::string& k) {
    std::vector<std::string> f;
    std::size_t at = k.find(' ');
    while (at != std::string::npos) {
      const std::size_t next = k.find(' ', at + 1);
      f.push_back(k.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1));
      at = next;
    }
    return f;
  };
  const auto a = fields(bed_key_without_law(file_key)), b = fields(bed_key_without_law(run_key));
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string fa = i < a.size() ? a[i] : "(none)", fb = i < b.size() ? b[i] : "(none)";
    if (fa == fb) continue;
    const auto name = fa.substr(0, fa.find('='));
    auto value = [](const std::string& f) { return f.find('=') == std::string::npos ? f : f.substr(f.find('=') + 1); };
    return name + ": the file's " + value(fa) + ", this run's " + value(fb);
  }
  return "";
}

/// Which beds load_bed accepts: only the key's own (the cache), or a bed of
/// the same container, fill, beads and preparation poured under any law
/// (a bed handed from one law to another, to compare laws on one bed).
enum class BedKeyMatch { Exact, AnyLaw };

/// Reads a bed written by save_bed. Returns false (and says why in `why`)
/// when the file is missing, truncated, corrupted (checksum) or for another
/// key. `file_key`, when given, receives the key the file was written with.
inline bool load_bed(const std::string& path, const std::string& key, ParticleArrays& p, PrepReport& rep,
                     std::string* why = nullptr, BedKeyMatch match = BedKeyMatch::Exact,
                     std::string* file_key = nullptr) {
  auto fail = [&](const char* w) {
    if (why) *why = w;
    return false;
  };
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return fail("no such file");
  std::vector<char> buf;
  char tmp[1 << 16];
  std::size_t got;
  while ((got = std::fread(tmp, 1, sizeof tmp, f)) > 0) buf.insert(buf.end(), tmp, tmp + got);
  std::fclose(f);
  if (buf.size() < 8 + 8 + 8 + 40 + 8) return fail("truncated");
  std::uint64_t sum;
  std::memcpy(&sum, buf.data() + buf.size() - 8, 8);
  if (fnv1a(buf.data(), buf.size() - 8) != sum) return fail("checksum mismatch (corrupted)");
  if (std::memcmp(buf.data(), "SCBED001", 8) != 0) return fail("not a Scincus bed file");
  // Sizes are checked by subtraction from what is left, never by adding a
  // size read from the file (which could wrap around). `end`: the checksum.
  const std::size_t end = buf.size() - 8;
  std::size_t off = 8;
  std::uint64_t klen, n;
  std::memcpy(&klen, buf.data() + off, 8);
  off += 8;
  if (klen > end - off) return fail("truncated");
  const std::string stored(buf.data() + off, klen);
  if (file_key) *file_key = stored;
  if (match == BedKeyMatch::Exact && stored != key) return fail("key mismatch (hash collision)");
  if (match == BedKeyMatch::AnyLaw && bed_key_without_law(stored) != bed_key_without_law(key)) {
    if (why) *why = "poured for another bed (" + bed_key_difference(stored, key) + ")";
    return false;
  }
  off += klen;
  if (end - off < 8 + 40) return fail("truncated");
  std::memcpy(&n, buf.data() + off, 8);
  off += 8;
  if (n > (end - off - 40) / (10 * sizeof(double)) || off + 40 + 10 * n * sizeof(double) != end)
    return fail("size mismatch");
  double meta[5];
  std::memcpy(meta, buf.data() + off, 40);
  off += 40;
  if (!(meta[4] >= 0 && meta[4] <= 2147483647.0)) return fail("corrupted (poured count)");
  p = ParticleArrays();
  p.resize(n);
  if (n > 0)
    for (auto* a : {&p.x, &p.y, &p.z, &p.radius, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}) {
      std::memcpy(a->data(), buf.data() + off, n * sizeof(double));
      off += n * sizeof(double);
    }
  for (std::uint64_t i = 0; i < n; ++i) p.id[i] = static_cast<std::int32_t>(i);
  rep = PrepReport();
  rep.particles = static_cast<int>(n);
  rep.surface_z = meta[0];
  rep.packing_fraction = meta[1];
  rep.settle_time_s = meta[2];
  rep.wall_s = meta[3];
  rep.poured = static_cast<int>(meta[4]);
  rep.converged = true;
  rep.from_cache = true;
  return true;
}

}  // namespace scincus::dem
