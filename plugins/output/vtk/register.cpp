#include "core/registry.hpp"
#include "vtk_output.hpp"

namespace polydem {

void register_vtk(Registry& registry) {
  PluginInfo info{StageKind::Output, "vtk",
                  "ParaView frames: particles as polygon cells, the contact network as lines, .pvd time series",
                  {}, nullptr};
  info.params = {{"every", ParamType::Integer, "1000", "steps", "a frame every this many steps (and one at the end)", {}, 1.0, {}}};
  info.create = [](const ParamSet& p) { return std::make_unique<VtkOutput>(p.integer("every")); };
  registry.add(std::move(info));
}

}  // namespace polydem
