#include "box.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_box(Registry& registry) {
  PluginInfo info{StageKind::Boundary, "box",
                  "a fixed floor and side walls made of rectangular polygon slabs", {}, nullptr};
  info.params = {
      {"xlo", ParamType::Real, "0", "m", "inner face of the left wall", {}, {}, {}},
      {"xhi", ParamType::Real, std::nullopt, "m", "inner face of the right wall", {}, {}, {}},
      {"ylo", ParamType::Real, "0", "m", "top face of the floor", {}, {}, {}},
      {"yhi", ParamType::Real, std::nullopt, "m", "top of the side walls", {}, {}, {}},
      {"thickness", ParamType::Real, "", "m", "slab thickness; default 5% of the width", {}, 0.0, {}, true},
      {"side_walls", ParamType::Flag, "yes", "", "build the two side walls (no: a floor only)", {}, {}, {}},
  };
  info.create = [](const ParamSet& p) {
    BoxParameters b;
    b.xlo = p.real("xlo");
    b.xhi = p.real("xhi");
    b.ylo = p.real("ylo");
    b.yhi = p.real("yhi");
    if (!(b.xhi > b.xlo)) throw ParamError("xhi", "'xhi' must be above 'xlo'");
    if (!(b.yhi > b.ylo)) throw ParamError("yhi", "'yhi' must be above 'ylo'");
    b.thickness = p.has("thickness") ? p.real("thickness") : 0.05 * (b.xhi - b.xlo);
    b.side_walls = p.flag("side_walls");
    return std::make_unique<BoxBoundary>(b);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
