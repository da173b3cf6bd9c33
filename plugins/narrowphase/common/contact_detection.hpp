#pragma once
// The loop every narrowphase runs: for each candidate pair, dispatch on the two shape kinds
// (the table Box2D keys by shape-type pairs) and write the geometry into the contact record.
// Disc pairs have closed-form geometry; the polygon-pair kernel is what narrowphases differ in,
// so it is the template parameter: inlined, no virtual call per pair.
#include "core/stages.hpp"
#include "core/world.hpp"
#include "geom/disc_contacts.hpp"
#include "geom/polygon_distance.hpp"

namespace polydem {

// A polygon pair that was apart by a gap larger than both bodies' motion since is apart still
// (posed_corners.hpp): its record keeps the gap less that motion, a lower bound, and is measured
// again once the bound no longer proves anything. Most candidate pairs in a packing are apart
// by far more than a step's motion, so most steps measure only the pairs that touch or nearly
// do. The margin, a billionth of the radii, is many orders above the rounding of posed corners
// and many below any gap that matters, so the verdict is the one measuring would give.
inline bool still_apart(const World& world, Contact& c) {
  if (c.touching || !(c.distance > 0)) return false;
  const std::vector<double>& radius = world.bodies.radius;
  const double moved = world.corners.motion(c.i) + world.corners.motion(c.j) + 1e-9 * (radius[c.i] + radius[c.j]);
  if (!(c.distance > moved)) return false;
  c.distance -= moved;
  return true;
}

// PolygonPair: PolygonDistance(const PolygonView& i, const PolygonView& j, const Contact& c).
// With `bound_gaps`, pairs still_apart() are not measured (separated pairs then hold a lower
// bound of their gap, and their point and normal from when they were last measured). With
// `pass_on_touching` too, and a force law that confirms polygon overlaps (stages.hpp), a polygon
// pair that touched at the last step is passed on as touching without being measured: the law
// clips it anyway, and clears `touching` (with the gap 0, so the next step measures it) if the
// two came apart. In a packing most of the pairs still measured were touching ones, so this is
// most of the work left (bench/HISTORY.md, "plugins/narrowphase/common/contact_detection.hpp:
// touching pairs passed on unmeasured").
template <class PolygonPair>
void detect_contacts(World& world, std::size_t begin, std::size_t end, PolygonPair polygon_pair,
                     bool bound_gaps = false, bool pass_on_touching = false) {
  std::vector<Contact>& records = world.contacts.records();
  const ParticleStore& b = world.bodies;
  const bool pass_on = pass_on_touching && world.force_law && world.force_law->confirms_polygon_overlap();
  const PosedCorners& posed = world.corners;
  for (std::size_t k = begin; k < end; ++k) {
    Contact& c = records[k];
    // The kinds from the poses, the radii from the store (the shapes' own, copied): a Shape is
    // fetched only for a disc-polygon pair, which needs the polygon's outline.
    const bool polygon_i = posed.polygon(c.i), polygon_j = posed.polygon(c.j);
    if (polygon_i && polygon_j) {
      if (pass_on && c.touching) {
        c.distance = 0;
        continue;
      }
      if (bound_gaps && still_apart(world, c)) continue;
      const PolygonView pi{world.corners.of(c.i), world.corners.count(c.i)};
      const PolygonView pj{world.corners.of(c.j), world.corners.count(c.j)};
      const PolygonDistance d = polygon_pair(pi, pj, c);
      c.touching = d.overlap;
      c.distance = d.distance;  // 0 when overlapping: the force law measures the overlap area
      static_assert(kMaxPolygonCorners <= 127, "Contact::feature_i holds a corner index in a byte");
      c.feature_i = static_cast<std::int8_t>(d.feature_a);
      c.feature_j = static_cast<std::int8_t>(d.feature_b);
      if (!d.overlap) {
        c.point = 0.5 * (d.point_a + d.point_b);
        if (d.distance > 0) c.normal = (d.point_b - d.point_a) / d.distance;
      }
      continue;
    }
    ContactGeometry g;
    if (!polygon_i && !polygon_j) {
      g = disc_disc(b.position[c.i], b.radius[c.i], b.position[c.j], b.radius[c.j]);
    } else if (!polygon_i) {
      g = disc_polygon(b.position[c.i], b.radius[c.i], world.shapes[b.shape[c.j]], b.position[c.j], b.angle[c.j]);
    } else {
      g = disc_polygon(b.position[c.j], b.radius[c.j], world.shapes[b.shape[c.i]], b.position[c.i], b.angle[c.i]);
      g.normal = -g.normal;  // from i to j
    }
    c.distance = g.distance;
    c.normal = g.normal;
    c.point = g.point;
    c.touching = g.distance < 0;
  }
}

}  // namespace polydem
