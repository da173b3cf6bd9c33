#pragma once
// Exact contact geometry of a disc with a disc or with a convex polygon. The normal points from
// the first body to the second; `distance` is the gap between the surfaces (negative when they
// overlap); the contact point lies midway between the two surface points along the normal, so
// that both bodies' torques refer to one point and angular momentum balances.
#include "../core/shape_library.hpp"

namespace polydem {

struct ContactGeometry {
  double distance;
  Vec2 normal;
  Vec2 point;
};

ContactGeometry disc_disc(const Vec2& center_a, double radius_a, const Vec2& center_b, double radius_b);

// Disc (centre, radius) against a convex polygon shape at `position`, turned by `angle`.
// Checks every edge: O(corners), the exhaustive reference.
ContactGeometry disc_polygon(const Vec2& center, double radius, const Shape& polygon, const Vec2& position,
                             double angle);

}  // namespace polydem
