#pragma once
// Convex polygon outlines for sources and tests: regular n-gons, and the paper's "roundish"
// polygons, n corners at random angles on a circle or an ellipse. Points on a strictly convex
// curve taken in angular order always make a convex polygon; each corner's angle stays inside
// its own sector of 2 pi / n, so the order holds and no edge degenerates.
#include <vector>

#include "../core/rng.hpp"
#include "../core/types.hpp"

namespace polydem {

// Corners on the circle of `radius`, the first at angle `phase`.
std::vector<Vec2> regular_polygon_corners(int corners, double radius, double phase = 0);

// Corners on the ellipse with semi-axes radius and aspect * radius, turned by a random angle;
// `jitter` in [0, 1) is how far each corner may wander within its sector (0: regular).
std::vector<Vec2> roundish_polygon_corners(int corners, double radius, double aspect, double jitter, Rng& rng);

}  // namespace polydem
