#pragma once
// Whether a new particle fits: its bounding circle against every body already in the world
// (discs exactly, polygons and walls through their exact distance to the circle). Conservative
// for polygons, which are never placed overlapping anything.
#include "core/world.hpp"

namespace polydem {

// Checks the bodies with store index below `checked` (all of them by default).
bool circle_is_free(const World& world, const Vec2& centre, double radius, std::size_t checked = ~std::size_t{0});
// Whether the circle overlaps a fixed body (a wall, a floor): a place no particle will ever leave.
bool circle_hits_a_wall(const World& world, const Vec2& centre, double radius);

}  // namespace polydem
