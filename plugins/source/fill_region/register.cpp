#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/registry.hpp"
#include "fill_region.hpp"

namespace polydem {

namespace {

// A count that cannot fit is refused when the case is read (so --check finds it), where that
// is certain. Particles are placed by their bounding circles, which these bounds are about:
//   - circles of several sizes cannot cover more than the region (small ones fill the holes
//     between large ones, so no packing bound below 1 holds for every mixture);
//   - equal circles in a convex region cover at most pi / sqrt 12 = 0.9069 of it (Fejes Toth);
//   - equal circles placed at random jam at 0.547 of the plane (random sequential adsorption),
//     and a bounded region holds fewer; only for 100 or more, where one circle more or less
//     does not matter.
// A count below the bound that still does not fit fails when the source acts, saying how many
// it placed.
void refuse_a_region_too_full(const FillRegionParameters& f) {
  double mean_area = 0, previous = 0;
  const double total = f.mix.cumulative.back();
  for (std::size_t k = 0; k < f.mix.radii.size(); ++k) {
    mean_area += (f.mix.cumulative[k] - previous) / total * M_PI * f.mix.radii[k] * f.mix.radii[k];
    previous = f.mix.cumulative[k];
  }
  const double region = (f.hi.x() - f.lo.x()) * (f.hi.y() - f.lo.y());
  const double fraction = static_cast<double>(f.count) * mean_area / region;
  const bool equal = std::all_of(f.mix.radii.begin(), f.mix.radii.end(), [&](double r) { return r == f.mix.radii[0]; });
  const bool at_random = f.pattern == FillRegionParameters::Pattern::Random && f.count >= 100;
  const double bound = !equal ? 1.0 : at_random ? 0.5470735 : M_PI / std::sqrt(12.0);
  if (fraction <= bound) return;
  std::ostringstream m;
  m << f.count << " particles would cover " << fraction << " of the region by their bounding circles; "
    << (!equal      ? "they cannot cover more than all of it"
        : at_random ? "equal circles placed at random jam at 0.547"
                    : "equal circles cover at most 0.907")
    << ": lower 'count' to " << static_cast<long long>(bound * region / mean_area) << " or fewer, or enlarge the region";
  throw ParamError("count", m.str());
}

}  // namespace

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
    refuse_a_region_too_full(f);
    f.velocity = Vec2(p.real("vx"), p.real("vy"));
    return std::make_unique<FillRegionSource>(f);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
