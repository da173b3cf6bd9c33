#include "shape_recipe.hpp"

#include "geom/shape_generator.hpp"

namespace polydem {

std::vector<ParamSpec> shape_recipe_params() {
  return {
      {"shape", ParamType::Choice, "disc", "", "particle shape", {"disc", "regular", "roundish"}, {}, {}},
      {"corners", ParamType::Integer, "7", "", "polygon corners", {}, 3.0, static_cast<double>(kMaxPolygonCorners)},
      {"aspect", ParamType::Real, "1", "", "roundish: ellipse's short over long semi-axis", {}, 0.0, 1.0, true},
      {"jitter", ParamType::Real, "0.5", "", "roundish: how far corners wander in their sector (0: regular)", {}, 0.0, 0.95},
  };
}

ShapeRecipe shape_recipe_from(const ParamSet& p) {
  ShapeRecipe r;
  const std::string& kind = p.text("shape");
  r.kind = kind == "disc" ? ShapeRecipe::Disc : kind == "regular" ? ShapeRecipe::Regular : ShapeRecipe::Roundish;
  r.corners = static_cast<int>(p.integer("corners"));
  r.aspect = p.real("aspect");
  r.jitter = p.real("jitter");
  return r;
}

Shape make_shape(const ShapeRecipe& recipe, double radius, Rng& rng) {
  switch (recipe.kind) {
    case ShapeRecipe::Disc: return make_disc(radius);
    case ShapeRecipe::Regular: return make_polygon(regular_polygon_corners(recipe.corners, radius));
    case ShapeRecipe::Roundish: break;
  }
  return make_polygon(roundish_polygon_corners(recipe.corners, radius, recipe.aspect, recipe.jitter, rng));
}

}  // namespace polydem
