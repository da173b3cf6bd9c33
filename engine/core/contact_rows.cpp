#include "contact_rows.hpp"

#include <algorithm>
#include <tuple>

namespace polydem {

std::vector<ContactRow> touching_contacts_by_id(const World& w) {
  // (i, j, record, whether the record sees the pair from j), sorted: rows in id order.
  const ParticleStore& b = w.bodies;
  std::vector<std::tuple<std::int64_t, std::int64_t, std::size_t, bool>> order;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts.records()[k];
    if (!c.touching) continue;
    const bool turned = b.id[c.i] > b.id[c.j];
    order.emplace_back(turned ? b.id[c.j] : b.id[c.i], turned ? b.id[c.i] : b.id[c.j], k, turned);
  }
  std::sort(order.begin(), order.end());
  std::vector<ContactRow> rows;
  rows.reserve(order.size());
  for (const auto& [i, j, k, turned] : order) {
    const Contact& c = w.contacts.records()[k];
    // The normal from i to j and the force on j both turn round with the pair; fn and ft not.
    const Vec2 n = turned ? Vec2(-c.normal) : c.normal;
    const Vec2 f = turned ? Vec2(-w.contacts.loads()[k].force) : w.contacts.loads()[k].force;
    rows.push_back({i, j, c.point, n, f, f.dot(n), f.dot(perp(n))});
  }
  return rows;
}

}  // namespace polydem
