#pragma once
// force overlap_area: the polygon force of Matuttis and Chen (Understanding the Discrete Element
// Method, ch. 7), the model of the paper's group. For each overlapping pair:
//
//   overlap polygon (area A, centroid C), crossings S1, S2 of the two boundaries
//   normal      n  perpendicular to S1 S2, from i into j
//   elastic     F_e = E A / L_c,    L_c = 4 r_i r_j / (r_i + r_j),  r = |C - centre of mass|
//               against a fixed body (wall, floor): L_c = 4 r_i, the limit r_j -> infinity
//   damping     F_d = gamma sqrt(m_eff E) (dA/dt) / L_c,            F_n = max(0, F_e + F_d)
//   friction    Cundall-Strack spring, kt = 2/7 E, capped at mu F_n, viscous ct = gamma sqrt(m_eff kt);
//               mu is wall_friction against a fixed body, friction between free ones
//
// All forces act at C, so torques balance about any point. Discs share cases with polygons: a
// disc-disc overlap is the exact lens, a disc-polygon overlap the circular segment cut by the
// polygon's nearest face (exact on faces, an approximation where a corner pokes into a disc).
//
// How the overlap polygon is computed is the template parameter: convex clipping in doubles
// (overlap_area) or CGAL's exact intersection (overlap_area_cgal), everything else shared.
#include "core/registry.hpp"
#include "geom/polygon_overlap.hpp"

namespace polydem {

struct OverlapAreaParameters {
  double modulus = 1e7;  // E, N/m^2 (2D, per unit depth)
  double damping = 0.2;  // gamma
  double friction = 0.5;
  double wall_friction = 0.5;  // mu against a fixed body (floor, walls); the case's default: friction
  bool tangential_damping = true;
};

// Computes the overlap polygon of two convex polygons (clip_overlap, or an exact twin).
using OverlapPolygonFn = void (*)(const PolygonView& a, const PolygonView& b, OverlapPolygon& out);

template <OverlapPolygonFn Clip>
class OverlapAreaForce final : public ForceLaw {
 public:
  explicit OverlapAreaForce(const OverlapAreaParameters& p) : p_(p) {}
  void compute_range(World& world, std::size_t begin, std::size_t end) override;
  double stable_timestep(const World& world) const override;
  double stored_energy(const World& world) const override;
  // An overlap without area is no contact: compute_range clears `touching` there.
  bool confirms_polygon_overlap() const override { return true; }

 private:
  OverlapAreaParameters p_;
};

// The registration both plugins share; `name` and `summary` differ.
PluginInfo overlap_area_plugin_info(const char* name, const char* summary,
                                    std::unique_ptr<Stage> (*make)(const OverlapAreaParameters&));

}  // namespace polydem
