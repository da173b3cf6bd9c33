#pragma once
// What shape a source makes, from the keys every source shares:
//   shape disc|regular|roundish   corners N   aspect A   jitter J
// `radii` are then disc radii, or the radius of the circle (the ellipse's long semi-axis) the
// corners lie on. Roundish polygons are drawn anew for every particle, as in the paper.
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

std::vector<ParamSpec> shape_recipe_params();
ShapeRecipe shape_recipe_from(const ParamSet& params);

// A shape of the recipe with the given radius; `rng` draws roundish corners.
Shape make_shape(const ShapeRecipe& recipe, double radius, Rng& rng);

}  // namespace polydem
