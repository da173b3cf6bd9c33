#pragma once
// What particles a source makes, from the keys every source shares:
//   radii R1,R2,...  fractions F1,F2,...  density D  seed S
//   shape disc|regular|roundish  corners N  aspect A  jitter J
// `radii` are disc radii, or the radius of the circle (the ellipse's long semi-axis) a polygon's
// corners lie on; fractions are by number. Roundish polygons are drawn anew for every particle,
// as in the paper.
#include <vector>

#include "core/params.hpp"
#include "core/rng.hpp"
#include "core/shape_library.hpp"

namespace polydem {

struct ShapeRecipe {
  enum Kind { Disc, Regular, Roundish } kind = Disc;
  int corners = 7;
  double aspect = 1;
  double jitter = 0.5;
};

struct ParticleMix {
  std::vector<double> radii{0.01};
  std::vector<double> cumulative{1.0};  // running sums of the fractions
  ShapeRecipe shape;
  double density = 2500;
  std::uint64_t seed = 1;

  // The index of a radius drawn by the fractions (the particle's size class).
  std::size_t draw_class(Rng& rng) const { return rng.pick(cumulative); }
  double largest_radius() const;
};

// The keys above, for a source's parameter list, and their checked values.
std::vector<ParamSpec> particle_mix_params();
ParticleMix particle_mix_from(const ParamSet& params);
// Just the shape keys (shape, corners, aspect, jitter), for sources that make one particle.
ShapeRecipe shape_recipe_from(const ParamSet& params);

// A shape of the recipe with the given radius; `rng` draws roundish corners.
Shape make_shape(const ShapeRecipe& recipe, double radius, Rng& rng);

}  // namespace polydem
