#include "contacts_csv.hpp"

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

void ContactsCsv::finish(const World& w) {
  write_file_atomically(w.output_dir + "/" + file_, [&](std::ostream& out) {
    out << "i,j,x,y,nx,ny,fn,ft,fx,fy\n";
    for (std::size_t k = 0; k < w.contacts.size(); ++k) {
      const Contact& c = w.contacts.records()[k];
      if (!c.touching) continue;
      const Vec2& n = c.normal;
      const Vec2& f = w.contacts.loads()[k].force;
      out << w.bodies.id[c.i] << ',' << w.bodies.id[c.j] << ',' << exact(c.point.x()) << ',' << exact(c.point.y())
          << ',' << exact(n.x()) << ',' << exact(n.y()) << ',' << exact(f.dot(n)) << ',' << exact(f.dot(perp(n)))
          << ',' << exact(f.x()) << ',' << exact(f.y()) << '\n';
    }
  });
}

}  // namespace polydem
