#pragma once
// narrowphase exhaustive: the contact geometry of every candidate pair by checking every
// feature: separating axes over all edge normals, then every corner against every edge. The
// obviously correct reference for closest_feature.
#include "core/stages.hpp"

namespace polydem {

class ExhaustiveNarrowphase final : public Narrowphase {
 public:
  void detect_range(World& world, std::size_t begin, std::size_t end) override;
};

}  // namespace polydem
