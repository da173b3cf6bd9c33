#pragma once
// A cache-friendly order of the bodies: fixed bodies first, in the order they have, then the
// mobile ones strip by strip. The strips are one particle wide and run along the long side of
// the particles' extent (rows in a heap or a wide packing), so a particle's neighbours are the
// ones just before and after it in the store and those about one row's length away: every
// kernel walks the store in a few steady streams that the caches hold and the prefetchers
// follow. A Z-order curve (it keeps neighbours as close on average, but jumps at its quadrant
// boundaries) and columns both ran slower than rows (bench/HISTORY.md,
// "engine/core/spatial_order.hpp: strips along the long side"). Walls first keep their
// contacts' records at the front of the table, where the
// one-pass step wants them (see ordered_pass.hpp). Ties keep the bodies' present order: the
// order is a function of positions and present order alone, the same for any thread count.
#include <cstdint>
#include <vector>

#include "particle_store.hpp"
#include "world.hpp"

namespace polydem {

// new body k is old body result[k]
std::vector<std::uint32_t> spatial_order(const ParticleStore& bodies);

// Puts the world's bodies in spatial_order, and its shapes in the order the bodies first use
// them: a polygon's corners are read beside its body, and a pour from a file or a source that
// gives each particle its own shape (roundish polygons) stores them in arrival order.
void sort_spatially(World& world);

}  // namespace polydem
