#include "contacts_csv.hpp"

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

void ContactsCsv::finish(const World& w) {
  write_file_atomically(w.output_dir + "/" + file_, [&](std::ostream& out) {
    out << "i,j,x,y,nx,ny,fn,ft,fx,fy\n";
    for (const Contact& c : w.contacts.records()) {
      if (!c.touching) continue;
      const Vec2& n = c.normal;
      out << w.bodies.id[c.i] << ',' << w.bodies.id[c.j] << ',' << exact(c.point.x()) << ',' << exact(c.point.y())
          << ',' << exact(n.x()) << ',' << exact(n.y()) << ',' << exact(c.force.dot(n)) << ','
          << exact(c.force.dot(perp(n))) << ',' << exact(c.force.x()) << ',' << exact(c.force.y()) << '\n';
    }
  });
}

}  // namespace polydem
