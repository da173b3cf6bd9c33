#pragma once
// force hooke: linear spring-dashpot normal force and Coulomb friction with a tangential spring,
// the contact of LIGGGHTS `model hooke/stiffness tangential history` with `limitForce on`
// (and LAMMPS gran/hooke/history, YADE's Cundall-Strack FrictPhys):
//
//   F_n = max(0, kn * delta - c_n * v_n)            delta = overlap, v_n = separation speed
//   xi  += v_t * dt                                  tangential spring: a stretch along the tangent
//   F_t = -kt * xi - c_t * v_t,  |F_t| <= mu * F_n   on slip the spring is cut back to the cap
//                                                    (mu: wall_friction against a fixed body)
//
// The damping c_n is either `damping` (gamma_n, 1/s) times the pair's reduced mass, as in
// LIGGGHTS hooke/stiffness, or derived per pair from `restitution` so that a binary collision
// rebounds with exactly that coefficient *under the clipped law*: clipping the attractive tail
// makes the textbook exp(-zeta pi / sqrt(1 - zeta^2)) wrong; the exact value for the clipped
// law is exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2)), and that is what we invert.
#include "core/stages.hpp"

namespace polydem {

struct HookeParameters {
  double kn = 1e5;           // N/m per unit depth
  double kt = 1e5 * 2 / 7;   // N/m per unit depth
  double damping_ratio = 0;  // zeta, when set from a restitution coefficient
  double gamma_n = -1;       // 1/s, LIGGGHTS-style; < 0 when the ratio is used instead
  bool tangential_damping = true;
  double friction = 0.5;
  double wall_friction = 0.5;  // mu against a fixed body (floor, walls); the case's default: friction
};

// Restitution of a binary collision under the clipped linear law for damping ratio zeta < 1.
double clipped_restitution(double damping_ratio);
// Its inverse; throws ParamError("restitution", ...) below the reachable minimum e^-2.
double damping_ratio_for_restitution(double restitution);

class HookeForce final : public ForceLaw {
 public:
  explicit HookeForce(const HookeParameters& p) : p_(p) {}
  void compute_range(World& world, std::size_t begin, std::size_t end) override;
  double stable_timestep(const World& world) const override;
  double stored_energy(const World& world) const override;
  // Discs with discs or polygons; polygon pairs overlap by area, not by depth.
  bool handles(ShapeKind a, ShapeKind b) const override {
    return a == ShapeKind::Disc || b == ShapeKind::Disc;
  }
  const HookeParameters& parameters() const { return p_; }
  std::optional<ExportedLaw> exported() const override;

 private:
  HookeParameters p_;
};

}  // namespace polydem
