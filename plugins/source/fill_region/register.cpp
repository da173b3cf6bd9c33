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
      {"pattern", ParamType::Choice, "random", "", "where the particles go (lattice: square)", {"random", "lattice", "hexagonal"}, {}, {}},
      {"vx", ParamType::Real, "0", "m/s", "initial velocity, x", {}, {}, {}},
      {"vy", ParamType::Real, "0", "m/s", "initial velocity, y", {}, {}, {}},
  };
  for (ParamSpec& spec : particle_mix_params()) info.params.push_back(std::move(spec));
  info.create = [](const ParamSet& p) {
    FillRegionParameters f;
    f.lo = Vec2(p.real("xlo"), p.real("ylo"));
    f.hi = Vec2(p.real("xhi"), p.real("yhi"));
    if (!(f.hi.x() > f.lo.x())) throw ParamError("xhi", "'xhi' must be above 'xlo'");
    if (!(f.hi.y() > f.lo.y())) throw ParamError("yhi", "'yhi' must be above 'ylo'");
    f.count = p.integer("count");
    f.mix = particle_mix_from(p);
    for (double r : f.mix.radii)
      if (2 * r > f.hi.x() - f.lo.x() || 2 * r > f.hi.y() - f.lo.y())
        throw ParamError("radii", "a particle of radius " + std::to_string(r) + " does not fit in the region");
    const std::string& pattern = p.text("pattern");
    f.pattern = pattern == "lattice"     ? FillRegionParameters::Pattern::Square
                : pattern == "hexagonal" ? FillRegionParameters::Pattern::Hexagonal
                                         : FillRegionParameters::Pattern::Random;
    f.velocity = Vec2(p.real("vx"), p.real("vy"));
    return std::make_unique<FillRegion>(f);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
