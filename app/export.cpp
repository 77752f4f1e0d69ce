// `scincus export RUN_DIR --to vtk|lammps-dump [--out DIR]`: the snapshots a
// run saved (sensor `snapshots`, RUN_DIR/snapshots/*.scsnap) converted after
// the fact into the files ParaView (VTK .vtp + .pvd, particles and bodies)
// or OVITO (a LAMMPS text dump) open; the same writers as the dem plugin's
// own snapshots (interop/). A snapshot holds positions, radii, ids and
// speeds of the particles and the bodies' poses: velocity vectors, angular
// velocities and contact forces are not in it, so the files carry `speed`.
#include "export.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "scincus/interop/lammps_dump.h"
#include "scincus/log.h"
#include "scincus/interop/vtk_series.h"
#include "sensor/snapshots/snapshot_format.h"

namespace scincus::app {

namespace {


struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool is_dir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void make_dirs(const std::string& path) {
  for (std::size_t i = 1; i <= path.size(); ++i)
    if (i == path.size() || path[i] == '/') ::mkdir(path.substr(0, i).c_str(), 0755);
  if (!is_dir(path)) throw BadInput("cannot create the output folder " + path);
}

std::vector<std::string> snapshot_files(const std::string& run) {
  const std::string dir = run + "/snapshots";
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 7 && n.compare(n.size() - 7, 7, ".scsnap") == 0) names.push_back(n);
    }
    closedir(d);
  }
  std::sort(names.begin(), names.end());
  if (names.empty())
    throw BadInput(run + ": no snapshots (*.scsnap) in " + dir +
                   ": run the scene with the `snapshots` sensor "
                   "(sensors: {snapshots: {rate_hz: 30}}, or --set sensors.snapshots.rate_hz=30)");
  for (std::string& n : names) n = dir + "/" + n;
  return names;
}

interop::ParticleFrame particles(const snapshots::Frame& s) {
  interop::ParticleFrame f;
  f.time_s = s.t;
  const std::size_t n = s.x.size();
  f.x.assign(s.x.begin(), s.x.end());
  f.y.assign(s.y.begin(), s.y.end());
  f.z.assign(s.z.begin(), s.z.end());
  f.radius.assign(s.r.begin(), s.r.end());
  f.speed.assign(s.speed.begin(), s.speed.end());
  f.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) f.id[i] = s.id.empty() ? static_cast<std::int32_t>(i) : s.id[i];
  return f;
}

std::vector<interop::BodyGeometry> bodies(const snapshots::Header& h, const snapshots::Frame& s) {
  std::vector<interop::BodyGeometry> out;
  for (std::size_t b = 0; b < h.bodies.size(); ++b) {
    const snapshots::BodyInfo& i = h.bodies[b];
    interop::BodyGeometry g;
    g.name = i.name;
    g.shape = static_cast<interop::BodyShape>(i.shape);
    g.radius_m = i.radius;
    for (int k = 0; k < 3; ++k) g.half_extents_m[k] = i.half[k];
    g.length_m = i.length;
    g.width_m = i.width;
    g.height_m = i.height;
    const double* pose = &s.body_pose[7 * b];
    for (int k = 0; k < 3; ++k) g.position_m[k] = pose[k];
    for (int k = 0; k < 4; ++k) g.orientation_wxyz[k] = pose[3 + k];
    out.push_back(g);
  }
  return out;
}

interop::DumpBox container_box(const snapshots::Header& h) {
  interop::DumpBox box;
  if (!h.has_container) return box;  // no walls: the particles' extent
  const bool lo[3] = {h.side_x != 0, h.side_y != 0, h.floor != 0}, hi[3] = {h.side_x != 0, h.side_y != 0, h.lid != 0};
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = h.lo[k];
    box.hi[k] = h.hi[k];
    box.wall_lo[k] = lo[k];
    box.wall_hi[k] = hi[k];
  }
  return box;
}

std::string stem(const std::string& path) {
  std::string n = path.substr(path.rfind('/') + 1);
  return n.substr(0, n.size() - 7);  // ".scsnap"
}

// Converts one snapshot file; returns the frames written. A damaged or
// truncated frame ends the conversion (the frames before it are kept) with
// BadInput naming it.
std::size_t convert(const std::string& file, bool to_vtk, const std::string& out, std::string& written) {
  snapshots::Reader reader;
  std::string why;
  if (!reader.open(file, &why)) throw BadInput(why);
  const snapshots::Header& h = reader.header();
  const std::string name = stem(file);
  std::unique_ptr<interop::VtkSeriesWriter> vtk;
  interop::LammpsDumpWriter dump;
  const interop::DumpBox box = container_box(h);
  if (to_vtk) {
    vtk = std::make_unique<interop::VtkSeriesWriter>(out, name);
    written = vtk->particles_pvd() + (h.bodies.empty() ? "" : " and " + vtk->bodies_pvd());
  } else {
    written = out + "/" + name + ".lammpstrj";
    dump.open(written);
  }
  snapshots::Frame frame;
  std::size_t frames = 0;
  while (reader.next(frame, &why)) {
    const interop::ParticleFrame p = particles(frame);
    if (vtk)
      vtk->write(p, bodies(h, frame));
    else
      dump.write(p, h.has_container ? &box : nullptr);
    ++frames;
  }
  if (!why.empty())
    throw BadInput(why + " (" + std::to_string(frames) + " frames before it were converted into " + written + ")");
  return frames;
}

}  // namespace

int command_export(const ExportRequest& request) {
  try {
    if (!is_dir(request.run_dir)) throw BadInput(request.run_dir + ": no such run directory");
    const std::vector<std::string> files = snapshot_files(request.run_dir);
    const std::string out = request.out_dir.empty() ? request.run_dir + (request.to_vtk ? "/vtk" : "/dump")
                                                    : request.out_dir;
    make_dirs(out);
    for (const std::string& f : files) {
      std::string written;
      const std::size_t frames = convert(f, request.to_vtk, out, written);
      log_message(LogLevel::Info, "scincus export", f + ": " + std::to_string(frames) + " frames -> " + written);
    }
    return 0;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "scincus export: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scincus export: %s\n", e.what());
    return 1;
  }
}

}  // namespace scincus::app
