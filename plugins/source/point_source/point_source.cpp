#include "point_source.hpp"

#include <cmath>

#include "core/world.hpp"
#include "source/common/placement.hpp"

namespace polydem {

PointSource::PointSource(const PointSourceParameters& p) : p_(p), rng_(p.mix.seed) {}

void PointSource::insert(World& world) {
  // At most a few tries a step: a blocked spot is retried on the next step, not hunted for.
  constexpr int kTries = 8;
  while (inserted_ < p_.count) {
    const double due = p_.start + static_cast<double>(inserted_) / p_.rate;
    if (world.time < due) return;
    if (!drawn_) {
      class_ = p_.mix.draw_class(rng_);
      radius_ = p_.mix.radii[class_];
      shape_ = make_shape(p_.mix.shape, radius_, rng_);
      drawn_ = true;
    }
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      const Vec2 at = p_.spot + Vec2(rng_.uniform(-p_.spread, p_.spread), rng_.uniform(-p_.spread, p_.spread));
      if (!circle_is_free(world, at, radius_)) continue;
      NewBody body;
      body.shape = world.shapes.add(shape_);
      body.position = at;
      body.angle = p_.mix.shape.kind == ShapeRecipe::Disc ? 0.0 : rng_.uniform(0, 2 * M_PI);
      body.velocity = p_.velocity;
      body.density = p_.mix.density;
      body.size_class = static_cast<std::uint8_t>(class_);
      world.bodies.add(body, world.shapes, world.time);
      placed = true;
    }
    if (!placed) return;  // the spot is busy: try again next step
    worst_delay_ = std::max(worst_delay_, world.time - due);
    drawn_ = false;
    ++inserted_;
  }
}

}  // namespace polydem
