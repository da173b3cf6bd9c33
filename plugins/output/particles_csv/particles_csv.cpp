#include "particles_csv.hpp"

#include <cmath>
#include <cstdio>

#include "core/world.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_tables.hpp"

namespace polydem {

void ParticlesCsvOutput::observe(const World& w) {
  if (observes_at(w.step)) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "_%09lld", static_cast<long long>(w.step));
    write(w, suffix);
  }
}

void ParticlesCsvOutput::finish(const World& w) { write(w, ""); }

void ParticlesCsvOutput::write(const World& w, const std::string& suffix) const {
  const ParticleStore& b = w.bodies;
  const std::vector<std::size_t> order = mobile_in_id_order(b);
  write_file_atomically(w.output_dir + "/" + prefix_ + suffix + ".csv", [&](std::ostream& out) {
    out << "id,x,y,angle,vx,vy,omega,area,radius,corners,pour_time,size_class\n";
    for (std::size_t i : order) {
      const Shape& s = w.shapes[b.shape[i]];
      out << b.id[i] << ',' << exact(b.position[i].x()) << ',' << exact(b.position[i].y()) << ',' << exact(b.angle[i])
          << ',' << exact(b.velocity[i].x()) << ',' << exact(b.velocity[i].y()) << ',' << exact(b.omega[i]) << ','
          << exact(s.area) << ',' << exact(s.radius) << ',' << s.vertices.size() << ',' << exact(b.pour_time[i]) << ','
          << static_cast<int>(b.size_class[i]) << '\n';
    }
  });
  write_file_atomically(w.output_dir + "/outlines" + suffix + ".csv",
                        [&](std::ostream& out) { write_outlines_csv(out, w, order); });
}

}  // namespace polydem
