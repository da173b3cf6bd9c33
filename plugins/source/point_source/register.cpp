#include "core/registry.hpp"
#include "point_source.hpp"

namespace polydem {


PointSourceParameters point_source_parameters(const ParamSet& p) {
  PointSourceParameters s;
  s.spot = Vec2(p.real("x"), p.real("y"));
  s.spread = p.real("spread");
  s.rate = p.real("rate");
  s.start = p.real("start");
  s.count = p.integer("count");
  s.mix = particle_mix_from(p);
  s.velocity = Vec2(0, p.real("vy"));
  return s;
}

void register_point_source(Registry& registry) {
  PluginInfo info{StageKind::Source, "point_source",
                  "pours particles one at a time from a small spot at a given rate (the paper's heap)", {}, nullptr};
  info.params = {
      {"x", ParamType::Real, "0", "m", "the spot, x", {}, {}, {}},
      {"y", ParamType::Real, std::nullopt, "m", "the spot, height", {}, {}, {}},
      {"spread", ParamType::Real, "0", "m", "half-width of the square particles appear in", {}, 0.0, {}},
      {"rate", ParamType::Real, "100", "1/s", "particles per second", {}, 0.0, {}, true},
      {"count", ParamType::Integer, std::nullopt, "", "particles in all", {}, 1.0, 1e8},
      {"start", ParamType::Real, "0", "s", "time of the first particle", {}, 0.0, {}},
      {"vy", ParamType::Real, "0", "m/s", "initial vertical velocity", {}, {}, {}},
  };
  for (ParamSpec& spec : particle_mix_params()) info.params.push_back(std::move(spec));
  info.create = [](const ParamSet& p) { return std::make_unique<PointSource>(point_source_parameters(p)); };
  registry.add(std::move(info));
}

}  // namespace polydem
