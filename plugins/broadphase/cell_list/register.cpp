#include "cell_list.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_cell_list(Registry& registry) {
  PluginInfo info{StageKind::Broadphase, "cell_list",
                  "uniform grid; bodies enter every cell their box covers, so any size mix works", {}, nullptr};
  info.params = {{"cell_size", ParamType::Real, "", "m", "grid spacing; default twice the mean particle radius",
                  {}, 0.0, {}, true}};
  info.create = [](const ParamSet& p) {
    return std::make_unique<CellListBroadphase>(p.has("cell_size") ? std::optional<double>(p.real("cell_size"))
                                                                   : std::nullopt);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
