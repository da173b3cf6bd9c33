#include "fill_region.hpp"

#include <cmath>
#include <stdexcept>

#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "source/common/placement.hpp"

namespace polydem {

void FillRegionSource::save_state(StateWriter& out) const { out.put(done_); }

void FillRegionSource::load_state(StateReader& in, const World&) { in.get(done_); }

void FillRegionSource::insert(World& world) {
  if (done_) return;
  done_ = true;
  Rng rng(p_.mix.seed);
  std::vector<std::size_t> classes;
  for (long long k = 0; k < p_.count; ++k) classes.push_back(p_.mix.draw_class(rng));
  const double r_max = p_.mix.largest_radius();
  long long placed = 0;
  auto add = [&](const Vec2& c, std::size_t size_class) {
    const double r = p_.mix.radii[size_class];
    NewBody body;
    body.size_class = static_cast<std::uint8_t>(size_class);
    body.shape = world.shapes.add(make_shape(p_.mix.shape, r, rng));
    body.position = c;
    body.angle = p_.mix.shape.kind == ShapeRecipe::Disc ? 0.0 : rng.uniform(0, 2 * M_PI);
    body.velocity = p_.velocity;
    body.density = p_.mix.density;
    world.bodies.add(body, world.shapes, world.time);
    ++placed;
  };
  if (p_.pattern != FillRegionParameters::Pattern::Random) {
    // Row by row from the lower left corner; hexagonal rows are shifted by half a pitch. The
    // hexagonal pitch keeps a relative 1e-9 apart, so that rounding never makes neighbours overlap.
    const bool hexagonal = p_.pattern == FillRegionParameters::Pattern::Hexagonal;
    const double pitch = (hexagonal ? 2.0 * (1 + 1e-9) : 2.1) * r_max;
    const double row_pitch = hexagonal ? pitch * std::sqrt(3.0) / 2 : pitch;
    const std::size_t before = world.bodies.size();
    for (long row = 0; placed < p_.count; ++row) {
      const double y = p_.lo.y() + r_max + static_cast<double>(row) * row_pitch;
      if (y > p_.hi.y() - r_max) break;
      const double shift = hexagonal && row % 2 ? 0.5 * pitch : 0.0;
      for (long column = 0; placed < p_.count; ++column) {
        const double x = p_.lo.x() + r_max + shift + static_cast<double>(column) * pitch;
        if (x > p_.hi.x() - r_max) break;
        if (circle_is_free(world, Vec2(x, y), p_.mix.radii[classes[placed]], before)) add(Vec2(x, y), classes[placed]);
      }
    }
  } else {
    constexpr int kTries = 2000;
    for (long long k = 0; k < p_.count; ++k) {
      const double r = p_.mix.radii[classes[k]];
      bool ok = false;
      for (int t = 0; t < kTries && !ok; ++t) {
        const Vec2 c(rng.uniform(p_.lo.x() + r, p_.hi.x() - r), rng.uniform(p_.lo.y() + r, p_.hi.y() - r));
        if (circle_is_free(world, c, r)) {
          add(c, classes[k]);
          ok = true;
        }
      }
      if (!ok) break;
    }
  }
  if (placed < p_.count)
    throw std::runtime_error("placed only " + std::to_string(placed) + " of " + std::to_string(p_.count) +
                             " particles in the region without overlap; enlarge the region, lower 'count'" +
                             (p_.pattern == FillRegionParameters::Pattern::Random ? " or try 'pattern hexagonal'" : ""));
}

}  // namespace polydem
