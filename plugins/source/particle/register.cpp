#include "core/registry.hpp"
#include "particle.hpp"

namespace polydem {

void register_particle(Registry& registry) {
  PluginInfo info{StageKind::Source, "particle",
                  "one particle at a given position and velocity (LAMMPS create_atoms single)", {}, nullptr};
  info.params = {
      {"x", ParamType::Real, std::nullopt, "m", "centre, x", {}, {}, {}},
      {"y", ParamType::Real, std::nullopt, "m", "centre, y", {}, {}, {}},
      {"angle", ParamType::Real, "0", "rad", "orientation", {}, {}, {}},
      {"vx", ParamType::Real, "0", "m/s", "velocity, x", {}, {}, {}},
      {"vy", ParamType::Real, "0", "m/s", "velocity, y", {}, {}, {}},
      {"omega", ParamType::Real, "0", "rad/s", "angular velocity (counter-clockwise positive)", {}, {}, {}},
  };
  info.params.push_back({"radius", ParamType::Real, std::nullopt, "m",
                         "disc radius, or the radius of the circle a polygon's corners lie on", {}, 0.0, {}, true});
  // The shared shape keys, without the mix's radii and fractions.
  for (ParamSpec& spec : particle_mix_params())
    if (spec.name != "fractions" && spec.name != "radii") info.params.push_back(std::move(spec));
  info.create = [](const ParamSet& p) {
    ParticleParameters s;
    s.position = Vec2(p.real("x"), p.real("y"));
    s.angle = p.real("angle");
    s.velocity = Vec2(p.real("vx"), p.real("vy"));
    s.omega = p.real("omega");
    s.radius = p.real("radius");
    s.shape = shape_recipe_from(p);
    s.density = p.real("density");
    s.seed = static_cast<std::uint64_t>(p.integer("seed"));
    return std::make_unique<ParticleSource>(s);
  };
  registry.add(std::move(info));
}

}  // namespace polydem
