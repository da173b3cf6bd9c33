#include "core/registry.hpp"
#include "hooke.hpp"

namespace polydem {

void register_hooke(Registry& registry) {
  PluginInfo info{StageKind::Force, "hooke",
                  "linear spring-dashpot with Coulomb friction and a tangential spring (LIGGGHTS "
                  "hooke/stiffness, tangential history, limitForce on)",
                  {}, nullptr};
  info.params = {
      {"kn", ParamType::Real, "1e5", "N/m^2", "normal stiffness (force per unit depth per overlap)", {}, 0.0, {}, true},
      {"kt", ParamType::Real, "", "N/m^2", "tangential stiffness; default 2/7 kn", {}, 0.0, {}},
      {"restitution", ParamType::Real, "0.5", "", "restitution of a binary collision; sets the damping per pair", {}, 0.0, 1.0},
      {"damping", ParamType::Real, "", "1/s", "gamma_n, times the reduced mass (instead of restitution)", {}, 0.0, {}},
      {"tangential_damping", ParamType::Flag, "yes", "", "damp the tangential motion with the normal coefficient", {}, {}, {}},
      {"friction", ParamType::Real, "0.5", "", "Coulomb friction coefficient mu", {}, 0.0, {}},
      {"wall_friction", ParamType::Real, "", "", "mu against a fixed body (floor, walls, fixed particles); default friction", {}, 0.0, {}},
  };
  info.create = [](const ParamSet& p) {
    if (p.given("restitution") && p.given("damping"))
      throw ParamError("damping", "give either 'restitution' or 'damping', not both");
    HookeParameters h;
    h.kn = p.real("kn");
    h.kt = p.has("kt") ? p.real("kt") : 2.0 / 7.0 * h.kn;
    if (p.has("damping")) h.gamma_n = p.real("damping");
    else h.damping_ratio = damping_ratio_for_restitution(p.real("restitution"));
    h.tangential_damping = p.flag("tangential_damping");
    h.friction = p.real("friction");
    h.wall_friction = p.has("wall_friction") ? p.real("wall_friction") : h.friction;
    return std::make_unique<HookeForce>(h);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
