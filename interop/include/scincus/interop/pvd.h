#pragma once
// ParaView data collections (.pvd): the files of a time series and the time
// of each, which ParaView shows on its time bar. Opening the .pvd opens the
// whole series.
//
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="0.01" group="" part="0" file="dem_000001.vtp"/>
//
// The file is rewritten whole (atomically) after each frame, so a run that
// is killed leaves a collection listing every frame it completed.
#include <string>
#include <vector>

namespace scincus::interop {

class PvdCollection {
 public:
  struct Entry {
    double time_s;
    std::string file;  // relative to the .pvd's folder
  };

  explicit PvdCollection(std::string path) : path_(std::move(path)) {}

  /// Takes over the first `frames` entries of the collection already at the
  /// path (a resumed run continues the series it wrote before its
  /// checkpoint, dropping what came after); returns how many it found.
  std::size_t keep_existing(std::size_t frames);

  /// Adds a frame and rewrites the collection. Throws std::runtime_error
  /// when the file cannot be written.
  void add(double time_s, const std::string& file);

  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }

  /// The collection's text.
  static std::string text(const std::vector<Entry>& entries);
  /// The entries of a collection's text (written by text(); tolerant of
  /// spacing and attribute order).
  static std::vector<Entry> parse(const std::string& text);

 private:
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace scincus::interop
