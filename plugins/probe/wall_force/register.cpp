#include "core/registry.hpp"
#include "wall_force.hpp"

namespace polydem {

void register_wall_force(Registry& registry) {
  PluginInfo info{StageKind::Probe, "wall_force",
                  "total force and torque on every fixed body (floor, walls) every N steps, to CSV",
                  {}, nullptr};
  info.params = {
      {"every", ParamType::Integer, "100", "steps", "sample every this many steps", {}, 1.0, {}},
      {"file", ParamType::Text, "wall_force.csv", "", "file name in the output directory", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) { return std::make_unique<WallForceProbe>(p.integer("every"), p.text("file")); };
  registry.add(std::move(info));
}

}  // namespace polydem
