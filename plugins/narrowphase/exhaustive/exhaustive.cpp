#include "exhaustive.hpp"

#include "narrowphase/common/contact_detection.hpp"

namespace polydem {

void ExhaustiveNarrowphase::detect(World& world, TaskSystem& tasks) {
  detect_contacts(world, tasks, [](const PolygonView& a, const PolygonView& b, const Contact&) {
    return exhaustive_distance(a, b);
  });
}

}  // namespace polydem
