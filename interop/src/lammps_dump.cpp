#include "scincus/interop/lammps_dump.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace scincus::interop {

std::string LammpsDumpWriter::frame_text(const ParticleFrame& f, const DumpBox* box, std::size_t index) {
  const std::size_t n = f.size();
  // the particles' extent, surfaces included, for the sides without a wall
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const std::vector<double>* c[3] = {&f.x, &f.y, &f.z};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], (*c[k])[i] - f.radius[i]);
      hi[k] = std::max(hi[k], (*c[k])[i] + f.radius[i]);
    }
  for (int k = 0; k < 3; ++k)
    if (n == 0) lo[k] = hi[k] = 0;
  std::string t;
  char line[256];
  // TIME before TIMESTEP, as LAMMPS's `dump_modify time yes` writes it (its
  // read_dump takes no other order)
  std::snprintf(line, sizeof line,
                "ITEM: TIME\n%.17g\nITEM: TIMESTEP\n%zu\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS", f.time_s, index,
                n);
  t += line;
  double blo[3], bhi[3];
  for (int k = 0; k < 3; ++k) {
    const bool wl = box && box->wall_lo[k], wh = box && box->wall_hi[k];
    blo[k] = wl ? box->lo[k] : lo[k];
    bhi[k] = wh ? box->hi[k] : hi[k];
    t += std::string(" ") + (wl ? 'f' : 's') + (wh ? 'f' : 's');
  }
  t += "\n";
  for (int k = 0; k < 3; ++k) {
    std::snprintf(line, sizeof line, "%.9g %.9g\n", blo[k], bhi[k]);
    t += line;
  }
  const bool velocity = !f.vx.empty(), speed = !velocity && !f.speed.empty();
  t += std::string("ITEM: ATOMS id type radius x y z") + (velocity ? " vx vy vz" : speed ? " speed" : "") + "\n";
  const std::vector<std::int32_t> type = size_class_types(f.radius);
  t.reserve(t.size() + n * kDumpBytesPerParticle);
  for (std::size_t i = 0; i < n; ++i) {
    // LAMMPS atom ids start at 1 (0 is refused by its readers): the particle's id + 1
    int k = std::snprintf(line, sizeof line, "%d %d %.9g %.9g %.9g %.9g", f.id[i] + 1, type[i], f.radius[i], f.x[i],
                          f.y[i], f.z[i]);
    if (velocity)
      k += std::snprintf(line + k, sizeof line - k, " %.6g %.6g %.6g", f.vx[i], f.vy[i], f.vz[i]);
    else if (speed)
      k += std::snprintf(line + k, sizeof line - k, " %.6g", f.speed[i]);
    t.append(line, k);
    t += '\n';
  }
  return t;
}

void LammpsDumpWriter::open(const std::string& path, std::size_t keep_frames) {
  close();
  path_ = path;
  frames_ = 0;
  long keep_bytes = 0;
  if (keep_frames > 0) {
    // find where frame keep_frames starts: the (keep_frames+1)-th "ITEM: TIME" line
    std::FILE* in = std::fopen(path.c_str(), "rb");
    if (in) {
      std::vector<char> text;
      char buf[65536];
      std::size_t got;
      while ((got = std::fread(buf, 1, sizeof buf, in)) > 0) text.insert(text.end(), buf, buf + got);
      std::fclose(in);
      const std::string marker = "ITEM: TIME\n";
      std::size_t at = 0, seen = 0;
      keep_bytes = static_cast<long>(text.size());
      const std::string s(text.begin(), text.end());
      while ((at = s.find(marker, at)) != std::string::npos) {
        if (at == 0 || s[at - 1] == '\n') {
          if (seen == keep_frames) {
            keep_bytes = static_cast<long>(at);
            break;
          }
          ++seen;
        }
        at += marker.size();
      }
      frames_ = std::min(seen, keep_frames);
    }
  }
  if (keep_bytes > 0 && truncate(path.c_str(), keep_bytes) == 0) {
    file_ = std::fopen(path.c_str(), "ab");
  } else {
    frames_ = 0;
    file_ = std::fopen(path.c_str(), "wb");
  }
  if (!file_) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

void LammpsDumpWriter::write(const ParticleFrame& frame, const DumpBox* box) {
  if (!file_) throw std::runtime_error("LAMMPS dump: no file open");
  const std::string t = frame_text(frame, box, frames_);
  if (std::fwrite(t.data(), 1, t.size(), file_) != t.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  ++frames_;
}

void LammpsDumpWriter::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace scincus::interop
