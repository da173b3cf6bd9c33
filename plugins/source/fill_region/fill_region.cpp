#include "fill_region.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/world.hpp"
#include "geom/disc_contacts.hpp"

namespace polydem {
namespace {

// Whether a disc at `c` with radius `r` would overlap any body already in the world.
bool overlaps_any(const World& w, const Vec2& c, double r) {
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if ((b.position[i] - c).norm() > r + b.radius[i]) continue;
    const Shape& s = w.shapes[b.shape[i]];
    const double gap = s.kind == ShapeKind::Disc ? disc_disc(c, r, b.position[i], s.radius).distance
                                                 : disc_polygon(c, r, s, b.position[i], b.angle[i]).distance;
    if (gap < 0) return true;
  }
  return false;
}

}  // namespace

std::vector<double> FillRegion::draw_radii(Rng& rng) const {
  std::vector<double> cumulative;
  double total = 0;
  for (double f : p_.fractions) cumulative.push_back(total += f);
  std::vector<double> radii;
  for (long long k = 0; k < p_.count; ++k) radii.push_back(p_.radii[rng.pick(cumulative)]);
  return radii;
}

void FillRegion::insert(World& world) {
  if (done_) return;
  done_ = true;
  Rng rng(p_.seed);
  const std::vector<double> radii = draw_radii(rng);
  const double r_max = *std::max_element(p_.radii.begin(), p_.radii.end());
  long long placed = 0;
  auto add = [&](const Vec2& c, double r) {
    NewBody body;
    body.shape = world.shapes.add(make_shape(p_.shape, r, rng));
    body.position = c;
    body.angle = p_.shape.kind == ShapeRecipe::Disc ? 0.0 : rng.uniform(0, 2 * M_PI);
    body.velocity = p_.velocity;
    body.density = p_.density;
    world.bodies.add(body, world.shapes, world.time);
    ++placed;
  };
  if (p_.lattice) {
    // Square lattice of pitch 2.1 r_max from the lower left corner, row by row.
    const double pitch = 2.1 * r_max;
    for (double y = p_.lo.y() + r_max; y <= p_.hi.y() - r_max && placed < p_.count; y += pitch)
      for (double x = p_.lo.x() + r_max; x <= p_.hi.x() - r_max && placed < p_.count; x += pitch) {
        const double r = radii[placed];
        if (!overlaps_any(world, Vec2(x, y), r)) add(Vec2(x, y), r);
      }
  } else {
    constexpr int kTries = 2000;
    for (long long k = 0; k < p_.count; ++k) {
      const double r = radii[k];
      bool ok = false;
      for (int t = 0; t < kTries && !ok; ++t) {
        const Vec2 c(rng.uniform(p_.lo.x() + r, p_.hi.x() - r), rng.uniform(p_.lo.y() + r, p_.hi.y() - r));
        if (!overlaps_any(world, c, r)) {
          add(c, r);
          ok = true;
        }
      }
      if (!ok) break;
    }
  }
  if (placed < p_.count)
    throw std::runtime_error("placed only " + std::to_string(placed) + " of " + std::to_string(p_.count) +
                             " particles in the region without overlap; enlarge the region, lower 'count'" +
                             (p_.lattice ? "" : " or try 'pattern lattice'"));
}

}  // namespace polydem
