#include "core/registry.hpp"
#include "particles_csv.hpp"

namespace polydem {

void register_particles_csv(Registry& registry) {
  PluginInfo info{StageKind::Output, "particles_csv",
                  "particle table (particles.csv) and polygon outlines (outlines.csv) at the end", {}, nullptr};
  info.params = {
      {"every", ParamType::Integer, "0", "steps", "also every this many steps, numbered (0: only at the end)", {}, 0.0, {}},
      {"file", ParamType::Text, "particles", "", "file name (without .csv)", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    return std::make_unique<ParticlesCsvOutput>(p.integer("every"), p.text("file"));
  };
  registry.add(std::move(info));
}

}  // namespace polydem
