#include "core/registry.hpp"
#include "overlap_area.hpp"

namespace polydem {

void register_overlap_area(Registry& registry) {
  registry.add(overlap_area_plugin_info(
      "overlap_area",
      "Matuttis polygon force: E x overlap area / L_c, damping from dA/dt, Cundall-Strack friction",
      [](const OverlapAreaParameters& p) -> std::unique_ptr<Stage> {
        return std::make_unique<OverlapAreaForce<&clip_overlap>>(p);
      }));
}

}  // namespace polydem
