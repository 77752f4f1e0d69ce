// The logger and the progress line (scincus/log.h).
#include "scincus/log.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>

namespace scincus {

namespace {
std::atomic<int> g_threshold{static_cast<int>(LogLevel::Info)};
std::atomic<double> g_heartbeat_s{30.0};
std::mutex g_stderr_mutex;
// A progress line is on the terminal without its newline: the next message
// ends it first so the two do not share a line.
bool g_line_open = false;

const char* level_tag(LogLevel level) {
  switch (level) {
    case LogLevel::Warning: return "warning: ";
    case LogLevel::Error: return "error: ";
    case LogLevel::Debug: return "debug: ";
    case LogLevel::Info: break;
  }
  return "";
}
}  // namespace

void set_log_threshold(LogLevel threshold) { g_threshold = static_cast<int>(threshold); }
LogLevel log_threshold() { return static_cast<LogLevel>(g_threshold.load()); }
bool log_enabled(LogLevel level) { return static_cast<int>(level) >= g_threshold.load(); }

void log_message(LogLevel level, const std::string& source, const std::string& text) {
  if (!log_enabled(level)) return;
  std::lock_guard<std::mutex> lock(g_stderr_mutex);
  if (g_line_open) std::fputc('\n', stderr), g_line_open = false;
  std::fprintf(stderr, "%s%s%s%s\n", source.c_str(), source.empty() ? "" : ": ", level_tag(level), text.c_str());
  std::fflush(stderr);
}

void log_format(LogLevel level, const char* source, const char* format, ...) {
  if (!log_enabled(level)) return;
  char buffer[1024];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  log_message(level, source, buffer);
}

void set_heartbeat_s(double seconds) { g_heartbeat_s = seconds; }
double heartbeat_s() { return g_heartbeat_s.load(); }
bool stderr_is_terminal() { return isatty(STDERR_FILENO) == 1; }

std::string format_duration_s(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  char buf[32];
  const long long total = std::llround(s);
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", total / 3600, total / 60 % 60, total % 60);
  return buf;
}

ProgressLine::ProgressLine(std::string source)
    : source_(std::move(source)), terminal_(stderr_is_terminal()),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() {
  if (!shown_in_place_) return;
  std::lock_guard<std::mutex> lock(g_stderr_mutex);
  if (g_line_open) std::fputc('\n', stderr), g_line_open = false;
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ProgressLine::due(bool final) {
  if (!log_enabled(LogLevel::Info)) return false;
  const auto now = std::chrono::steady_clock::now();
  const double since_s = std::chrono::duration<double>(now - last_).count();
  const double every_s = terminal_ ? 0.5 : heartbeat_s();
  if (!final && (every_s <= 0 || since_s < every_s)) return false;
  // Off a terminal a final line is worth printing only if the work was long
  // enough to have had a heartbeat: short runs stay quiet in logs.
  if (final && !terminal_ && (heartbeat_s() <= 0 || elapsed_s() < heartbeat_s())) return false;
  last_ = now;
  return true;
}

void ProgressLine::show(const std::string& text, bool final) {
  std::lock_guard<std::mutex> lock(g_stderr_mutex);
  if (terminal_) {
    std::fprintf(stderr, "\r%s: %s\033[K", source_.c_str(), text.c_str());
    g_line_open = !final;
    if (final) std::fputc('\n', stderr);
    shown_in_place_ = true;
  } else {
    std::fprintf(stderr, "%s: %s\n", source_.c_str(), text.c_str());
  }
  std::fflush(stderr);
}

}  // namespace scincus
