#include "base_pressure.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_base_pressure(Registry& registry) {
  PluginInfo info{StageKind::Probe, "base_pressure",
                  "vertical floor force binned along x over the bin width (Pa), averaged over the last samples", {}, nullptr};
  info.params = {
      {"floor", ParamType::Integer, "-1", "", "body id of the floor (walls: -1, -2, ... in creation order)", {}, {}, -1.0},
      {"xlo", ParamType::Real, "", "m", "left end of the bins; default the floor's", {}, {}, {}},
      {"xhi", ParamType::Real, "", "m", "right end of the bins; default the floor's", {}, {}, {}},
      {"bin", ParamType::Real, "", "m", "bin width; default two mean particle diameters", {}, 0.0, {}, true},
      {"every", ParamType::Integer, "100", "steps", "sample every this many steps", {}, 1.0, {}},
      {"window", ParamType::Integer, "50", "samples", "average over the last this many samples", {}, 1.0, {}},
      {"file", ParamType::Text, "base_pressure.csv", "", "file name in the output directory", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    BasePressureParameters b;
    b.floor = p.integer("floor");
    if (p.has("xlo")) b.xlo = p.real("xlo");
    if (p.has("xhi")) b.xhi = p.real("xhi");
    if (b.xlo && b.xhi && !(*b.xhi > *b.xlo)) throw ParamError("xhi", "'xhi' must be above 'xlo'");
    if (p.has("bin")) b.bin = p.real("bin");
    b.every = p.integer("every");
    b.window = static_cast<std::size_t>(p.integer("window"));
    b.file = p.text("file");
    return std::make_unique<BasePressureProbe>(b);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
