#include "rain.hpp"

#include <algorithm>
#include <cmath>

#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "source/common/placement.hpp"

namespace polydem {

void RainSource::save_state(StateWriter& out) const {
  out.put(rng_.state());
  out.put(inserted_);
}

void RainSource::load_state(StateReader& in, const World&) {
  rng_.set_state(in.get_string());
  in.get(inserted_);
}

void RainSource::insert(World& world) {
  constexpr int kTries = 20;
  const double r_max = p_.mix.largest_radius();
  while (inserted_ < p_.count) {
    const long long layer = inserted_ / p_.per_layer;
    if (world.time < p_.start + static_cast<double>(layer) * p_.period) return;
    const std::size_t size_class = p_.mix.draw_class(rng_);
    const double r = p_.mix.radii[size_class];
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      double lo = p_.xlo, hi = p_.xhi;
    if (p_.triangle) {
      const long long layers = (p_.count + p_.per_layer - 1) / p_.per_layer;
      const double half = std::max(0.5 * (p_.xhi - p_.xlo) * std::sqrt(1 - static_cast<double>(layer) / layers), r);
      const double centre = 0.5 * (p_.xlo + p_.xhi);
      lo = centre - half;
      hi = centre + half;
    }
    const Vec2 at(rng_.uniform(lo + r, hi - r), p_.y + rng_.uniform(-r_max, r_max));
      if (!circle_is_free(world, at, r)) continue;
      NewBody body;
      body.shape = world.shapes.add(make_shape(p_.mix.shape, r, rng_));
      body.position = at;
      body.angle = p_.mix.shape.kind == ShapeRecipe::Disc ? 0.0 : rng_.uniform(0, 2 * M_PI);
      body.velocity = Vec2(0, p_.vy);
      body.density = p_.mix.density;
      body.size_class = static_cast<std::uint8_t>(size_class);
      world.bodies.add(body, world.shapes, world.time);
      placed = true;
    }
    if (!placed) return;  // this layer's band is crowded: the rest follows next step
    ++inserted_;
  }
}

}  // namespace polydem
