#pragma once
// Reading the project's VTK files with VTK itself: interop/tests/read_vtk.py
// under a python3 that imports VTK (Debian's python3-vtk9, which setup.sh
// installs). Without one the tests skip, unless SCINCUS_REQUIRE_PYTHON_VTK=1
// (CI: .ci/run) makes that a failure.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace scincus::test {

/// The first of $SCINCUS_PYTHON, python3, /usr/bin/python3 that imports
/// VTK's XML readers ("" when none does). A python on PATH (pyenv, a venv)
/// may lack the Debian package that /usr/bin/python3 has.
inline const std::string& python_with_vtk() {
  static const std::string found = [] {
    std::vector<std::string> candidates;
    if (const char* p = std::getenv("SCINCUS_PYTHON")) candidates.push_back(p);
    candidates.push_back("python3");
    candidates.push_back("/usr/bin/python3");
    for (const std::string& py : candidates)
      if (run_command(py + " -c 'import vtkmodules.vtkIOXML' >/dev/null").exit_code == 0) return py;
    return std::string();
  }();
  return found;
}

#define SCINCUS_SKIP_WITHOUT_PYTHON_VTK()                                                         \
  do {                                                                                            \
    if (scincus::test::python_with_vtk().empty()) {                                               \
      const char* require = std::getenv("SCINCUS_REQUIRE_PYTHON_VTK");                            \
      if (require && std::string(require) == "1") FAIL() << "no python3 with VTK (python3-vtk9)"; \
      GTEST_SKIP() << "no python3 that imports vtk (apt-get install python3-vtk9)";               \
    }                                                                                             \
  } while (0)

/// What read_vtk.py printed about a collection, line by line as tokens.
struct VtkReadout {
  int exit_code = -1;
  std::string output;
  std::vector<std::vector<std::string>> lines;
  /// The lines whose first token is `kind` and second is `frame`.
  std::vector<std::vector<std::string>> of(const std::string& kind, int frame) const {
    std::vector<std::vector<std::string>> out;
    for (const auto& l : lines)
      if (l.size() >= 2 && l[0] == kind && l[1] == std::to_string(frame)) out.push_back(l);
    return out;
  }
  /// `frame K ...` as key -> value ("time", "points", "cells", "time_value", "file").
  std::string frame_value(int frame, const std::string& key) const {
    for (const auto& l : of("frame", frame))
      for (std::size_t k = 2; k + 1 < l.size(); k += 2)
        if (l[k] == key) return l[k + 1];
    return "";
  }
  int frames() const {
    for (const auto& l : lines)
      if (l.size() == 2 && l[0] == "frames") return std::atoi(l[1].c_str());
    return -1;
  }
  /// Components of array NAME in `where` (point, cell, field) of a frame; -1 when absent.
  int components(int frame, const std::string& where, const std::string& name) const {
    for (const auto& l : of("array", frame))
      if (l.size() == 5 && l[2] == where && l[3] == name) return std::atoi(l[4].c_str());
    return -1;
  }
};

inline VtkReadout read_with_vtk(const std::string& pvd, int id = -1) {
  VtkReadout r;
  const CommandResult c = run_command(python_with_vtk() + " " + source_path("interop/tests/read_vtk.py") + " '" + pvd +
                                      "'" + (id >= 0 ? " --id " + std::to_string(id) : std::string()));
  r.exit_code = c.exit_code;
  r.output = c.output;
  std::istringstream in(c.output);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> tokens;
    std::string t;
    while (ls >> t) tokens.push_back(t);
    r.lines.push_back(tokens);
  }
  return r;
}

}  // namespace scincus::test
