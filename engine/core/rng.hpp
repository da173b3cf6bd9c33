#pragma once
// A seeded random stream whose numbers are the same on every platform and compiler.
// std::uniform_real_distribution is implementation-defined, so seeded runs would not
// reproduce across standard libraries; we map the 64-bit engine output ourselves.
#include <cstdint>
#include <stdexcept>
#include <random>
#include <sstream>
#include <string>

namespace polydem {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Index drawn with the given cumulative weights (last entry is the total).
  // The engine's complete state as text (the standard's operator<<), for checkpoints: a stream
  // restored with set_state continues with exactly the numbers the saved one would have drawn.
  std::string state() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  void set_state(const std::string& text) {
    std::istringstream in(text);
    in >> engine_;
    if (!in) throw std::runtime_error("not a random-stream state");
  }

  template <class Container>
  std::size_t pick(const Container& cumulative) {
    const double u = uniform() * cumulative.back();
    std::size_t k = 0;
    while (k + 1 < cumulative.size() && u >= cumulative[k]) ++k;
    return k;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace polydem
