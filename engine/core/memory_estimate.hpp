#pragma once
// What a particle costs in memory, to refuse a case that cannot fit before any work starts
// (rather than to be killed by the kernel an hour into a pour). The figure is an upper bound
// for polygons: the store's arrays with Gear's derivatives, a roundish shape of its own, posed
// corners, about two contacts and the broadphase's entries. Measured peak resident memory per
// particle is in README.md (Benchmarks).
#include <cstddef>
#include <unistd.h>

namespace polydem {

inline constexpr double kBytesPerParticleEstimate = 2048;

// Physical memory of the machine, bytes (0 if unknown: then nothing is refused).
inline double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

}  // namespace polydem
