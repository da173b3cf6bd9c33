#include <algorithm>

#include "core/registry.hpp"
#include "rain.hpp"

namespace polydem {

void register_rain(Registry& registry) {
  PluginInfo info{StageKind::Source, "rain",
                  "rains particles uniformly over a width, layer by layer (the control for a point source)", {}, nullptr};
  info.params = {
      {"xlo", ParamType::Real, std::nullopt, "m", "left end of the band", {}, {}, {}},
      {"xhi", ParamType::Real, std::nullopt, "m", "right end of the band", {}, {}, {}},
      {"y", ParamType::Real, std::nullopt, "m", "height of the band", {}, {}, {}},
      {"count", ParamType::Integer, std::nullopt, "", "particles in all", {}, 1.0, 1e8},
      {"per_layer", ParamType::Integer, "", "", "particles per layer; default a quarter of what fits across", {}, 1.0, {}},
      {"period", ParamType::Real, "0.1", "s", "time between layers", {}, 0.0, {}, true},
      {"start", ParamType::Real, "0", "s", "time of the first layer", {}, 0.0, {}},
      {"vy", ParamType::Real, "0", "m/s", "initial vertical velocity", {}, {}, {}},
      {"taper", ParamType::Choice, "none", "",
       "none: every layer across the band; triangle: layer k of K over the band's width times sqrt(1 - k/K), about its centre",
       {"none", "triangle"}, {}, {}},
  };
  for (ParamSpec& spec : particle_mix_params()) info.params.push_back(std::move(spec));
  info.create = [](const ParamSet& p) {
    RainParameters r;
    r.xlo = p.real("xlo");
    r.xhi = p.real("xhi");
    if (!(r.xhi > r.xlo)) throw ParamError("xhi", "'xhi' must be above 'xlo'");
    r.y = p.real("y");
    r.count = p.integer("count");
    r.mix = particle_mix_from(p);
    const double fit = (r.xhi - r.xlo) / (2 * r.mix.largest_radius());
    if (fit < 1) throw ParamError("xhi", "the band is narrower than the largest particle");
    // A quarter of what fits, capped at `count` while still a double: a wide band of tiny
    // particles fits more than a long long holds (casting that is undefined behaviour), and a
    // layer of more than `count` particles is the same as a layer of `count`.
    r.per_layer = p.has("per_layer")
                      ? p.integer("per_layer")
                      : static_cast<long long>(std::clamp(fit / 4, 1.0, static_cast<double>(r.count)));
    r.period = p.real("period");
    r.start = p.real("start");
    r.vy = p.real("vy");
    r.triangle = p.text("taper") == "triangle";
    return std::make_unique<RainSource>(r);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
