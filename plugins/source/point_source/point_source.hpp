#pragma once
// source point_source: pours particles one by one from a small spot above the floor, as in the
// paper's heap: particle k is due at start + k / rate, placed at a random point within `spread`
// of (x, y) at a random angle, with sizes and shapes drawn by fraction; all seeded. A particle
// is inserted only where it overlaps nothing: if the spot is still occupied it waits for the
// next step, and the delay is reported at the end.
#include "core/rng.hpp"
#include "core/stages.hpp"
#include "source/common/shape_recipe.hpp"

namespace polydem {

struct PointSourceParameters {
  Vec2 spot{0, 0};
  double spread = 0;    // m, half-width of the square particles appear in
  double rate = 100;    // particles per second
  double start = 0;     // s
  long long count = 1;
  ParticleMix mix;
  Vec2 velocity{0, 0};
};

class PointSource final : public Source {
 public:
  explicit PointSource(const PointSourceParameters& p);
  void insert(World& world) override;
  bool done() const override { return inserted_ >= p_.count; }
  long long expected_particles() const override { return p_.count; }
  bool makes_polygons() const override { return p_.mix.shape.kind != ShapeRecipe::Disc; }
  bool plan(const World& world, long long last_step, std::vector<PlannedInsertion>& out) const override;
  double worst_delay() const { return worst_delay_; }
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  // Draws the next particle's size and shape into the pending slot (drawn_ set).
  void draw(Rng& rng, std::size_t& size_class, double& radius, Shape& shape) const;
  PointSourceParameters p_;
  Rng rng_;
  long long inserted_ = 0;
  double worst_delay_ = 0;  // s, how late the worst particle came
  // The next particle, drawn once, so that waiting for a free spot does not change the sequence.
  bool drawn_ = false;
  std::size_t class_ = 0;
  double radius_ = 0;
  Shape shape_;
};

PointSourceParameters point_source_parameters(const ParamSet& p);

}  // namespace polydem
