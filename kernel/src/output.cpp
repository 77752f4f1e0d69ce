#include "scincus/output.h"

#include <cctype>

namespace scincus {

const char* output_kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::SeriesColumn: return "series column";
    case OutputKind::SummaryKey: return "summary key";
    case OutputKind::File: return "file";
  }
  return "?";
}

OutputDecl series_column(std::string name, std::string unit, std::string doc) {
  return OutputDecl{OutputKind::SeriesColumn, std::move(name), std::move(unit), std::move(doc)};
}
OutputDecl summary_key(std::string name, std::string unit, std::string doc) {
  return OutputDecl{OutputKind::SummaryKey, std::move(name), std::move(unit), std::move(doc)};
}
OutputDecl output_file(std::string name, std::string doc) {
  return OutputDecl{OutputKind::File, std::move(name), "", std::move(doc)};
}

namespace {
bool matches_from(const std::string& declared, size_t d, const std::string& actual, size_t a,
                  const std::string& instance_name) {
  static const std::string kIndex = "<j>", kInstance = "<instance>";
  while (d < declared.size()) {
    if (declared.compare(d, kIndex.size(), kIndex) == 0) {
      size_t digits = a;
      while (digits < actual.size() && std::isdigit(static_cast<unsigned char>(actual[digits]))) ++digits;
      if (digits == a) return false;
      // The index is greedy: a declared name never puts a digit right after it.
      d += kIndex.size();
      a = digits;
      continue;
    }
    if (declared.compare(d, kInstance.size(), kInstance) == 0) {
      if (actual.compare(a, instance_name.size(), instance_name) != 0) return false;
      d += kInstance.size();
      a += instance_name.size();
      continue;
    }
    if (a >= actual.size() || declared[d] != actual[a]) return false;
    ++d;
    ++a;
  }
  return a == actual.size();
}
}  // namespace

bool output_name_matches(const std::string& declared, const std::string& actual, const std::string& instance_name) {
  return matches_from(declared, 0, actual, 0, instance_name);
}

const std::vector<OutputDecl>& kernel_output_decls() {
  static const std::vector<OutputDecl> decls = {
      summary_key("scincus_version", "", "the program's version"),
      summary_key("scene", "", "the scene's name"),
      summary_key("status", "", "running, ok, failed or interrupted (rewritten as the run goes)"),
      summary_key("error", "", "what stopped a failed or interrupted run"),
      summary_key("warnings", "", "what a reader must know before trusting the numbers (list of lines)"),
      summary_key("sim_time_s", "s", "simulated time reached"),
      summary_key("steps", "", "time steps taken"),
      summary_key("wall_s", "s", "wall-clock time of the run (of a resumed run: since it resumed)"),
      summary_key("setup_wall_s", "s", "wall time of the plugins' setup (a bed's preparation or its load from the cache)"),
      summary_key("gait_wall_s", "s", "wall time of the steps' gait phase"),
      summary_key("contacts_wall_s", "s", "wall time of the steps' contact phase (a DEM bed's sub-steps)"),
      summary_key("multibody_wall_s", "s", "wall time of the steps' multibody phase (Bullet: bodies and joints)"),
      summary_key("sensors_wall_s", "s", "wall time of the steps' sensor phase"),
      summary_key("particles", "", "particles of the contact plugins (DEM beads), when there are any"),
      summary_key("particle_steps_per_s", "1/s", "particles times steps over wall time: the throughput (a resumed run: its own steps)"),
      output_file("summary.json", "this summary"),
      output_file("scene.resolved.yaml", "the scene with every default, expression and --set resolved"),
      output_file("status", "the run's status word alone (running, ok, failed, interrupted), for job scripts"),
      output_file("checkpoint.bin", "the state to resume from (--checkpoint-every, or a run stopped by a signal)"),
      output_file("checkpoint_every_s", "the run's --checkpoint-every in seconds, which a resumed run keeps unless given another"),
  };
  return decls;
}

}  // namespace scincus
