#include "spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace polydem {

std::vector<std::uint32_t> spatial_order(const ParticleStore& b) {
  const std::size_t n = b.size();
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i)
    if (b.fixed(i)) order.push_back(i);
  // The particles' extent, and strips one largest particle wide: a strip then holds one file of
  // particles.
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()), hi = -lo;
  double width = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (b.fixed(i)) continue;
    lo = lo.cwiseMin(b.position[i]);
    hi = hi.cwiseMax(b.position[i]);
    width = std::max(width, 2 * b.radius[i]);
  }
  // Strips run along the long side: rows when the extent is wider than tall.
  const int along = hi.x() - lo.x() >= hi.y() - lo.y() ? 0 : 1;
  // A cell count, clamped at 2^32 - 1 (a particle flung a billion diameters away shares the
  // last strip); a position that is not a number takes cell 0. The order is only a speed-up,
  // and the step's own checks report such a particle.
  const auto cell = [&](double offset) {
    const double c = width > 0 ? std::floor(offset / width) : 0.0;
    if (!(c > 0)) return std::uint32_t{0};
    return c >= 4294967295.0 ? std::uint32_t{4294967295u} : static_cast<std::uint32_t>(c);
  };
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> keyed;  // strip, place in it, index
  keyed.reserve(n - order.size());
  for (std::uint32_t i = 0; i < n; ++i)
    if (!b.fixed(i)) {
      const Vec2 at = b.position[i] - lo;
      keyed.emplace_back(cell(at[1 - along]), cell(at[along]), i);
    }
  std::sort(keyed.begin(), keyed.end());  // the index last: a total order
  for (const auto& k : keyed) order.push_back(std::get<2>(k));
  return order;
}

void sort_spatially(World& world) {
  world.reorder_bodies(spatial_order(world.bodies));
  std::vector<std::uint32_t>& uses = world.bodies.shape;
  std::vector<std::uint32_t> order;
  order.reserve(world.shapes.size());
  std::vector<char> listed(world.shapes.size(), 0);
  for (std::uint32_t s : uses)
    if (!listed[s]) listed[s] = 1, order.push_back(s);
  for (std::uint32_t s = 0; s < world.shapes.size(); ++s)
    if (!listed[s]) order.push_back(s);  // shapes no body uses now keep their turn, at the end
  const std::vector<std::uint32_t> map = world.shapes.reorder(order);
  for (std::uint32_t& s : uses) s = map[s];
}

}  // namespace polydem
