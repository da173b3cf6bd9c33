#include "exhaustive.hpp"

#include "narrowphase/common/contact_detection.hpp"

namespace polydem {

void ExhaustiveNarrowphase::detect_range(World& world, std::size_t begin, std::size_t end) {
  detect_contacts(world, begin, end, [](const PolygonView& a, const PolygonView& b, const Contact&) {
    return exhaustive_distance(a, b);
  });
}

}  // namespace polydem
