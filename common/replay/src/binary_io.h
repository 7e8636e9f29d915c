// Little-endian binary writing and reading with a running FNV-1a 64 hash,
// for replay snapshots. Internal to flatslide_replay.
#pragma once

#include <bit>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "flatslide/replay_buffer.h"

namespace flatslide::replay_io {

inline constexpr uint64_t kFnvOffset = 14695981039346656037ull;
inline constexpr uint64_t kFnvPrime = 1099511628211ull;

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  void bytes(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ static_cast<uint8_t>(p[i])) * kFnvPrime;
    out_.write(p, static_cast<std::streamsize>(n));
  }
  void u64(uint64_t v) {
    char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    bytes(b, 8);
  }
  void u32(uint32_t v) {
    char b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    bytes(b, 4);
  }
  void i64(int64_t v) { u64(static_cast<uint64_t>(v)); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void flag(bool v) {
    const char c = v ? 1 : 0;
    bytes(&c, 1);
  }
  void text(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  uint64_t hash() const { return hash_; }

 private:
  std::ostream& out_;
  uint64_t hash_ = kFnvOffset;
};

// Every read names what it was reading when the stream ends early.
class Reader {
 public:
  explicit Reader(std::istream& in) : in_(in) {}
  void bytes(char* p, std::size_t n, const char* what) {
    in_.read(p, static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in_.gcount()) != n) {
      throw SnapshotError(std::string("replay snapshot truncated while reading ") + what);
    }
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ static_cast<uint8_t>(p[i])) * kFnvPrime;
  }
  uint64_t u64(const char* what) {
    unsigned char b[8];
    bytes(reinterpret_cast<char*>(b), 8, what);
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(b[i]) << (8 * i);
    return v;
  }
  uint32_t u32(const char* what) {
    unsigned char b[4];
    bytes(reinterpret_cast<char*>(b), 4, what);
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(b[i]) << (8 * i);
    return v;
  }
  int64_t i64(const char* what) { return static_cast<int64_t>(u64(what)); }
  int32_t i32(const char* what) { return static_cast<int32_t>(u32(what)); }
  double f64(const char* what) { return std::bit_cast<double>(u64(what)); }
  bool flag(const char* what) {
    char c = 0;
    bytes(&c, 1, what);
    if (c != 0 && c != 1) {
      throw SnapshotError(std::string("replay snapshot: ") + what + " byte " +
                          std::to_string(static_cast<int>(c)) + " is not a flag");
    }
    return c == 1;
  }
  // Text of at most `max` bytes.
  std::string text(std::size_t max, const char* what) {
    const uint32_t n = u32(what);
    if (n > max) {
      throw SnapshotError(std::string("replay snapshot: ") + what + " length " +
                          std::to_string(n) + " exceeds " + std::to_string(max));
    }
    std::string s(n, '\0');
    bytes(s.data(), n, what);
    return s;
  }
  uint64_t hash() const { return hash_; }

 private:
  std::istream& in_;
  uint64_t hash_ = kFnvOffset;
};

}  // namespace flatslide::replay_io
