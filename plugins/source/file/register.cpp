#include "core/registry.hpp"
#include "file_source.hpp"

namespace polydem {

void register_file_source(Registry& registry) {
  PluginInfo info{StageKind::Source, "file",
                  "places the particles listed in a CSV file (x,y,radius[,vx,vy,omega,angle,density,id,corners]) once", {}, nullptr};
  info.params = {
      {"path", ParamType::Text, std::nullopt, "", "the CSV file (relative to where polydem runs)", {}, {}, {}},
      {"outlines", ParamType::Text, "", "", "polygons' corners (id,k,x,y, as particles_csv writes outlines.csv)", {}, {}, {}},
      {"density", ParamType::Real, "2500", "kg/m^2", "mass per area, unless the file has a density column", {}, 0.0, {}, true},
  };
  info.create = [](const ParamSet& p) {
    return std::make_unique<FileSource>(FileSourceParameters{p.text("path"), p.has("outlines") ? p.text("outlines") : "", p.real("density")});
  };
  registry.add(std::move(info));
}

}  // namespace polydem
