#pragma once
// source particle: one particle with a given position and velocity, placed when its line is
// executed (LAMMPS's create_atoms single). For elementary tests (a drop, a collision, a disc
// rolling) and for hand-built arrangements; several lines make several particles.
#include "core/rng.hpp"
#include "core/stages.hpp"
#include "source/common/shape_recipe.hpp"

namespace polydem {

struct ParticleParameters {
  Vec2 position{0, 0};
  double angle = 0;
  Vec2 velocity{0, 0};
  double omega = 0;
  double radius = 0.01;
  ShapeRecipe shape;
  double density = 2500;
  std::uint64_t seed = 1;  // draws a roundish polygon's corners
};

class ParticleSource final : public Source {
 public:
  explicit ParticleSource(const ParticleParameters& p) : p_(p) {}
  void insert(World& world) override;
  long long expected_particles() const override { return 1; }
  bool makes_polygons() const override { return p_.shape.kind != ShapeRecipe::Disc; }
  // Whether it has placed its particles: a resumed run must not place them again.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  ParticleParameters p_;
  bool done_ = false;
};

}  // namespace polydem
