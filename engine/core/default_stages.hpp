#pragma once
// The engine's defaults for the stages a case does not name: the simple, obviously correct set.
// The simulation builds them; the case reader checks the case against them.
#include <utility>

#include "stages.hpp"

namespace polydem {

inline constexpr std::pair<StageKind, const char*> kDefaultStages[] = {
    {StageKind::Broadphase, "brute_force"},
    {StageKind::Narrowphase, "exhaustive"},
    {StageKind::Force, "hooke"},
    {StageKind::Integrator, "velocity_verlet"},
};

inline const char* default_stage(StageKind kind) {
  for (const auto& [k, name] : kDefaultStages)
    if (k == kind) return name;
  return nullptr;
}

}  // namespace polydem
