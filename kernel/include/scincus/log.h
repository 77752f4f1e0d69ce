#pragma once
// One logger for every program and plugin: lines on stderr, "SOURCE: TEXT"
// ("SOURCE: warning: TEXT", "SOURCE: error: TEXT"), below a threshold that
// --quiet (warnings and errors only) and --verbose (debug too) set.
//
// Progress of long work (a run, a bed preparation, a sweep) goes through a
// ProgressLine: on a terminal one line rewritten in place twice a second; off
// a terminal (a log file, a Slurm job's output) a full line every
// heartbeat_s, so a long run shows that it is alive and how far it got.
#include <chrono>
#include <string>

#include "scincus/export.h"

namespace scincus {

enum class LogLevel { Debug, Info, Warning, Error };

/// Messages below `threshold` are dropped (default Info).
SCINCUS_API void set_log_threshold(LogLevel threshold);
SCINCUS_API LogLevel log_threshold();
SCINCUS_API bool log_enabled(LogLevel level);
/// One line on stderr (thread-safe; a progress line in place is ended first).
SCINCUS_API void log_message(LogLevel level, const std::string& source, const std::string& text);
/// printf-style convenience: log_format(LogLevel::Info, "dem", "t = %.2f s", t).
SCINCUS_API void log_format(LogLevel level, const char* source, const char* format, ...)
    __attribute__((format(printf, 3, 4)));

/// Seconds between progress lines off a terminal (default 30; <= 0: none).
SCINCUS_API void set_heartbeat_s(double seconds);
SCINCUS_API double heartbeat_s();
SCINCUS_API bool stderr_is_terminal();

/// "1:02:03" (or "--:--" for a negative or non-finite duration).
SCINCUS_API std::string format_duration_s(double seconds);

class SCINCUS_API ProgressLine {
 public:
  /// `source` prefixes the line ("scincus: t = ..."); nothing is shown
  /// below LogLevel::Info's threshold (--quiet).
  explicit ProgressLine(std::string source);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Shows `text` if it is time to (or always when `final`); `text` is
  /// built only then: pass a callable returning the line.
  template <class MakeText>
  void update(MakeText&& make_text, bool final = false) {
    if (due(final)) show(make_text(), final);
  }
  double elapsed_s() const;

 private:
  bool due(bool final);
  void show(const std::string& text, bool final);
  std::string source_;
  bool terminal_;
  bool shown_in_place_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace scincus
