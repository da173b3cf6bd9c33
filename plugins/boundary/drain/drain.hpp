#pragma once
// boundary drain: removes the particles that left the region of interest: below a height (they
// fell off the floor's ends) or beyond x limits. Without it a particle rolling off a heap's floor
// falls for ever. The count removed is reported in summary.json.
#include <optional>

#include "core/stages.hpp"

namespace polydem {

struct DrainParameters {
  double below = 0;
  std::optional<double> left, right;
};

class DrainBoundary final : public Boundary {
 public:
  explicit DrainBoundary(const DrainParameters& p) : p_(p) {}
  void create(World&) override {}
  void update(World& world) override;
  bool describe(std::vector<WallPlane>&, DomainLimits& limits) const override {
    limits.below = p_.below;
    limits.left = p_.left;
    limits.right = p_.right;
    return true;
  }

 private:
  DrainParameters p_;
  std::vector<char> doomed_;
};

}  // namespace polydem
