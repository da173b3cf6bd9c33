#pragma once
// source fill_region: places `count` particles (discs or polygons) in a rectangle once, when its
// line is executed: on a square lattice, or at random without overlap (with the walls and with
// each other; polygons are kept apart by their bounding circles), polygons at random angles.
// Sizes are drawn from a list of radii with number fractions; everything is seeded.
#include "core/stages.hpp"
#include "core/types.hpp"
#include "source/common/shape_recipe.hpp"

namespace polydem {

struct FillRegionParameters {
  Vec2 lo{0, 0}, hi{1, 1};
  long long count = 1;
  ParticleMix mix;
  bool lattice = false;
  Vec2 velocity{0, 0};
};

class FillRegion final : public Source {
 public:
  explicit FillRegion(const FillRegionParameters& p) : p_(p) {}
  void insert(World& world) override;

 private:
  FillRegionParameters p_;
  bool done_ = false;
};

}  // namespace polydem
