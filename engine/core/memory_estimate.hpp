#pragma once
// What a particle costs in memory, to refuse a case that cannot fit before any work starts
// (rather than to be killed by the kernel an hour into a pour). The figure is a little above
// what a roundish heptagon measured at 16 000 and 64 000 particles when it was set (`polydem
// bench`'s peak_bytes_per_particle; bench/HISTORY.md, "engine/core/memory_estimate.hpp: 2400
// bytes a particle"): the store's arrays with Gear's derivatives, a shape of
// its own, its corners in its own frame and posed, about two contacts and the broadphase's
// entries. Discs take less, polygons of more corners more. Measured figures are in
// bench/README.md.
#include <unistd.h>

#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace polydem {

inline constexpr double kBytesPerParticleEstimate = 2400;

// Physical memory of the machine, bytes (0 if unknown: then nothing is refused).
inline double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// Refuses a grid whose size follows from a parameter (a bin, a cell) when it would need more
// than half this machine's memory: a typo such as 1e-9 for 1e-3 then gets a message with the
// sizes and the remedy, not std::bad_alloc or the kernel's OOM killer. `what` says what the grid
// is ("1.2e+09 bins of 1e-09 m"); `bytes` may be inf or nan (a parameter of 0 or 1e-300).
inline void refuse_oversized_grid(const std::string& what, double bytes, const std::string& remedy) {
  const double have = physical_memory_bytes();
  if (bytes <= 0.5 * have || (have <= 0 && bytes < 1e12)) return;
  std::ostringstream m;
  m.precision(3);
  m << what << " need about " << bytes / (1 << 30) << " GiB; this machine has " << have / (1 << 30) << " GiB: "
    << remedy;
  throw std::runtime_error(m.str());
}

}  // namespace polydem
