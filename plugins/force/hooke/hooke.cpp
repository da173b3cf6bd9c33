#include "hooke.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/params.hpp"
#include "core/world.hpp"
#include "force/common/stable_timestep.hpp"
#include "force/common/tangential_spring.hpp"

namespace polydem {

double clipped_restitution(double zeta) {
  if (zeta <= 0) return 1;
  return std::exp(-zeta * (M_PI - 2 * std::asin(zeta)) / std::sqrt(1 - zeta * zeta));
}

double damping_ratio_for_restitution(double e) {
  const double e_min = std::exp(-2.0);  // the limit zeta -> 1
  if (!(e > e_min) || e > 1)
    throw ParamError("restitution", "'restitution' must be in (" + std::to_string(e_min) +
                                        ", 1] for a clipped linear dashpot; for stronger damping give "
                                        "'damping' (gamma_n, 1/s) instead");
  if (e == 1) return 0;  // exactly undamped, so that energy is conserved
  double lo = 0, hi = 1;  // clipped_restitution falls from 1 to e_min on [0, 1)
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (clipped_restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void HookeForce::compute_range(World& world, std::size_t begin, std::size_t end) {
  const ParticleStore& b = world.bodies;
  std::vector<Contact>& records = world.contacts.records();
  std::vector<ContactLoad>& loads = world.contacts.loads();
  const double dt = world.dt;
  const bool update_history = !world.setup_pass;
  for (std::size_t k = begin; k < end; ++k) {
    Contact& c = records[k];
    if (!c.touching) {
      loads[k] = ContactLoad{};
      if (update_history) c.tangential_spring = 0;  // the contact broke
      continue;
    }
    const std::uint32_t i = c.i, j = c.j;
    const auto kind = [&](std::uint32_t body) { return world.corners.polygon(body) ? ShapeKind::Polygon : ShapeKind::Disc; };
    if (!handles(kind(i), kind(j)))
      throw std::runtime_error("force hooke models disc contacts (disc-disc, disc-polygon); polygon pairs "
                               "overlap by area: use force overlap_area");
    const Vec2& n = c.normal;
    const double overlap = -c.distance;
    const Vec2 ri = c.point - b.position[i];
    const Vec2 rj = c.point - b.position[j];
    const Vec2 v_rel = (b.velocity[j] + cross(b.omega[j], rj)) - (b.velocity[i] + cross(b.omega[i], ri));
    const double vn = v_rel.dot(n);
    const double reduced_mass = 1.0 / (b.inv_mass[i] + b.inv_mass[j]);
    const double cn = p_.gamma_n >= 0 ? p_.gamma_n * reduced_mass
                                      : 2 * p_.damping_ratio * std::sqrt(p_.kn * reduced_mass);
    const double fn = std::max(0.0, p_.kn * overlap - cn * vn);

    const Vec2 t = contact_tangent(n);
    const double ct = p_.tangential_damping ? cn : 0.0;
    const double mu = b.fixed(i) || b.fixed(j) ? p_.wall_friction : p_.friction;
    const double ft = tangential_spring_force(c.tangential_spring, v_rel.dot(t), dt, p_.kt, ct, mu * fn, update_history);
    const Vec2 f = fn * n + ft * t;  // on j
    loads[k] = ContactLoad{f, -cross(ri, f), cross(rj, f)};
  }
}

std::optional<ExportedLaw> HookeForce::exported() const {
  // The translators give the walls the grains' coefficient (one material in every peer).
  if (p_.wall_friction != p_.friction)
    throw std::runtime_error("force hooke: wall_friction differs from friction, and the exported model has one "
                             "friction for grains and walls; export the case without wall_friction");
  ExportedLaw law{"hooke", {{"kn", p_.kn}, {"kt", p_.kt}, {"friction", p_.friction}},
                  {{"tangential_damping", p_.tangential_damping}}};
  // Exactly one of the two damping forms, so a reader cannot take the wrong one.
  if (p_.gamma_n >= 0) law.numbers.emplace_back("gamma_n", p_.gamma_n);
  else law.numbers.emplace_back("damping_ratio", p_.damping_ratio);
  return law;
}

double HookeForce::stable_timestep(const World& world) const {
  return rule_of_thumb_timestep(world, p_.kn);
}

double HookeForce::stored_energy(const World& world) const {
  double e = 0;
  for (const Contact& c : world.contacts.records()) {
    if (!c.touching) continue;
    e += 0.5 * p_.kn * c.distance * c.distance + 0.5 * p_.kt * c.tangential_spring * c.tangential_spring;
  }
  return e;
}

}  // namespace polydem
