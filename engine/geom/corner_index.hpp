#pragma once
// The corner after and before corner k of a polygon of n corners, wrapping round: the geometry
// kernels walk outlines with these (a compare, not a division).

namespace polydem {

inline int next_corner(int k, int n) { return k + 1 == n ? 0 : k + 1; }
inline int prev_corner(int k, int n) { return k == 0 ? n - 1 : k - 1; }

}  // namespace polydem
