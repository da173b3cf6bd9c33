#pragma once
// The binary stream checkpoints are made of (engine/sim/checkpoint_directory.hpp has the files).
// Values are stored as their exact bytes (a double comes back bit for bit), in this machine's
// byte order (the file header records it). Each stage writes its own state into a block of its
// own, so a stage that reads back less or more than it wrote is caught at once, by name.
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "types.hpp"

namespace polydem {

// A checkpoint that cannot be read back: damaged, from another case, or from another version.
struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  // Plain values (numbers, flags, enums, small PODs): their bytes.
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "put() takes plain values; write members one by one");
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof value);
  }
  void put(const Vec2& v) {
    put(v.x());
    put(v.y());
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  void put(const char* s) { put(std::string(s)); }
  template <class T, std::size_t N>
  void put(const std::array<T, N>& a) {
    for (const T& v : a) put(v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
      bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    } else {
      for (const T& x : v) put(x);
    }
  }

  // A named, length-prefixed block: begin_block returns a handle for end_block.
  std::size_t begin_block(const std::string& name);
  void end_block(std::size_t handle);

  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  // Reads bytes[begin, end); `what` names the stream in messages ("checkpoint file X").
  StateReader(const std::string& bytes, std::string what)
      : data_(bytes.data()), at_(0), end_(bytes.size()), what_(std::move(what)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>, "get() reads plain values");
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  template <class T>
  void get(T& value) {
    if constexpr (std::is_same_v<T, Vec2>) {
      const double x = get<double>(), y = get<double>();
      value = Vec2(x, y);
    } else if constexpr (std::is_same_v<T, std::string>) {
      const auto n = count(1);
      value.assign(take(n), n);
    } else {
      value = get<T>();
    }
  }
  template <class T, std::size_t N>
  void get(std::array<T, N>& a) {
    for (T& v : a) get(v);
  }
  template <class T>
  void get(std::vector<T>& v) {
    if constexpr (std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>) {
      const auto n = count(sizeof(T));
      v.resize(n);
      if (n) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    } else {
      const auto n = count(1);
      v.resize(n);
      for (T& x : v) get(x);
    }
  }
  std::string get_string() {
    std::string s;
    get(s);
    return s;
  }

  // The block begin_block(name) wrote; throws if the next block has another name.
  StateReader block(const std::string& name);
  // The next block whatever its name, which is returned in `name`.
  StateReader any_block(std::string& name);
  // Throws unless every byte was read: a reader that stops early has misunderstood the data.
  void expect_end() const;
  bool at_end() const { return at_ == end_; }
  const std::string& what() const { return what_; }

 private:
  StateReader(const char* data, std::size_t begin, std::size_t end, std::string what)
      : data_(data), at_(begin), end_(end), what_(std::move(what)) {}
  const char* take(std::size_t n);
  // A length prefix, checked against what is left (each element at least `unit` bytes).
  std::size_t count(std::size_t unit);

  const char* data_;
  std::size_t at_, end_;
  std::string what_;
};

}  // namespace polydem
