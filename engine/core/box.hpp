#pragma once
// An axis-aligned bounding box: what every broadphase sorts or bins. Touching boxes overlap.
#include "types.hpp"

namespace polydem {

struct Box {
  Vec2 lo, hi;
};

inline bool overlap(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() && b.lo.y() <= a.hi.y();
}

}  // namespace polydem
