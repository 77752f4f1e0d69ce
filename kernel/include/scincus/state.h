#pragma once
// Checkpoint state: a plugin writes what it needs to continue a run
// bit-identically, and reads it back in the same order. Plain bytes of
// trivially copyable values, vectors and strings; reading past the end is a
// clear error, never undefined behaviour.
#include "scincus/export.h"
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "scincus/error.h"

namespace scincus {

class SCINCUS_API StateWriter {
 public:
  void bytes(const void* data, std::size_t n) { buffer_.append(static_cast<const char*>(data), n); }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint values must be trivially copyable");
    bytes(&v, sizeof v);
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint vectors must hold trivially copyable values");
    value<std::uint64_t>(v.size());
    bytes(v.data(), v.size() * sizeof(T));
  }
  void string(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes(s.data(), s.size());
  }
  const std::string& buffer() const { return buffer_; }

 private:
  std::string buffer_;
};

class SCINCUS_API StateReader {
 public:
  StateReader(const char* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}
  void bytes(void* out, std::size_t n) {
    if (n > size_ - pos_) throw InputError(what_ + ": checkpoint state ends early (corrupt or from another version)");
    if (n == 0) return;  // an empty vector's data() may be null: memcpy(nullptr, ..., 0) is undefined
    std::memcpy(out, data_ + pos_, n);
    pos_ += n;
  }
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable<T>::value, "checkpoint values must be trivially copyable");
    if constexpr (std::is_same<T, bool>::value) {
      // Only 0 and 1 are bools: any other byte would be undefined behaviour.
      unsigned char b = 0;
      bytes(&b, 1);
      if (b > 1) throw InputError(what_ + ": checkpoint holds " + std::to_string(b) + " where a bool belongs (corrupt)");
      return b == 1;
    } else {
      T v;
      bytes(&v, sizeof v);
      return v;
    }
  }
  template <class T>
  void value(T& v) { v = value<T>(); }
  template <class T>
  void vector(std::vector<T>& v) {
    auto n = value<std::uint64_t>();
    if (n > (size_ - pos_) / (sizeof(T) ? sizeof(T) : 1))
      throw InputError(what_ + ": checkpoint vector longer than the state (corrupt)");
    v.resize(n);
    bytes(v.data(), n * sizeof(T));
  }
  void string(std::string& s) {
    auto n = value<std::uint64_t>();
    if (n > size_ - pos_) throw InputError(what_ + ": checkpoint string longer than the state (corrupt)");
    s.assign(data_ + pos_, n);
    pos_ += n;
  }
  bool at_end() const { return pos_ == size_; }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace scincus
