#pragma once
// source rain: rains particles uniformly over a width, layer by layer: every `period` seconds a
// layer of `per_layer` particles appears at random x in [xlo, xhi] around height y. The
// literature finds the pressure dip under a point-source heap and not under a rained one, so
// this is the control experiment. Particles that do not fit yet wait for the next step.
//
// `taper triangle` narrows the band about its centre from layer to layer, layer k of K over
// (xhi - xlo) sqrt(1 - k / K): a constant flux over a band that narrows so raises a triangle of
// base xhi - xlo by horizontal layers (its height h grows as d(h - h^2 / 2H) ~ dt), the shape of
// a poured heap built without its avalanches down the flanks.
#include "core/rng.hpp"
#include "core/stages.hpp"
#include "source/common/shape_recipe.hpp"

namespace polydem {

struct RainParameters {
  double xlo = 0, xhi = 1, y = 1;
  double period = 0.1;  // s between layers
  double start = 0;
  long long count = 1, per_layer = 1;
  ParticleMix mix;
  double vy = 0;
  bool triangle = false;  // taper triangle: the band narrows as sqrt(1 - layer / layers)
};

class RainSource final : public Source {
 public:
  explicit RainSource(const RainParameters& p) : p_(p), rng_(p.mix.seed) {}
  void insert(World& world) override;
  bool done() const override { return inserted_ >= p_.count; }
  long long expected_particles() const override { return p_.count; }
  bool makes_polygons() const override { return p_.mix.shape.kind != ShapeRecipe::Disc; }
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  RainParameters p_;
  Rng rng_;
  long long inserted_ = 0;
};

}  // namespace polydem
