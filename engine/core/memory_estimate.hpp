#pragma once
// What a particle costs in memory, to refuse a case that cannot fit before any work starts
// (rather than to be killed by the kernel an hour into a pour). The figure is a little above
// what a roundish heptagon measured at 16 000 and 64 000 (2.32 kB, `polydem bench`'s
// peak_bytes_per_particle, 2026-12-18): the store's arrays with Gear's derivatives, a shape of
// its own, its corners in its own frame and posed, about two contacts and the broadphase's
// entries. Discs take less, polygons of more corners more. Measured figures are in README.md
// (Benchmarks).
#include <cstddef>
#include <unistd.h>

namespace polydem {

inline constexpr double kBytesPerParticleEstimate = 2400;

// Physical memory of the machine, bytes (0 if unknown: then nothing is refused).
inline double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

}  // namespace polydem
