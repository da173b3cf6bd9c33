#include "core/registry.hpp"
#include "thermo.hpp"

namespace polydem {

void register_thermo(Registry& registry) {
  PluginInfo info{StageKind::Output, "thermo",
                  "counts and the energy budget every N steps, to a CSV table", {}, nullptr};
  info.params = {
      {"every", ParamType::Integer, "1000", "steps", "write a row every this many steps", {}, 1.0, {}},
      {"file", ParamType::Text, "thermo.csv", "", "file name in the output directory", {}, {}, {}},
      {"screen", ParamType::Flag, "no", "", "print each row on the terminal too, as LAMMPS does (always in log.polydem)", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    return std::make_unique<ThermoOutput>(p.integer("every"), p.text("file"), p.flag("screen"));
  };
  registry.add(std::move(info));
}

}  // namespace polydem
