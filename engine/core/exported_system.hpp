#pragma once
// What stages tell `polydem export` about themselves, so that a case can be written out as the
// neutral model of validation/MODEL.md and run, unchanged in its physics, by other DEM codes.
// A stage that cannot describe itself this way keeps the defaults, and export refuses the case
// with a message naming the stage, rather than writing a model that is silently different.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "particle_store.hpp"
#include "shape_library.hpp"

namespace polydem {

// A fixed wall as a half-plane: particles stay on the side the normal points to. `lo`..`hi` is
// where polydem's slab ends along the wall (other codes may use an infinite plane).
struct WallPlane {
  std::string name;
  Vec2 point{0, 0};
  Vec2 normal{0, 1};
  double lo = 0, hi = 0;
};

// Limits beyond which polydem removes particles (boundary drain), or nothing.
struct DomainLimits {
  std::optional<double> below, left, right;
};

// A contact law by name and numbers, e.g. {"hooke", {{"kn", 1e6}, ...}, {{"tangential_damping", false}}}.
struct ExportedLaw {
  std::string model;
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, bool>> flags;
};

// One particle a source would insert later, if its spot were never busy: during step `step`
// (counted from 0, as World::step before the step), with this shape and initial state.
struct PlannedInsertion {
  long long step = 0;
  Shape shape;
  NewBody body;  // body.shape is unused: the shape is above
};

}  // namespace polydem
