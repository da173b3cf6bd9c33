#include "overlap_area.hpp"

#include "overlap_area_impl.hpp"

namespace polydem {

template class OverlapAreaForce<&clip_overlap>;

PluginInfo overlap_area_plugin_info(const char* name, const char* summary,
                                    std::unique_ptr<Stage> (*make)(const OverlapAreaParameters&)) {
  PluginInfo info{StageKind::Force, name, summary, {}, nullptr};
  info.params = {
      {"modulus", ParamType::Real, "1e7", "N/m^2", "2D elastic modulus E (F_e = E A / L_c, per unit depth)", {}, 0.0, {}, true},
      {"damping", ParamType::Real, "0.2", "", "gamma: F_d = gamma sqrt(m_eff E) (dA/dt) / L_c", {}, 0.0, {}},
      {"friction", ParamType::Real, "0.5", "", "Coulomb friction coefficient mu", {}, 0.0, {}},
      {"wall_friction", ParamType::Real, "", "", "mu against a fixed body (floor, walls, fixed particles); default friction", {}, 0.0, {}},
      {"tangential_damping", ParamType::Flag, "yes", "", "viscous tangential term gamma sqrt(m_eff kt)", {}, {}, {}},
  };
  info.create = [make](const ParamSet& p) {
    OverlapAreaParameters o;
    o.modulus = p.real("modulus");
    o.damping = p.real("damping");
    o.friction = p.real("friction");
    o.wall_friction = p.has("wall_friction") ? p.real("wall_friction") : o.friction;
    o.tangential_damping = p.flag("tangential_damping");
    return make(o);
  };
  return info;
}

}  // namespace polydem
