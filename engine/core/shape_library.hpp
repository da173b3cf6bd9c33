#pragma once
// Shapes in their body frame, shared by all particles of the same shape: 4500 particles of two
// size classes store two shapes. A particle refers to its shape by index.
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "types.hpp"

namespace polydem {

enum class ShapeKind : std::uint8_t { Disc = 0, Polygon = 1 };
inline constexpr int kShapeKinds = 2;

struct Shape {
  ShapeKind kind = ShapeKind::Disc;
  double radius = 0;         // disc radius, or a polygon's bounding radius about its centroid
  double area = 0;           // m^2
  double second_moment = 0;  // polar second moment of area about the centroid, m^4
  // Polygons only: counter-clockwise corners with the centroid at the origin, and the unit
  // outward normal of edge k (from corner k to corner k+1).
  std::vector<Vec2> vertices;
  std::vector<Vec2> edge_normals;
};

struct ShapeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kMaxPolygonCorners = 64;

Shape make_disc(double radius);

// Builds a convex polygon from corners in any frame and either orientation. The corners are
// shifted so the centroid is at the origin; `centroid_out`, when given, receives the centroid
// in the input frame, so a caller can place the body where the corners were.
// Throws ShapeError for fewer than 3 or more than 64 corners, a non-convex or degenerate outline.
Shape make_polygon(std::vector<Vec2> corners, Vec2* centroid_out = nullptr);

class ShapeLibrary {
 public:
  // Returns the index of an identical shape if one exists, so equal particles share one entry.
  // Found through a hash of the size and corner count, so adding N distinct shapes (roundish
  // polygons are each their own) stays O(N).
  std::uint32_t add(Shape shape);
  // Puts the shapes in a new order (new shape k is old shape order[k], every index once), each
  // moved, not copied: their corners stay where they are on the heap. Copying them afresh, so
  // that the corners too lay in that order, held every shape twice at the peak and gained
  // nothing, since the poses read each polygon's corners from their own array in store order
  // (posed_corners.hpp; bench/HISTORY.md, "engine/core/shape_library.hpp: shapes moved, not
  // copied, by reorder"). Returns the old
  // index -> new index map; whoever holds indices must renumber them.
  std::vector<std::uint32_t> reorder(const std::vector<std::uint32_t>& order);
  const Shape& operator[](std::uint32_t index) const { return shapes_[index]; }
  std::size_t size() const { return shapes_.size(); }

 private:
  // What add() looks a shape up by: its size, corner count and kind.
  static std::uint64_t key_of(const Shape& shape);

  std::vector<Shape> shapes_;
  std::unordered_multimap<std::uint64_t, std::uint32_t> index_;
};

}  // namespace polydem
