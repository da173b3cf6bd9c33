#include "core/registry.hpp"
#include "gear.hpp"

namespace polydem {

void register_gear(Registry& registry) {
  PluginInfo info{StageKind::Integrator, "gear",
                  "Gear predictor-corrector of order 2 to 5 (Allen-Tildesley coefficients)", {}, nullptr};
  info.params = {
      {"order", ParamType::Integer, "5", "", "derivatives carried beyond the position (2 to 5)", {}, 2.0, 5.0},
  };
  info.create = [](const ParamSet& p) { return std::make_unique<GearIntegrator>(static_cast<int>(p.integer("order"))); };
  registry.add(std::move(info));
}

}  // namespace polydem
