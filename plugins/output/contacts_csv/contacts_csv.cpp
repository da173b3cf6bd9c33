#include "contacts_csv.hpp"

#include "core/contact_rows.hpp"
#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

void ContactsCsvOutput::finish(const World& w) {
  const std::vector<ContactRow> rows = touching_contacts_by_id(w);
  write_file_atomically(w.output_dir + "/" + file_, [&](std::ostream& out) {
    out << "i,j,x,y,nx,ny,fn,ft,fx,fy\n";
    for (const ContactRow& r : rows)
      out << r.i << ',' << r.j << ',' << exact(r.point.x()) << ',' << exact(r.point.y()) << ',' << exact(r.normal.x())
          << ',' << exact(r.normal.y()) << ',' << exact(r.fn) << ',' << exact(r.ft) << ',' << exact(r.force.x()) << ','
          << exact(r.force.y()) << '\n';
  });
}

}  // namespace polydem
