#include "core/registry.hpp"
#include "stress_field.hpp"

namespace polydem {

void register_stress_field(Registry& registry) {
  PluginInfo info{StageKind::Probe, "stress_field",
                  "coarse-grained stress tensor on a grid, principal values and axes, averaged over the last samples",
                  {}, nullptr};
  info.params = {
      {"cell", ParamType::Real, "", "m", "grid spacing; default four mean particle diameters", {}, 0.0, {}, true},
      {"every", ParamType::Integer, "100", "steps", "sample every this many steps", {}, 1.0, {}},
      {"window", ParamType::Integer, "50", "samples", "average over the last this many samples", {}, 1.0, {}},
      {"file", ParamType::Text, "stress.csv", "", "file name in the output directory", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    StressFieldParameters s;
    if (p.has("cell")) s.cell = p.real("cell");
    s.every = p.integer("every");
    s.window = static_cast<std::size_t>(p.integer("window"));
    s.file = p.text("file");
    return std::make_unique<StressFieldProbe>(s);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
