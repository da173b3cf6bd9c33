#pragma once
// FNV-1a, 64 bits: the project's one hash, written once. It makes the state hash of a run (its
// particles' exact bytes), a checkpoint's checksum and a case's fingerprint. Not a defence
// against tampering, only against damage and difference: two inputs that differ in any byte
// hash alike with probability 2^-64.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace polydem {

class Fnv1a {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) {
      h_ ^= p[k];
      h_ *= 0x100000001b3ull;
    }
  }
  void add(std::string_view text) { add(text.data(), text.size()); }
  void add(double v) { add(&v, sizeof v); }  // its exact bytes
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace polydem
