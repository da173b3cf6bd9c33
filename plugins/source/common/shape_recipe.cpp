#include "shape_recipe.hpp"

#include <algorithm>

#include "geom/shape_generator.hpp"

namespace polydem {

double ParticleMix::largest_radius() const { return *std::max_element(radii.begin(), radii.end()); }

std::vector<ParamSpec> particle_mix_params() {
  return {
      {"radii", ParamType::RealList, "0.01", "m", "radii (polygons: of the corners' circle), comma-separated", {}, 0.0, {}, true},
      {"fractions", ParamType::RealList, "", "", "number fraction of each radius; default equal", {}, 0.0, {}},
      {"density", ParamType::Real, "2500", "kg/m^2", "mass per area (2D: per unit depth)", {}, 0.0, {}, true},
      {"seed", ParamType::Integer, "1", "", "random seed (sizes, shapes, positions)", {}, 0.0, {}},
      {"shape", ParamType::Choice, "disc", "", "particle shape", {"disc", "regular", "roundish"}, {}, {}},
      {"corners", ParamType::Integer, "7", "", "polygon corners", {}, 3.0, static_cast<double>(kMaxPolygonCorners)},
      {"aspect", ParamType::Real, "1", "", "roundish: ellipse's short over long semi-axis", {}, 0.0, 1.0, true},
      {"jitter", ParamType::Real, "0.5", "", "roundish: how far corners wander in their sector (0: regular)", {}, 0.0, 0.95},
  };
}

ParticleMix particle_mix_from(const ParamSet& p) {
  ParticleMix m;
  m.radii = p.reals("radii");
  if (m.radii.size() > 255) throw ParamError("radii", "at most 255 radii (size classes) per source");
  const std::vector<double> fractions =
      p.has("fractions") ? p.reals("fractions") : std::vector<double>(m.radii.size(), 1.0);
  if (fractions.size() != m.radii.size())
    throw ParamError("fractions", "'fractions' needs one value per radius (" + std::to_string(m.radii.size()) + ")");
  m.cumulative.clear();
  double total = 0;
  for (double f : fractions) m.cumulative.push_back(total += f);
  if (!(total > 0)) throw ParamError("fractions", "'fractions' must not all be zero");
  m.shape = shape_recipe_from(p);
  m.density = p.real("density");
  m.seed = static_cast<std::uint64_t>(p.integer("seed"));
  return m;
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
