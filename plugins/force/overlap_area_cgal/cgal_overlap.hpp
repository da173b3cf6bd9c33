#pragma once
// The overlap polygon by CGAL's exact Boolean intersection (exact predicates and constructions),
// rounded to doubles only at the end: the reference for clip_overlap. CGAL is included by
// cgal_overlap.cpp alone (its Boolean operations are slow to compile: bench/HISTORY.md,
// "plugins/force/overlap_area_cgal/cgal_overlap.hpp: CGAL in one file").
#include "geom/polygon_overlap.hpp"

namespace polydem {

void cgal_clip_overlap(const PolygonView& a, const PolygonView& b, OverlapPolygon& out);

// The overlap area, exactly, then rounded: for tests of clip_overlap's area.
double cgal_overlap_area(const PolygonView& a, const PolygonView& b);

}  // namespace polydem
