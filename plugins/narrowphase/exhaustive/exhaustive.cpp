#include "exhaustive.hpp"

#include "core/world.hpp"
#include "geom/disc_contacts.hpp"
#include "sched/task_system.hpp"

namespace polydem {
namespace {

ContactGeometry geometry(const World& w, std::uint32_t i, std::uint32_t j) {
  const ParticleStore& b = w.bodies;
  const Shape& si = w.shapes[b.shape[i]];
  const Shape& sj = w.shapes[b.shape[j]];
  if (si.kind == ShapeKind::Disc && sj.kind == ShapeKind::Disc)
    return disc_disc(b.position[i], si.radius, b.position[j], sj.radius);
  if (si.kind == ShapeKind::Disc)
    return disc_polygon(b.position[i], si.radius, sj, b.position[j], b.angle[j]);
  if (sj.kind == ShapeKind::Disc) {
    ContactGeometry g = disc_polygon(b.position[j], sj.radius, si, b.position[i], b.angle[i]);
    g.normal = -g.normal;  // from i to j
    return g;
  }
  throw std::runtime_error("polygon-polygon contacts are not supported by this narrowphase yet");
}

}  // namespace

void ExhaustiveNarrowphase::detect(World& world, TaskSystem& tasks) {
  std::vector<Contact>& records = world.contacts.records();
  tasks.parallel_for(records.size(), 256, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t k = begin; k < end; ++k) {
      Contact& c = records[k];
      const ContactGeometry g = geometry(world, c.i, c.j);
      c.distance = g.distance;
      c.normal = g.normal;
      c.point = g.point;
      c.touching = g.distance < 0;
    }
  });
}

}  // namespace polydem
