#pragma once
// Small helpers shared by the tests: temporary folders, files, and running the
// `scincus` command as a user would.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <map>
#include <string>
#include <vector>

namespace scincus::test {

// Beds prepared by a test go to the build tree's own cache, never the user's
// (~/.cache/scincus): a result must not depend on what other runs left there.
// test.sh empties it before the suite; a test may still set its own.
inline const bool kTestCacheDirIsSet = [] {
  setenv("SCINCUS_CACHE_DIR", SCINCUS_BINARY_DIR "/test_cache", 0);
  return true;
}();

inline std::string make_temp_dir(const std::string& tag) {
  std::string pattern = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/scincus_" + tag + "_XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) return "";
  return buf.data();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline bool file_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs a shell command line, capturing its output and exit code.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  std::string full = command + " 2>&1";
  FILE* p = popen(full.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// `scincus ARGS` with the build's plugins.
inline CommandResult run_scincus(const std::string& args) {
  return run_command(std::string(SCINCUS_EXE) + " " + args);
}

// The two numbers printed after `tag` in `text` ("DRAG\t1.05 1.05"): false
// when the tag or either number is missing.
inline bool two_numbers_after(const std::string& text, const std::string& tag, double& a, double& b) {
  const auto at = text.find(tag);
  return at != std::string::npos && std::sscanf(text.c_str() + at + tag.size(), "%lf %lf", &a, &b) == 2;
}

inline std::string source_path(const std::string& relative) { return std::string(SCINCUS_SOURCE_DIR) + "/" + relative; }

/// Header line of a CSV file.
inline std::string csv_header(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

/// Columns of a CSV file with a header row, as numbers.
inline std::vector<std::vector<double>> read_csv_columns(const std::string& path, std::vector<std::string>* names = nullptr) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::vector<double>> cols;
  if (!std::getline(f, line)) return cols;
  std::vector<std::string> header;
  std::stringstream hs(line);
  std::string cell;
  while (std::getline(hs, cell, ',')) header.push_back(cell);
  cols.resize(header.size());
  while (std::getline(f, line)) {
    std::stringstream ls(line);
    size_t i = 0;
    while (std::getline(ls, cell, ',') && i < cols.size()) cols[i++].push_back(std::atof(cell.c_str()));
  }
  if (names) *names = header;
  return cols;
}

/// The columns of a CSV file by header name (a missing name throws from at()).
inline std::map<std::string, std::vector<double>> read_csv_by_name(const std::string& path) {
  std::vector<std::string> names;
  auto cols = read_csv_columns(path, &names);
  std::map<std::string, std::vector<double>> by_name;
  for (size_t k = 0; k < names.size() && k < cols.size(); ++k) by_name[names[k]] = std::move(cols[k]);
  return by_name;
}

/// A number from a flat summary.json ("key": value).
inline double json_number(const std::string& json, const std::string& key) {
  auto pos = json.find("\"" + key + "\":");
  if (pos == std::string::npos) return NAN;
  return std::atof(json.c_str() + pos + key.size() + 3);
}

/// The numbers of a JSON array value (summary.json's lists).
inline std::vector<double> json_array(const std::string& json, const std::string& key) {
  std::vector<double> out;
  auto pos = json.find("\"" + key + "\":");
  if (pos == std::string::npos) return out;
  pos = json.find('[', pos);
  const auto end = json.find(']', pos);
  const char* p = json.c_str() + pos + 1;
  while (p < json.c_str() + end) {
    char* next = nullptr;
    const double v = std::strtod(p, &next);
    if (next == p) {
      ++p;
      continue;
    }
    out.push_back(v);
    p = next;
  }
  return out;
}

/// summary.json without the lines that measure the machine rather than the
/// run (wall-clock times, throughput, memory held) or say where the bed came from (a
/// second run loads it from the cache): what two equal runs must share.
inline std::string summary_without_machine_figures(const std::string& summary) {
  std::string out, line;
  std::istringstream in(summary);
  while (std::getline(in, line)) {
    bool machine = false;
    for (const char* key : {"wall_s\"", "particle_steps_per_s", "bytes_per_particle", "\"bed\"", "\"bed_from_cache\""})
      machine = machine || line.find(key) != std::string::npos;
    if (!machine) out += line + "\n";
  }
  return out;
}

}  // namespace scincus::test
