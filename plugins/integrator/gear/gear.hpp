#pragma once
// integrator gear: Gear's predictor-corrector for second-order equations (Allen and Tildesley,
// appendix E; paper section 3.5), of order 2 to 5: position and its first `order` derivatives.
//
//   predict: every derivative by its Taylor series from the higher ones
//   correct: with da = F/m - a_predicted and dr = da dt^2 / 2, derivative k moves by
//            c_k dr k! / dt^k, with c = (3/16, 251/360, 1, 11/18, 1/6, 1/60) at order 5
//
// The book's code notes that a low order is the more stable choice for static heaps, so the
// order is a parameter. Only a body's own state is touched: blocks of bodies need no locks.
#include "core/stages.hpp"

namespace polydem {

class GearIntegrator final : public Integrator {
 public:
  explicit GearIntegrator(int order);
  // Bodies that have no derivatives yet take their acceleration from the current forces.
  void start(World& world) override;
  void predict_range(World& world, std::size_t begin, std::size_t end) override;
  void correct_range(World& world, std::size_t begin, std::size_t end) override;
  int order() const { return order_; }

 private:
  int order_;
  double c_[6];  // corrector coefficients for x, v, a, and the 3rd to 5th derivatives
};

}  // namespace polydem
