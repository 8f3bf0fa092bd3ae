// Values to bytes and back, for what rank 0 sends the other ranks once (the
// settings, the tables kept by id): trivially copyable values as they are,
// strings and vectors with their length first, other structs through a
// visit_fields(archive, value) overload found by argument-dependent lookup
// (one field list serves both directions). Pure: the transport is
// MpiContext::broadcast.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace damsph {

class ByteWriter {
 public:
  template <class T>
  void operator()(const T& x) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      append(&x, sizeof(T));
    } else {
      visit_fields(*this, x);
    }
  }
  void operator()(const std::string& s) {
    (*this)(static_cast<std::uint64_t>(s.size()));
    append(s.data(), s.size());
  }
  template <class T>
  void operator()(const std::vector<T>& v) {
    (*this)(static_cast<std::uint64_t>(v.size()));
    if constexpr (std::is_trivially_copyable_v<T>) {
      append(v.data(), v.size() * sizeof(T));
    } else {
      for (const T& x : v) (*this)(x);
    }
  }
  template <class T, std::size_t N>
  void operator()(const std::array<T, N>& a) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      append(a.data(), sizeof(a));
    } else {
      for (const T& x : a) (*this)(x);
    }
  }
  std::vector<std::byte>& bytes() { return bytes_; }

 private:
  void append(const void* data, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    if (n) std::memcpy(bytes_.data() + at, data, n);
  }
  std::vector<std::byte> bytes_;
};

/// Reads what a ByteWriter wrote, in the same order; std::runtime_error if
/// the bytes run out (a message from another version of damsph).
class ByteReader {
 public:
  explicit ByteReader(const std::vector<std::byte>& bytes) : bytes_(bytes) {}
  template <class T>
  void operator()(T& x) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      take(&x, sizeof(T));
    } else {
      visit_fields(*this, x);
    }
  }
  void operator()(std::string& s) {
    s.resize(length(1));
    take(s.data(), s.size());
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    v.resize(length(std::is_trivially_copyable_v<T> ? sizeof(T) : 1));
    if constexpr (std::is_trivially_copyable_v<T>) {
      take(v.data(), v.size() * sizeof(T));
    } else {
      for (T& x : v) (*this)(x);
    }
  }
  template <class T, std::size_t N>
  void operator()(std::array<T, N>& a) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      take(a.data(), sizeof(a));
    } else {
      for (T& x : a) (*this)(x);
    }
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  std::size_t length(std::size_t least_bytes_each) {
    std::uint64_t n = 0;
    take(&n, sizeof n);
    if (n > (bytes_.size() - at_) / std::max<std::size_t>(least_bytes_each, 1))
      throw std::runtime_error("ByteReader: a length past the end of the message");
    return static_cast<std::size_t>(n);
  }
  void take(void* data, std::size_t n) {
    if (n > bytes_.size() - at_) throw std::runtime_error("ByteReader: the message ends early");
    if (n) std::memcpy(data, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::vector<std::byte>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace damsph
