#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace cicerone::io {

/// Appends plain values to a byte vector in this machine's byte order (x86-64 and ARM64 are
/// both little-endian; the session file says so in its meta table).
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out_.insert(out_.end(), p, p + sizeof(T));
  }
  void putBytes(const void* data, std::size_t size) {
    put<std::uint32_t>(std::uint32_t(size));
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + size);
  }
  void putString(const std::string& s) { putBytes(s.data(), s.size()); }
  template <typename T>
  void putVector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    putBytes(v.data(), v.size() * sizeof(T));
  }

 private:
  std::vector<std::uint8_t>& out_;
};

/// Reads what ByteWriter wrote, never past the end: a short or garbled record sets failed()
/// and yields zeros instead of reading foreign memory.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value{};
    if (!take(sizeof(T))) return value;
    std::memcpy(&value, data_ + pos_ - sizeof(T), sizeof(T));
    return value;
  }
  /// A length-prefixed byte run; empty (and failed) when the length runs past the end.
  std::vector<std::uint8_t> getBytes() {
    const std::uint32_t n = get<std::uint32_t>();
    if (failed_ || !take(n)) return {};
    return {data_ + pos_ - n, data_ + pos_};
  }
  std::string getString() {
    const std::uint32_t n = get<std::uint32_t>();
    if (failed_ || !take(n)) return {};
    return {reinterpret_cast<const char*>(data_ + pos_ - n), n};
  }
  template <typename T>
  std::vector<T> getVector() {
    const std::uint32_t n = get<std::uint32_t>();
    if (failed_ || n % sizeof(T) != 0 || !take(n)) {
      failed_ = true;
      return {};
    }
    std::vector<T> v(n / sizeof(T));
    std::memcpy(v.data(), data_ + pos_ - n, n);
    return v;
  }
  bool failed() const { return failed_; }
  bool atEnd() const { return pos_ == size_; }
  std::size_t position() const { return pos_; }

 private:
  bool take(std::size_t n) {
    if (failed_ || n > size_ - pos_) {
      failed_ = true;
      return false;
    }
    pos_ += n;
    return true;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace cicerone::io
