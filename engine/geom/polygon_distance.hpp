#pragma once
// Distance and closest features of two convex polygons given by their world-frame corners
// (counter-clockwise). Two implementations that must agree:
//
//  closest_feature_distance: walks from the last step's closest corners (the warm start) with
//    a 2D GJK on the corner indices, whose support search is a hill climb from the previous
//    corner: a few steps per pair for small motions, independent of the corner count.
//  exhaustive_distance: separating-axis test over every edge normal for the verdict, then every
//    corner against every edge for the distance: O(n m), the reference.
//
// Both finish with the same corner-edge kernel on the closest features, so for separated pairs
// they return the same distance to the last bit whenever they find the same features.
// Touching (distance exactly 0) is not overlapping.
#include "../core/types.hpp"

namespace polydem {

struct PolygonView {
  const Vec2* corners;
  int count;
};

struct PolygonDistance {
  bool overlap = false;
  double distance = 0;       // >= 0; 0 when overlapping
  Vec2 point_a{0, 0};        // closest points (separated pairs)
  Vec2 point_b{0, 0};
  int feature_a = 0;         // corner of a nearest b, corner of b nearest a: the warm start
  int feature_b = 0;
};

// `hint_a`, `hint_b`: the features of the last step, or -1 for a new pair.
PolygonDistance closest_feature_distance(const PolygonView& a, const PolygonView& b, int hint_a, int hint_b);
PolygonDistance exhaustive_distance(const PolygonView& a, const PolygonView& b);

// Whether the interiors intersect, by separating axes (touching is not overlapping).
bool polygons_overlap(const PolygonView& a, const PolygonView& b);

}  // namespace polydem
