#pragma once
// narrowphase exhaustive: the contact geometry of every candidate pair by checking every
// feature (each polygon edge against the disc): the obviously correct reference.
#include "core/stages.hpp"

namespace polydem {

class ExhaustiveNarrowphase final : public Narrowphase {
 public:
  void detect(World& world, TaskSystem& tasks) override;
};

}  // namespace polydem
