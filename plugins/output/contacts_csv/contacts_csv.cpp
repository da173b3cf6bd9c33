#include "contacts_csv.hpp"

#include <algorithm>
#include <tuple>

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

void ContactsCsv::finish(const World& w) {
  // Rows in id order, each pair with the lower id as i, whatever order the store keeps (`sort
  // every`): (i, j, record, whether the record sees it from j).
  const ParticleStore& b = w.bodies;
  std::vector<std::tuple<std::int64_t, std::int64_t, std::size_t, bool>> rows;
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts.records()[k];
    if (!c.touching) continue;
    const bool turned = b.id[c.i] > b.id[c.j];
    rows.emplace_back(turned ? b.id[c.j] : b.id[c.i], turned ? b.id[c.i] : b.id[c.j], k, turned);
  }
  std::sort(rows.begin(), rows.end());
  write_file_atomically(w.output_dir + "/" + file_, [&](std::ostream& out) {
    out << "i,j,x,y,nx,ny,fn,ft,fx,fy\n";
    for (const auto& [i, j, k, turned] : rows) {
      const Contact& c = w.contacts.records()[k];
      // The normal from i to j and the force on j: both turn round with the pair; fn and ft not.
      const Vec2 n = turned ? Vec2(-c.normal) : c.normal;
      const Vec2 f = turned ? Vec2(-w.contacts.loads()[k].force) : w.contacts.loads()[k].force;
      out << i << ',' << j << ',' << exact(c.point.x()) << ',' << exact(c.point.y()) << ',' << exact(n.x()) << ','
          << exact(n.y()) << ',' << exact(f.dot(n)) << ',' << exact(f.dot(perp(n))) << ',' << exact(f.x()) << ','
          << exact(f.y()) << '\n';
    }
  });
}

}  // namespace polydem
