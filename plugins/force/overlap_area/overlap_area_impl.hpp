#pragma once
// The body of OverlapAreaForce, included by the two plugins that instantiate it.
#include <cmath>
#include <limits>

#include "core/world.hpp"
#include "force/common/stable_timestep.hpp"
#include "force/common/tangential_spring.hpp"
#include "geom/crossing_overlap.hpp"
#include "overlap_area.hpp"

namespace polydem {
namespace overlap_area_detail {

// k_t / E, the tangential spring's stiffness over the modulus (Matuttis and Chen).
inline constexpr double kTangentialStiffnessRatio = 2.0 / 7.0;

// Lens where two discs at centre distance d overlap.
inline OverlapGeometry disc_disc_overlap(double r1, double r2, double d, const Contact& c) {
  OverlapGeometry g;
  g.normal = c.normal;
  g.centroid = c.point;
  if (d >= r1 + r2) return g;
  const double small = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) {  // one disc inside the other
    g.area = M_PI * small * small;
    g.chord = 2 * small;
    return g;
  }
  const double a1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1.0, 1.0);
  const double a2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1.0, 1.0);
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  g.area = r1 * r1 * std::acos(a1) + r2 * r2 * std::acos(a2) - 0.5 * std::sqrt(std::max(0.0, k));
  g.chord = std::sqrt(std::max(0.0, k)) / d;
  return g;
}

// Circular segment of a disc of radius r cut by a straight face `depth` deep into it.
inline OverlapGeometry disc_face_overlap(double r, double depth, const Contact& c) {
  OverlapGeometry g;
  g.normal = c.normal;
  g.centroid = c.point;
  const double h = std::clamp(r - depth, -r, r);  // centre to face
  const double half_chord = std::sqrt(std::max(0.0, r * r - h * h));
  g.area = r * r * std::acos(h / r) - h * half_chord;
  g.chord = 2 * half_chord;
  return g;
}

// 1 / L_c, L_c = 4 r_i r_j / (r_i + r_j), kept away from zero (at least a twentieth of the
// smaller radius) for a contact at a centre of mass. The inverse, in one division, because the
// law divides by L_c twice; roots and divisions in a chain were most of the law's own time.
//
// A fixed body (a wall, the floor, any fixed polygon) takes the limit r_wall -> infinity, so
// L_c = 4 r of the particle alone: a wall has no meaningful centre of mass, and its stiffness
// must not depend on where along it a particle touches, nor on the slab's length or thickness
// (docs/physics.md, "Walls"). Two fixed bodies are never a contact (the broadphases skip them).
inline double inverse_characteristic_length(const Vec2& ri, const Vec2& rj, double radius_i, double radius_j,
                                            bool wall_i, bool wall_j) {
  if (wall_i || wall_j) [[unlikely]] {
    const double l = wall_i ? rj.norm() : ri.norm();
    const double floor = 0.05 * (wall_i ? radius_j : radius_i);
    return 4 * l > floor ? 1 / (4 * l) : 1 / floor;
  }
  const double li = ri.norm(), lj = rj.norm();
  const double floor = 0.05 * std::min(radius_i, radius_j);
  const double sum = li + lj, product = 4 * li * lj;
  return product > floor * sum ? sum / product : 1 / floor;
}

// Whether the overlap starts from the last step's crossings: for the double clip, not for an
// exact twin, which clips every time so that it stays a reference independent of that shortcut.
// A template match, not `Clip == &clip_overlap`: under the sanitizers GCC does not take a
// comparison of two functions' addresses for a constant expression.
template <OverlapPolygonFn Clip>
inline constexpr bool kWarmStarted = false;
template <>
inline constexpr bool kWarmStarted<&clip_overlap> = true;

// `crossing`: the pair's warm start, updated (polygon pairs, kWarmStarted clips).
template <OverlapPolygonFn Clip>
[[gnu::always_inline]] inline OverlapGeometry contact_overlap(const World& w, const Contact& c, CrossingEdges& crossing) {
  const ParticleStore& b = w.bodies;
  // Kinds from the poses and radii from the store, as the narrowphase does (no Shape fetched).
  const bool polygon_i = w.corners.polygon(c.i), polygon_j = w.corners.polygon(c.j);
  if (polygon_i && polygon_j) {
    const PolygonView pi{w.corners.of(c.i), w.corners.count(c.i)}, pj{w.corners.of(c.j), w.corners.count(c.j)};
    const Vec2 fallback = b.position[c.j] - b.position[c.i];
    if constexpr (kWarmStarted<Clip>) {
      return warm_overlap_geometry(pi, pj, crossing, fallback);
    } else {
      OverlapPolygon overlap;
      Clip(pi, pj, overlap);
      return overlap_geometry(overlap, fallback);
    }
  }
  if (!polygon_i && !polygon_j)
    return disc_disc_overlap(b.radius[c.i], b.radius[c.j], (b.position[c.j] - b.position[c.i]).norm(), c);
  return disc_face_overlap(!polygon_i ? b.radius[c.i] : b.radius[c.j], -c.distance, c);
}

}  // namespace overlap_area_detail

template <OverlapPolygonFn Clip>
void OverlapAreaForce<Clip>::compute_range(World& world, std::size_t begin, std::size_t end) {
  const ParticleStore& b = world.bodies;
  std::vector<Contact>& records = world.contacts.records();
  std::vector<ContactLoad>& loads = world.contacts.loads();
  const double dt = world.dt, inv_dt = 1 / dt;
  const bool update = !world.setup_pass;
  const double kt = overlap_area_detail::kTangentialStiffnessRatio * p_.modulus;
  const double tangential_damping =
      p_.tangential_damping ? p_.damping * std::sqrt(overlap_area_detail::kTangentialStiffnessRatio) : 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    Contact& c = records[k];
    const OverlapGeometry g =
        c.touching ? overlap_area_detail::contact_overlap<Clip>(world, c, c.crossing) : OverlapGeometry{};
    if (!(g.area > 0)) {
      c.touching = false;  // touching boundaries, or a pair passed on unmeasured that came apart
      loads[k] = ContactLoad{};
      if (update) {  // the contact broke: its history goes
        c.tangential_spring = 0;
        c.old_area = 0;
      }
      continue;
    }
    const std::uint32_t i = c.i, j = c.j;
    const Vec2 ri = g.centroid - b.position[i];
    const Vec2 rj = g.centroid - b.position[j];
    const double inv_lc = overlap_area_detail::inverse_characteristic_length(ri, rj, b.radius[i], b.radius[j], b.fixed(i), b.fixed(j));
    const double root_m_e = std::sqrt(p_.modulus / (b.inv_mass[i] + b.inv_mass[j]));  // sqrt(m_eff E)
    const double elastic = p_.modulus * g.area * inv_lc;
    const double area_rate = (g.area - c.old_area) * inv_dt;
    const double damping = p_.damping * root_m_e * area_rate * inv_lc;
    const double fn = std::max(0.0, elastic + damping);
    const Vec2& n = g.normal;
    const Vec2 v_rel = (b.velocity[j] + cross(b.omega[j], rj)) - (b.velocity[i] + cross(b.omega[i], ri));
    const Vec2 t = contact_tangent(n);
    const double ct = tangential_damping * root_m_e;  // gamma sqrt(m_eff kt), kt = 2/7 E
    const double mu = b.fixed(i) || b.fixed(j) ? p_.wall_friction : p_.friction;
    const double ft = tangential_spring_force(c.tangential_spring, v_rel.dot(t), dt, kt, ct, mu * fn, update);
    if (update) c.old_area = g.area;
    const Vec2 f = fn * n + ft * t;  // on j
    c.point = g.centroid;
    c.normal = n;
    loads[k] = ContactLoad{f, -cross(ri, f), cross(rj, f)};
  }
}

template <OverlapPolygonFn Clip>
double OverlapAreaForce<Clip>::stable_timestep(const World& world) const {
  return rule_of_thumb_timestep(world, p_.modulus);
}

template <OverlapPolygonFn Clip>
double OverlapAreaForce<Clip>::stored_energy(const World& world) const {
  // Approximate: the overlap as a strip of width `chord`, F_e growing linearly with its depth.
  const double kt = overlap_area_detail::kTangentialStiffnessRatio * p_.modulus;
  double e = 0;
  for (const Contact& c : world.contacts.records()) {
    if (!c.touching) continue;
    CrossingEdges crossing = c.crossing;  // a copy: measuring the energy changes no record
    const OverlapGeometry g = overlap_area_detail::contact_overlap<Clip>(world, c, crossing);
    if (!(g.area > 0) || !(g.chord > 0)) continue;
    const Vec2 ri = g.centroid - world.bodies.position[c.i], rj = g.centroid - world.bodies.position[c.j];
    const double inv_lc =
        overlap_area_detail::inverse_characteristic_length(ri, rj, world.bodies.radius[c.i], world.bodies.radius[c.j],
                                                           world.bodies.fixed(c.i), world.bodies.fixed(c.j));
    e += 0.5 * (p_.modulus * g.area * inv_lc) * (g.area / g.chord) + 0.5 * kt * c.tangential_spring * c.tangential_spring;
  }
  return e;
}

}  // namespace polydem
