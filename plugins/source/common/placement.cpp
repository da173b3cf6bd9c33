#include "placement.hpp"

#include <algorithm>

#include "geom/disc_contacts.hpp"

namespace polydem {
namespace {

// Whether body i keeps a new circle from being placed at c.
bool blocks(const World& w, std::size_t i, const Vec2& c, double r) {
  const ParticleStore& b = w.bodies;
  if ((b.position[i] - c).squaredNorm() > (r + b.radius[i]) * (r + b.radius[i])) return false;
  const Shape& s = w.shapes[b.shape[i]];
  // Another polygon particle is kept apart by its own bounding circle too.
  const double gap = s.kind == ShapeKind::Disc || !b.fixed(i) ? disc_disc(c, r, b.position[i], s.radius).distance
                                                                : disc_polygon(c, r, s, b.position[i], b.angle[i]).distance;
  return gap < 0;
}

}  // namespace

bool circle_is_free(const World& w, const Vec2& c, double r, std::size_t checked) {
  for (std::size_t i = 0; i < std::min(checked, w.bodies.size()); ++i)
    if (blocks(w, i, c, r)) return false;
  return true;
}

bool circle_hits_a_wall(const World& w, const Vec2& c, double r) {
  for (std::size_t i = 0; i < w.bodies.size(); ++i)
    if (w.bodies.fixed(i) && blocks(w, i, c, r)) return true;
  return false;
}

}  // namespace polydem
