#include "core/registry.hpp"
#include "drain.hpp"

namespace polydem {

void register_drain(Registry& registry) {
  PluginInfo info{StageKind::Boundary, "drain",
                  "removes particles that fall below a height or leave x limits, and counts them", {}, nullptr};
  info.params = {
      {"below", ParamType::Real, std::nullopt, "m", "remove particles whose centre is below this height", {}, {}, {}},
      {"left", ParamType::Real, "", "m", "remove particles left of this x", {}, {}, {}},
      {"right", ParamType::Real, "", "m", "remove particles right of this x", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    DrainParameters d;
    d.below = p.real("below");
    if (p.has("left")) d.left = p.real("left");
    if (p.has("right")) d.right = p.real("right");
    return std::make_unique<DrainBoundary>(d);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
