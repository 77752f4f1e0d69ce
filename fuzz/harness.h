#pragma once
// What each fuzz target does with one input, shared with the regression
// tests under fuzz/tests/ so that a saved input goes through
// exactly the fuzzer's path.
//
// Every function returns the clean error the input got ("" when it was
// accepted). Anything else is a finding: a crash or sanitizer report, or an
// exception other than the documented error type escaping (the fuzzer
// aborts on it, a test sees it thrown), or a broken invariant (thrown as
// FuzzInvariant).
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// Relative paths: the kernel's private headers and the DEM engine's are on
// neither the fuzz targets' nor the tests' include path by these names.
#include "../kernel/src/checkpoint.h"
#include "../kernel/src/expression.h"
#include "scincus/lua/script.h"
#include "../plugins/contact/dem/include/scincus/dem/bed.h"
#include "../plugins/contact/dem/include/scincus/dem/engine.h"
#include "../plugins/dem_law/hertz_coulomb/hertz_coulomb.h"
#include "scincus/error.h"
#include "scincus/registry.h"
#include "scincus/scene.h"
#include "scincus/state.h"
#include "scincus/world.h"

namespace scincus::fuzz {

/// An input broke a property that must hold for every input.
struct FuzzInvariant : std::logic_error {
  using std::logic_error::logic_error;
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz harness: cannot write " + path);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

/// A fresh folder for one process's scratch files (tmpfs when there is one).
inline std::string scratch_dir(const std::string& tag) {
  const char* base = std::getenv("SCINCUS_FUZZ_TMP");
  std::string root = base && *base ? base : (access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
  std::string pattern = root + "/scincus_fuzz_" + tag + "_XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("fuzz harness: cannot create " + pattern);
  // Removed when the process ends normally (a crash leaves it for a look).
  struct Cleanup {
    std::vector<std::string> dirs;
    ~Cleanup() {
      std::error_code ec;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
  };
  static Cleanup cleanup;
  cleanup.dirs.push_back(buf.data());
  return buf.data();
}

// ---------------------------------------------------------------- expressions

/// `${...}` text. The variables a scene might have: a few names, one of
/// them huge and one tiny, so overflow and underflow are reachable.
inline std::string expression_input(const std::string& text) {
  static const std::map<std::string, double> vars = {
      {"a", 1.5}, {"b", -2.0}, {"zero", 0.0}, {"big", 1e308}, {"tiny", 5e-324}, {"length_m", 0.35}};
  try {
    double v = evaluate_expression(text, vars);
    if (!std::isfinite(v)) throw FuzzInvariant("evaluate_expression returned a non-finite value");
    return "";
  } catch (const ExpressionError& e) {
    return e.what();
  }
}

// ---------------------------------------------------------------- scenes

/// A scene file, where comment lines `#set KEY=VALUE` are --set assignments
/// applied in order and `#get KEY` asks Scene::get for a key. Checks that the
/// resolved scene (scene.resolved.yaml) reads back to itself.
inline std::string scene_input(const std::string& text, const Registry& registry) {
  std::vector<std::string> sets, gets;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("#set ", 0) == 0) sets.push_back(line.substr(5));
    if (line.rfind("#get ", 0) == 0) gets.push_back(line.substr(5));
    start = end + 1;
  }
  ResolvedScene resolved;
  try {
    Scene scene = Scene::load_string(text, "fuzz.yaml");
    for (const auto& a : sets) scene.set_assignment(a);
    Scene copy = scene;
    resolved = resolve_scene(copy, registry);
    for (const auto& key : gets) {
      try {
        scene.get(key, registry);
      } catch (const InputError&) {
      }
    }
  } catch (const InputError& e) {
    return e.what();
  }
  // What a run writes as scene.resolved.yaml must read back as the same scene.
  ResolvedScene again;
  try {
    again = resolve_scene(Scene::load_string(resolved.resolved_yaml, "fuzz.resolved.yaml"), registry);
  } catch (const InputError& e) {
    throw FuzzInvariant(std::string("the resolved scene does not resolve: ") + e.what() + "\n--- resolved:\n" +
                        resolved.resolved_yaml);
  }
  if (again.resolved_yaml != resolved.resolved_yaml)
    throw FuzzInvariant("the resolved scene resolves to another scene:\n--- first:\n" + resolved.resolved_yaml +
                        "--- second:\n" + again.resolved_yaml);
  return "";
}

// ---------------------------------------------------------------- checkpoints

/// A small world of the kind a robot scene builds: three boxes, two joints,
/// output in `dir` with one series open.
struct SmallWorld {
  World world;
  explicit SmallWorld(const std::string& dir) : world(WorldSettings{}, dir) {
    std::filesystem::create_directories(dir + "/series");
    BodyHandle prev;
    for (int i = 0; i < 3; ++i) {
      BodyDesc d;
      d.name = "segment_" + std::to_string(i);
      d.shape.kind = ShapeKind::Box;
      d.mass_kg = 0.1;
      d.pose.position_m = Vec3(0.1 * i, 0, 0.05);
      d.motion = i == 1 ? MotionMode::FreeHeave : MotionMode::Free;
      BodyHandle b = world.create_body(d);
      if (prev.valid()) {
        RevoluteJointDesc j;
        j.parent = prev;
        j.child = b;
        j.pivot_in_parent_m = Vec3(0.05, 0, 0);
        j.pivot_in_child_m = Vec3(-0.05, 0, 0);
        world.create_revolute_joint(j);
      }
      prev = b;
    }
    Series s = world.open_series("com", {"t_s", "x_m"});
    s.append({0.0, 1.0});
  }
};

/// Reads a checkpoint payload as the run loop does on --resume: the scene
/// text, the world's state, then each plugin's label and state blob (read
/// here with StateReader's typed reads, as a plugin would).
inline void read_payload(const std::string& payload, const std::string& dir) {
  StateReader in(payload.data(), payload.size(), "fuzz checkpoint");
  std::string yaml;
  in.string(yaml);
  // One world per folder for the process: building a Bullet world costs more
  // than the rest of an input. load_state overwrites all of its state (the
  // series file may be left shorter by an earlier input).
  static std::map<std::string, std::unique_ptr<SmallWorld>> worlds;
  auto& w = worlds[dir];
  if (!w) w = std::make_unique<SmallWorld>(dir);
  w->world.load_state(in);
  auto count = in.value<std::uint64_t>();
  for (std::uint64_t i = 0; i < count && !in.at_end(); ++i) {
    std::string label, blob;
    in.string(label);
    in.string(blob);
    StateReader part(blob.data(), blob.size(), "fuzz plugin state");
    int step = 0;
    while (!part.at_end()) {
      switch (step++ % 6) {
        case 0: part.value<double>(); break;
        case 1: { std::vector<double> v; part.vector(v); break; }
        case 2: { std::string s; part.string(s); break; }
        case 3: part.value<bool>(); break;
        case 4: { std::vector<std::int32_t> v; part.vector(v); break; }
        case 5: { std::uint16_t x; part.value(x); break; }
      }
    }
  }
}

/// The first byte picks the mode: even, the rest is a whole checkpoint file;
/// odd, the rest is a payload that gets a valid header (so the fuzzer gets
/// past the checksum to the state readers). `dir` is a scratch folder.
inline std::string checkpoint_input(const std::string& input, const std::string& dir) {
  if (input.empty()) return "empty";
  const std::string path = dir + "/checkpoint.bin";
  const std::string body = input.substr(1);
  const bool wrap = (static_cast<unsigned char>(input[0]) & 1) != 0;
  std::string payload;
  if (wrap) {
    write_checkpoint_file(path, body);
    try {
      payload = read_checkpoint_file(path);
    } catch (const InputError& e) {
      throw FuzzInvariant(std::string("a checkpoint just written is refused: ") + e.what());
    }
    if (payload != body) throw FuzzInvariant("a checkpoint reads back other bytes than were written");
  } else {
    write_bytes(path, body);
    try {
      payload = read_checkpoint_file(path);
    } catch (const InputError& e) {
      return e.what();
    }
  }
  try {
    read_payload(payload, dir + "/run");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Seeds: a checkpoint of the small world in both modes.
inline void write_checkpoint_seeds(const std::string& out_dir) {
  const std::string dir = scratch_dir("checkpoint_seed");
  SmallWorld w(dir + "/run");
  StateWriter out;
  out.string("name: fuzz\nworld: {dt_s: 0.001, duration_s: 1}\n");
  w.world.save_state(out);
  out.value<std::uint64_t>(1);
  StateWriter part;
  part.value(1.25);
  part.vector(std::vector<double>{1, 2, 3});
  part.string("phase");
  part.value(true);
  part.vector(std::vector<std::int32_t>{7, 8});
  part.value<std::uint16_t>(3);
  out.string("gait plugin 'gait' (traveling_wave)");
  out.string(part.buffer());
  write_bytes(out_dir + "/payload", std::string(1, '\1') + out.buffer());
  write_checkpoint_file(dir + "/c.bin", out.buffer());
  write_bytes(out_dir + "/file", std::string(1, '\0') + read_bytes(dir + "/c.bin"));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- bed cache

/// The key the fuzzed bed files are read with (the seeds hold it).
inline const std::string& bed_fuzz_key() {
  static const std::string key = "dem bed key for fuzzing: container [0 0 0] [0.1 0.1 0.1]";
  return key;
}

/// The first byte picks the mode: even, the rest is a whole bed cache file;
/// odd, the rest gets its checksum appended (past the checksum check).
inline std::string bed_cache_input(const std::string& input, const std::string& dir) {
  if (input.empty()) return "empty";
  std::string body = input.substr(1);
  if (static_cast<unsigned char>(input[0]) & 1) {
    const std::uint64_t sum = dem::fnv1a(body.data(), body.size());
    body.append(reinterpret_cast<const char*>(&sum), 8);
  }
  const std::string path = dir + "/bed.bin";
  write_bytes(path, body);
  dem::ParticleArrays p;
  dem::PrepReport rep;
  std::string why;
  if (!dem::load_bed(path, bed_fuzz_key(), p, rep, &why)) {
    if (why.empty()) throw FuzzInvariant("load_bed refused a file without saying why");
    return why;
  }
  const std::size_t n = p.size();
  for (const auto* a : {&p.x, &p.y, &p.z, &p.radius, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz})
    if (a->size() != n) throw FuzzInvariant("load_bed returned arrays of different lengths");
  if (p.id.size() != n || rep.particles < 0 || static_cast<std::size_t>(rep.particles) != n)
    throw FuzzInvariant("load_bed's report does not match its particles");
  // What it accepted, saved again, reads back the same.
  const std::string again = dir + "/bed_again.bin";
  if (!dem::save_bed(again, bed_fuzz_key(), p, rep)) throw std::runtime_error("fuzz harness: cannot write " + again);
  dem::ParticleArrays q;
  dem::PrepReport rep2;
  if (!dem::load_bed(again, bed_fuzz_key(), q, rep2, &why)) throw FuzzInvariant("a saved bed is refused: " + why);
  if (q.size() != n || (n > 0 && (std::memcmp(q.x.data(), p.x.data(), n * sizeof(double)) != 0 ||
                                   std::memcmp(q.radius.data(), p.radius.data(), n * sizeof(double)) != 0)))
    throw FuzzInvariant("a saved bed reads back other particles");
  return "";
}

/// Seeds: a two-particle bed in both modes.
inline void write_bed_seeds(const std::string& out_dir) {
  const std::string dir = scratch_dir("bed_seed");
  dem::ParticleArrays p;
  p.push(0.01, 0.02, 0.03, 0.003, 0.1, 0, 0, 0, 0, 1);
  p.push(0.04, 0.05, 0.06, 0.0029);
  dem::PrepReport rep;
  rep.particles = 2;
  rep.poured = 3;
  rep.surface_z = 0.07;
  rep.packing_fraction = 0.6;
  dem::save_bed(dir + "/b.bin", bed_fuzz_key(), p, rep);
  std::string file = read_bytes(dir + "/b.bin");
  write_bytes(out_dir + "/file", std::string(1, '\0') + file);
  write_bytes(out_dir + "/body", std::string(1, '\1') + file.substr(0, file.size() - 8));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- DEM engine state

/// The engine a DEM checkpoint is loaded into: the study's law in a 0.1 m box
/// at the study's step, one thread (the state is law-independent).
inline std::unique_ptr<dem::EngineBase> dem_state_engine() {
  dem::EngineConfig c;
  for (int k = 0; k < 3; ++k) c.container.hi[k] = 0.1;
  return std::make_unique<dem::Engine<dem::HertzCoulomb>>(c, dem::HertzCoulomb::Params{});
}

/// The DEM engine's part of a checkpoint (EngineBase::load_state). What it
/// accepts saves back to exactly the bytes it read, loads again, and steps
/// with at most a clean fault (SimulationError).
inline std::string dem_state_input(const std::string& input) {
  auto engine = dem_state_engine();
  StateReader in(input.data(), input.size(), "dem");
  try {
    engine->load_state(in);
  } catch (const InputError& e) {
    return e.what();
  }
  StateWriter saved;
  engine->save_state(saved);
  if (input.compare(0, saved.buffer().size(), saved.buffer()) != 0)
    throw FuzzInvariant("an accepted DEM state saves back other bytes than it read");
  auto again = dem_state_engine();
  StateReader in_again(saved.buffer().data(), saved.buffer().size(), "dem");
  try {
    again->load_state(in_again);
  } catch (const InputError& e) {
    throw FuzzInvariant(std::string("a saved DEM state is refused: ") + e.what());
  }
  try {
    engine->run(3);
  } catch (const SimulationError&) {
  }
  return "";
}

/// Seeds: a few particles in the box, saved before and after some steps.
inline void write_dem_state_seeds(const std::string& out_dir) {
  auto engine = dem_state_engine();
  dem::ParticleArrays p;
  for (int i = 0; i < 6; ++i) p.push(0.02 + 0.006 * i, 0.05, 0.01 + 0.004 * (i % 2), 0.003, 0.1 * i, 0, 0);
  engine->set_particles(p);
  StateWriter before;
  engine->save_state(before);
  write_bytes(out_dir + "/fresh", before.buffer());
  engine->run(50);
  StateWriter after;
  engine->save_state(after);
  write_bytes(out_dir + "/stepped", after.buffer());
}

// ---------------------------------------------------------------- Lua sandbox

/// Runs a Lua chunk as `scincus script --sandbox` with a short wall-clock
/// limit and a small memory limit; `dir` is a scratch folder (cleaned here).
/// Returns the exit code. Sweeps cannot start child processes (the
/// executable does not exist); a tiny scene `tiny.yaml` sits next to the
/// script, and the script runs from `dir`.
inline int lua_input(const std::string& chunk, const std::string& dir, double wall_limit_s = 0.25) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove_all(dir + "/out", ec);
  const std::string script = dir + "/fuzz.lua";
  write_bytes(script, chunk);
  if (!fs::exists(dir + "/tiny.yaml")) {
    write_bytes(dir + "/tiny.yaml",
                "name: tiny\nparams:\n  duration_s: 0.05\nworld:\n  dt_s: 1.0e-3\n  duration_s: ${duration_s}\n"
                "robot:\n  type: segmented\n  segments: 3\n  length_m: 0.2\n  motion: free_heave\n"
                "  center_m: [0, 0, 0.027]\ngait:\n  type: traveling_wave\n  frequency_hz: 1\n"
                "  amplitude_rad: 0.6\ncontacts:\n  rigid_floor: {friction: 0.3}\n"
                "sensors:\n  com_tracker: {rate_hz: 100}\n");
  }
  ScriptOptions o;
  o.script_path = script;
  o.sandbox = true;
  o.sandbox_out_dir = dir + "/out";
  o.wall_limit_s = wall_limit_s;
  o.memory_limit_bytes = std::size_t(64) << 20;
  o.quiet = true;
  o.executable = dir + "/no-such-scincus";
  // As `cd DIR && scincus script --sandbox fuzz.lua`: relative names are the script's.
  struct Cwd {
    fs::path saved = fs::current_path();
    explicit Cwd(const std::string& d) { fs::current_path(d); }
    ~Cwd() {
      std::error_code e;
      fs::current_path(saved, e);
    }
  } cwd(dir);
  int code = run_lua_script(o);
  fs::remove_all(dir + "/out", ec);
  return code;
}

}  // namespace scincus::fuzz
