#include "box.hpp"

#include "core/world.hpp"

namespace polydem {
namespace {

void add_slab(World& world, Vec2 lo, Vec2 hi) {
  Vec2 centroid;
  Shape s = make_polygon({lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}, &centroid);
  NewBody body;
  body.shape = world.shapes.add(std::move(s));
  body.position = centroid;
  body.fixed = true;
  world.bodies.add(body, world.shapes, world.time);
}

}  // namespace

bool BoxBoundary::describe(std::vector<WallPlane>& walls, DomainLimits&) const {
  const double t = p_.thickness;
  walls.push_back({"floor", Vec2(p_.xlo, p_.ylo), Vec2(0, 1), p_.xlo - t, p_.xhi + t});
  if (p_.side_walls) {
    walls.push_back({"left", Vec2(p_.xlo, p_.ylo), Vec2(1, 0), p_.ylo, p_.yhi});
    walls.push_back({"right", Vec2(p_.xhi, p_.ylo), Vec2(-1, 0), p_.ylo, p_.yhi});
  }
  return true;
}

void BoxBoundary::create(World& world) {
  const double t = p_.thickness;
  add_slab(world, Vec2(p_.xlo - t, p_.ylo - t), Vec2(p_.xhi + t, p_.ylo));
  if (!p_.side_walls) return;
  add_slab(world, Vec2(p_.xlo - t, p_.ylo), Vec2(p_.xlo, p_.yhi));
  add_slab(world, Vec2(p_.xhi, p_.ylo), Vec2(p_.xhi + t, p_.yhi));
}

}  // namespace polydem
