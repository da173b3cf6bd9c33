#pragma once
// source fill_region: places `count` particles (discs or polygons) in a rectangle once, when its
// line is executed: at random without overlap (with the walls and with each other; polygons are
// kept apart by their bounding circles), or on a lattice: square (pitch 2.1 r_max) or hexagonal
// (pitch 2 r_max, the densest: bounding circles of the largest size touch), polygons at random
// angles. Lattice sites cannot overlap each other, so only what existed before is checked:
// O(count x bodies before), fast enough for the 64k-particle benchmarks.
// Sizes are drawn from a list of radii with number fractions; everything is seeded.
#include "core/stages.hpp"
#include "core/types.hpp"
#include "source/common/shape_recipe.hpp"

namespace polydem {

struct FillRegionParameters {
  Vec2 lo{0, 0}, hi{1, 1};
  long long count = 1;
  ParticleMix mix;
  enum class Pattern { Random, Square, Hexagonal } pattern = Pattern::Random;
  Vec2 velocity{0, 0};
};

class FillRegionSource final : public Source {
 public:
  explicit FillRegionSource(const FillRegionParameters& p) : p_(p) {}
  void insert(World& world) override;
  long long expected_particles() const override { return p_.count; }
  bool makes_polygons() const override { return p_.mix.shape.kind != ShapeRecipe::Disc; }
  // Whether it has placed its particles: a resumed run must not place them again.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  FillRegionParameters p_;
  bool done_ = false;
};

}  // namespace polydem
