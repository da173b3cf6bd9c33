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

// Inline: the narrowphase's loop over disc pairs calls it for every candidate, from a plugin,
// and as a library call it was a sizeable part of a disc step (bench/HISTORY.md,
// "engine/geom/disc_contacts.hpp: disc_disc inline").
inline ContactGeometry disc_disc(const Vec2& center_a, double radius_a, const Vec2& center_b, double radius_b) {
  const Vec2 d = center_b - center_a;
  const double r = d.norm();
  // Coincident centres have no direction; any unit normal is as good as another.
  const Vec2 n = r > 0 ? Vec2(d / r) : Vec2(1, 0);
  const double gap = r - radius_a - radius_b;
  return {gap, n, center_a + (radius_a + 0.5 * gap) * n};
}

// Disc (centre, radius) against a convex polygon shape at `position`, turned by `angle`.
// Checks every edge: O(corners), the exhaustive reference.
ContactGeometry disc_polygon(const Vec2& center, double radius, const Shape& polygon, const Vec2& position,
                             double angle);

}  // namespace polydem
