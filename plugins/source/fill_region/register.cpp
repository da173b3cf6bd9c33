#include "core/registry.hpp"
#include "fill_region.hpp"

namespace polydem {

void register_fill_region(Registry& registry) {
  PluginInfo info{StageKind::Source, "fill_region",
                  "places discs or polygons in a rectangle once: square lattice or random without "
                  "overlap, polydisperse by radii and number fractions, seeded",
                  {}, nullptr};
  info.params = {
      {"xlo", ParamType::Real, std::nullopt, "m", "left edge of the region", {}, {}, {}},
      {"xhi", ParamType::Real, std::nullopt, "m", "right edge of the region", {}, {}, {}},
      {"ylo", ParamType::Real, std::nullopt, "m", "bottom of the region", {}, {}, {}},
      {"yhi", ParamType::Real, std::nullopt, "m", "top of the region", {}, {}, {}},
      {"count", ParamType::Integer, std::nullopt, "", "number of particles", {}, 1.0, 1e8},
      {"radii", ParamType::RealList, "0.01", "m", "radii (polygons: of the corners' circle), comma-separated", {}, 0.0, {}, true},
      {"fractions", ParamType::RealList, "", "", "number fraction of each radius; default equal", {}, 0.0, {}},
      {"pattern", ParamType::Choice, "random", "", "where the discs go", {"random", "lattice"}, {}, {}},
      {"density", ParamType::Real, "2500", "kg/m^2", "mass per area (2D: per unit depth)", {}, 0.0, {}, true},
      {"vx", ParamType::Real, "0", "m/s", "initial velocity, x", {}, {}, {}},
      {"vy", ParamType::Real, "0", "m/s", "initial velocity, y", {}, {}, {}},
      {"seed", ParamType::Integer, "1", "", "random seed (sizes and positions)", {}, 0.0, {}},
  };
  for (ParamSpec& spec : shape_recipe_params()) info.params.push_back(std::move(spec));
  info.create = [](const ParamSet& p) {
    FillRegionParameters f;
    f.shape = shape_recipe_from(p);
    f.lo = Vec2(p.real("xlo"), p.real("ylo"));
    f.hi = Vec2(p.real("xhi"), p.real("yhi"));
    if (!(f.hi.x() > f.lo.x())) throw ParamError("xhi", "'xhi' must be above 'xlo'");
    if (!(f.hi.y() > f.lo.y())) throw ParamError("yhi", "'yhi' must be above 'ylo'");
    f.count = p.integer("count");
    f.radii = p.reals("radii");
    f.fractions = p.has("fractions") ? p.reals("fractions") : std::vector<double>(f.radii.size(), 1.0);
    if (f.fractions.size() != f.radii.size())
      throw ParamError("fractions", "'fractions' needs one value per radius (" + std::to_string(f.radii.size()) + ")");
    double total = 0;
    for (double x : f.fractions) total += x;
    if (!(total > 0)) throw ParamError("fractions", "'fractions' must not all be zero");
    for (double r : f.radii)
      if (2 * r > f.hi.x() - f.lo.x() || 2 * r > f.hi.y() - f.lo.y())
        throw ParamError("radii", "a disc of radius " + std::to_string(r) + " does not fit in the region");
    f.lattice = p.text("pattern") == "lattice";
    f.density = p.real("density");
    f.velocity = Vec2(p.real("vx"), p.real("vy"));
    f.seed = static_cast<std::uint64_t>(p.integer("seed"));
    return std::make_unique<FillRegion>(f);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
