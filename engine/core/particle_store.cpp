#include "particle_store.hpp"

#include <limits>
#include <type_traits>

#include "permutation.hpp"
#include "shape_library.hpp"

namespace polydem {

std::size_t ParticleStore::add(const NewBody& b, const ShapeLibrary& shapes, double time_now) {
  const Shape& s = shapes[b.shape];
  const double inf = std::numeric_limits<double>::infinity();
  position.push_back(b.position);
  velocity.push_back(b.fixed ? Vec2(0, 0) : b.velocity);
  force.push_back(Vec2(0, 0));
  angle.push_back(b.angle);
  omega.push_back(b.fixed ? 0.0 : b.omega);
  torque.push_back(0);
  const double m = b.density * s.area;
  const double inertia_value = b.density * s.second_moment;
  mass.push_back(b.fixed ? inf : m);
  inertia.push_back(b.fixed ? inf : inertia_value);
  inv_mass.push_back(b.fixed ? 0.0 : 1.0 / m);
  inv_inertia.push_back(b.fixed ? 0.0 : 1.0 / inertia_value);
  radius.push_back(s.radius);
  shape.push_back(b.shape);
  flags.push_back(b.fixed ? kFixed : 0);
  position_derivatives.push_back({Vec2(0, 0), Vec2(0, 0), Vec2(0, 0), Vec2(0, 0)});
  angle_derivatives.push_back({0, 0, 0, 0});
  id.push_back(b.fixed ? next_fixed_id_-- : next_mobile_id_++);
  if (!b.fixed) ++mobile_count_;
  pour_time.push_back(time_now);
  size_class.push_back(b.size_class);
  ++layout_version_;
  return position.size() - 1;
}

namespace {

template <class T>
void compact(std::vector<T>& v, const std::vector<char>& doomed) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!doomed[i]) v[out++] = v[i];
  v.resize(out);
}

}  // namespace

std::vector<std::uint32_t> ParticleStore::remove(const std::vector<char>& doomed) {
  std::vector<std::uint32_t> map(size(), kRemoved);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < size(); ++i)
    if (!doomed[i]) map[i] = next++;
  for (std::size_t i = 0; i < size(); ++i)
    if (doomed[i] && !fixed(i)) --mobile_count_;
  for_each_array([&](auto& v) { compact(v, doomed); });
  ++layout_version_;
  ++renumber_version_;
  last_renumbering_ = map;
  return map;
}

std::vector<std::uint32_t> ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  const std::vector<std::uint32_t> map = inverse_permutation(order, size(), "ParticleStore::permute");
  for_each_array([&](auto& v) {
    std::remove_reference_t<decltype(v)> moved;
    moved.reserve(v.size());
    for (std::uint32_t old : order) moved.push_back(v[old]);
    v.swap(moved);
  });
  ++layout_version_;
  ++renumber_version_;
  last_renumbering_ = map;
  return map;
}

}  // namespace polydem
