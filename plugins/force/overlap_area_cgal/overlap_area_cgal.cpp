// force overlap_area_cgal: overlap_area with the overlap polygon from CGAL's exact intersection.
// The slow, exact twin: the same trajectory as overlap_area within rounding.
#include "cgal_overlap.hpp"
#include "core/registry.hpp"
#include "force/overlap_area/overlap_area_impl.hpp"

namespace polydem {

template class OverlapAreaForce<&cgal_clip_overlap>;

void register_overlap_area_cgal(Registry& registry) {
  registry.add(overlap_area_plugin_info(
      "overlap_area_cgal", "overlap_area with CGAL's exact polygon intersection: the slow reference twin",
      [](const OverlapAreaParameters& p) -> std::unique_ptr<Stage> {
        return std::make_unique<OverlapAreaForce<&cgal_clip_overlap>>(p);
      }));
}

}  // namespace polydem
