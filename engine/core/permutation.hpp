#pragma once
// The inverse of a reordering: order[k] names the old index that goes to place k; the result
// maps each old index to its new place. Throws std::invalid_argument unless order names every
// index of [0, n) exactly once (`what` names the caller in the message).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace polydem {

inline std::vector<std::uint32_t> inverse_permutation(const std::vector<std::uint32_t>& order, std::size_t n,
                                                      const char* what) {
  constexpr std::uint32_t kUnset = ~0u;
  std::vector<std::uint32_t> map(n, kUnset);
  bool valid = order.size() == n;
  for (std::size_t k = 0; valid && k < order.size(); ++k) {
    valid = order[k] < n && map[order[k]] == kUnset;
    if (valid) map[order[k]] = static_cast<std::uint32_t>(k);
  }
  if (!valid) throw std::invalid_argument(std::string(what) + ": the order must name every index once");
  return map;
}

}  // namespace polydem
