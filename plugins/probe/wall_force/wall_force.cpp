#include "wall_force.hpp"

#include <sstream>

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

void WallForceProbe::observe(const World& w) {
  if (!observes_at(w.step)) return;
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.fixed(i)) continue;
    std::ostringstream row;
    row << w.step << ',' << exact(w.time) << ',' << b.id[i] << ',' << exact(b.force[i].x()) << ','
        << exact(b.force[i].y()) << ',' << exact(b.torque[i]);
    write_row(w, row.str());
  }
}

}  // namespace polydem
