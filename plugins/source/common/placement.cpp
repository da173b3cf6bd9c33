#include "placement.hpp"

#include <algorithm>

#include "geom/disc_contacts.hpp"

namespace polydem {

bool circle_is_free(const World& w, const Vec2& c, double r, std::size_t checked) {
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < std::min(checked, b.size()); ++i) {
    if ((b.position[i] - c).squaredNorm() > (r + b.radius[i]) * (r + b.radius[i])) continue;
    const Shape& s = w.shapes[b.shape[i]];
    // Another polygon particle is kept apart by its own bounding circle too.
    const double gap = s.kind == ShapeKind::Disc || !b.fixed(i)
                           ? disc_disc(c, r, b.position[i], s.radius).distance
                           : disc_polygon(c, r, s, b.position[i], b.angle[i]).distance;
    if (gap < 0) return false;
  }
  return true;
}

}  // namespace polydem
