#include "core/registry.hpp"
#include "sweep_and_prune.hpp"

namespace polydem {

void register_sweep_and_prune(Registry& registry) {
  PluginInfo info{StageKind::Broadphase, "sweep_and_prune",
                  "box bounds kept sorted along x and y by insertion sort from the last step, O(n) per step",
                  {}, nullptr};
  info.params = {{"skin", ParamType::Real, "0", "m",
                  "margin around every box: the sort (and the contact table's update) is skipped while no body "
                  "has left its grown box; forces are the same for any skin",
                  {}, 0.0, {}}};
  info.create = [](const ParamSet& p) { return std::make_unique<SweepAndPruneBroadphase>(p.real("skin")); };
  registry.add(std::move(info));
}

}  // namespace polydem
