#pragma once
// boundary box: a floor and, optionally, two side walls, as fixed rectangular polygons that
// take part in contacts through the same force law as the particles. The inner faces are at
// x = xlo, x = xhi and y = ylo; the slabs extend `thickness` outwards.
#include "core/stages.hpp"
#include "core/types.hpp"

namespace polydem {

struct BoxParameters {
  double xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  double thickness = 0.05;
  bool side_walls = true;
};

class BoxBoundary final : public Boundary {
 public:
  explicit BoxBoundary(const BoxParameters& p) : p_(p) {}
  void create(World& world) override;
  bool describe(std::vector<WallPlane>& walls, DomainLimits& limits) const override;

 private:
  BoxParameters p_;
};

}  // namespace polydem
