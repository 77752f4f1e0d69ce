#pragma once
// A sensor's time series: series/<name>.csv, header with units, each row
// appended and flushed as it is recorded so that a crash or Ctrl-C keeps
// everything computed so far.
#include "scincus/export.h"
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "scincus/state.h"

namespace scincus {

/// The open file behind a series; the World keeps a reference so that a
/// checkpoint can record, and a resume restore, how much of it was written.
struct SCINCUS_API SeriesFile {
  std::string path;
  std::FILE* file = nullptr;
  ~SeriesFile();
};

class SCINCUS_API Series {
 public:
  Series() = default;
  /// Creates (truncates) `path` and writes the header; an empty path discards rows.
  Series(const std::string& path, std::vector<std::string> columns);
  /// Continues an existing file of a resumed run: no header is written.
  static Series resume(std::shared_ptr<SeriesFile> file, std::vector<std::string> columns);

  /// One row; `values.size()` must equal the column count.
  void append(const std::vector<double>& values);
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return path_; }
  bool is_open() const { return file_ && file_->file; }
  const std::shared_ptr<SeriesFile>& file() const { return file_; }

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::shared_ptr<SeriesFile> file_;
};

/// When a sensor samples: every 1/rate_hz of simulated time, the first
/// sample at the first step; rate 0 samples every step.
class SCINCUS_API SampleClock {
 public:
  explicit SampleClock(double rate_hz = 0.0) : period_s_(rate_hz > 0 ? 1.0 / rate_hz : 0.0) {}
  void save_state(StateWriter& out) const {
    out.value(next_s_);
    out.value(count_);
  }
  void load_state(StateReader& in) {
    in.value(next_s_);
    in.value(count_);
  }
  bool due(double t_s) {
    if (t_s + 1e-12 < next_s_) return false;
    // Scheduled on a grid, so the sample times do not drift with rounding.
    count_ += 1;
    next_s_ = period_s_ * count_;
    return true;
  }

 private:
  double period_s_;
  double next_s_ = 0.0;
  long long count_ = 0;
};

}  // namespace scincus
