#pragma once
// Whole files written so that a reader never sees half of one: the bytes go
// to a temporary file beside the target, which is then renamed over it (a
// rename within one folder is atomic on POSIX). A run killed mid-write
// leaves the previous version, never a truncated one.
#include <string>

namespace scincus::interop {

/// Writes `size` bytes to `path` atomically; throws std::runtime_error
/// naming the path when it cannot.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
inline void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, text.data(), text.size());
}

}  // namespace scincus::interop
