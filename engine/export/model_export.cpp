#include "model_export.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "../io/json_text.hpp"

namespace polydem {
namespace {

std::string where(const Command& c) { return c.where.file + ":" + std::to_string(c.where.line) + ": "; }

struct ModelParticle {
  long long step = 0;  // the model's convention: exists, as given, after this many steps
  Shape shape;
  NewBody body;
};

// Every particle: those placed by the stages' lines, then each source's plan, merged by step
// (sources in declaration order within a step, as the step loop calls them).
std::vector<ModelParticle> all_particles(const Simulation& sim, long long steps) {
  const World& w = sim.world();
  const ParticleStore& b = w.bodies;
  std::vector<ModelParticle> out;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    ModelParticle p;
    p.shape = w.shapes[b.shape[i]];
    p.body.position = b.position[i];
    p.body.angle = b.angle[i];
    p.body.velocity = b.velocity[i];
    p.body.omega = b.omega[i];
    p.body.density = b.mass[i] / p.shape.area;
    out.push_back(std::move(p));
  }
  std::vector<std::pair<std::size_t, PlannedInsertion>> planned;  // source index, insertion
  for (std::size_t s = 0; s < sim.sources().size(); ++s) {
    std::vector<PlannedInsertion> list;
    if (!sim.sources()[s]->plan(w, steps, list))
      throw ExportError("source " + std::to_string(s + 1) + " of the case cannot list its insertions in advance; " +
                        "export supports fill_region, particle and point_source");
    for (auto& p : list) planned.emplace_back(s, std::move(p));
  }
  std::stable_sort(planned.begin(), planned.end(),
                   [](const auto& x, const auto& y) { return x.second.step < y.second.step; });
  for (auto& [source, p] : planned) {
    // Inserted during step k, after the others were predicted to the step's end: in the model
    // it exists, at the given state, once k + 1 steps are done.
    out.push_back({p.step + 1, std::move(p.shape), p.body});
  }
  return out;
}

void write_numbers(std::ostream& out, const ExportedLaw& law) {
  for (const auto& [name, value] : law.numbers) out << ", " << json_string(name) << ": " << json_number(value);
  for (const auto& [name, value] : law.flags) out << ", " << json_string(name) << ": " << (value ? "true" : "false");
}

}  // namespace

std::size_t export_model(CaseScript& script, Simulation& sim, const ExportOptions& options, std::ostream& out) {
  long long steps = 0;
  std::optional<double> dt;
  const Command* first_run = nullptr;
  for (Command& c : script.commands) {
    if (c.type == CommandType::Print) continue;  // says something, changes nothing
    if (c.type == CommandType::Run) {
      if (dt && *dt != sim.world().dt)
        throw ExportError(where(c) + "the time step changes between runs; the model has one time step");
      dt = sim.world().dt;
      if (!(*dt > 0)) throw ExportError(where(c) + "no time step set before 'run'");
      steps += c.steps;
      if (!first_run) first_run = &c;
      continue;
    }
    if (first_run && c.type != CommandType::Timestep)
      throw ExportError(where(c) + "export needs every stage, gravity and time step before the first 'run' (" +
                        where(*first_run) + "); move this line up");
    if (first_run && c.type == CommandType::Timestep && c.timestep != *dt)
      throw ExportError(where(c) + "the time step changes between runs; the model has one time step");
    sim.execute(c, 0, nullptr);
  }
  if (!first_run) throw ExportError(script.path + ": the case has no 'run'; nothing to export");
  const World& w = sim.world();
  const ForceLaw* force = sim.force();
  std::optional<ExportedLaw> law;
  try {
    if (force) law = force->exported();
  } catch (const std::runtime_error& e) {  // a law the peers have, set in a way they do not
    throw ExportError(script.path + ": " + e.what());
  }
  if (!force)
    throw ExportError(script.path + ": the case has no 'force' line (the default is hooke with a restitution); "
                      "give 'force hooke ... damping GAMMA_N' to export it");
  if (!law)
    throw ExportError(script.path + ": the force law has no counterpart in the other codes; export a case with "
                      "'force hooke ... damping GAMMA_N' (the peers' linear spring-dashpot)");
  if (law->model == "hooke" &&
      std::none_of(law->numbers.begin(), law->numbers.end(), [](const auto& n) { return n.first == "gamma_n"; }))
    throw ExportError(script.path + ": force hooke sets its damping from 'restitution' (one damping ratio for every "
                      "pair); the other codes damp with gamma_n times the pair's reduced mass: give 'damping "
                      "GAMMA_N' instead (gamma_n = 2 zeta sqrt(kn / m_eff) for damping ratio zeta)");

  std::vector<WallPlane> walls;
  DomainLimits limits;
  for (std::size_t k = 0; k < sim.boundaries().size(); ++k)
    if (!sim.boundaries()[k]->describe(walls, limits))
      throw ExportError(script.path + ": boundary " + std::to_string(k + 1) + " has no half-plane description; "
                        "export supports box and drain");

  const std::vector<ModelParticle> particles = all_particles(sim, steps);
  if (particles.empty()) throw ExportError(script.path + ": the case makes no particles; nothing to export");

  // The domain: drain limits where given, else the floor's ends and a margin below it; above,
  // room over the highest particle.
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY, r_max = 0;
  for (const ModelParticle& p : particles) {
    x_min = std::min(x_min, p.body.position.x() - p.shape.radius);
    x_max = std::max(x_max, p.body.position.x() + p.shape.radius);
    y_min = std::min(y_min, p.body.position.y() - p.shape.radius);
    y_max = std::max(y_max, p.body.position.y() + p.shape.radius);
    r_max = std::max(r_max, p.shape.radius);
  }
  const WallPlane* floor = nullptr;
  for (const WallPlane& wall : walls)
    if (wall.name == "floor") floor = &wall;
  for (const WallPlane& wall : walls) {
    if (wall.normal.x() != 0) y_max = std::max(y_max, wall.hi);
  }
  double xlo = floor ? floor->lo : x_min - 10 * r_max;
  double xhi = floor ? floor->hi : x_max + 10 * r_max;
  if (limits.left) xlo = *limits.left;
  if (limits.right) xhi = *limits.right;
  double ylo = floor ? floor->point.y() - 5 * r_max : y_min - 10 * r_max;
  if (limits.below) ylo = *limits.below;
  const double yhi = y_max + 0.5 * (y_max - ylo);

  std::string integrator;
  for (const auto& [kind, name] : sim.pipeline())
    if (kind == "integrator") integrator = name;

  out << "{\n  \"format\": \"polydem-model\", \"version\": 1,\n";
  out << "  \"case\": " << json_string(script.path) << ",\n";
  out << "  \"timestep\": " << json_number(*dt) << ",\n";
  out << "  \"gravity\": [" << json_number(w.gravity.x()) << ", " << json_number(w.gravity.y()) << "],\n";
  out << "  \"steps\": " << steps << ",\n";
  out << "  \"domain\": {\"xlo\": " << json_number(xlo) << ", \"xhi\": " << json_number(xhi)
      << ", \"ylo\": " << json_number(ylo) << ", \"yhi\": " << json_number(yhi) << "},\n";
  out << "  \"walls\": [";
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const WallPlane& wall = walls[k];
    out << (k ? ",\n    " : "\n    ") << "{\"name\": " << json_string(wall.name) << ", \"point\": ["
        << json_number(wall.point.x()) << ", " << json_number(wall.point.y()) << "], \"normal\": ["
        << json_number(wall.normal.x()) << ", " << json_number(wall.normal.y()) << "], \"extent\": ["
        << json_number(wall.lo) << ", " << json_number(wall.hi) << "]}";
  }
  out << (walls.empty() ? "],\n" : "\n  ],\n");
  out << "  \"contact\": {\"model\": " << json_string(law->model);
  write_numbers(out, *law);
  out << "},\n";
  out << "  \"integrator\": " << json_string(integrator.empty() ? "velocity_verlet" : integrator) << ",\n";
  out << "  \"particles\": [";
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const ModelParticle& p = particles[k];
    const bool disc = p.shape.kind == ShapeKind::Disc;
    const double mass = p.body.density * p.shape.area;
    out << (k ? ",\n    " : "\n    ") << "{\"id\": " << k + 1 << ", \"step\": " << p.step
        << ", \"shape\": " << (disc ? "\"disc\"" : "\"polygon\"")
        << ", \"radius\": " << json_number(disc ? p.shape.radius : std::sqrt(p.shape.area / M_PI))
        << ", \"bounding_radius\": " << json_number(p.shape.radius) << ", \"mass\": " << json_number(mass)
        << ", \"inertia\": " << json_number(p.body.density * p.shape.second_moment)
        << ", \"x\": " << json_number(p.body.position.x()) << ", \"y\": " << json_number(p.body.position.y())
        << ", \"angle\": " << json_number(p.body.angle) << ", \"vx\": " << json_number(p.body.velocity.x())
        << ", \"vy\": " << json_number(p.body.velocity.y()) << ", \"omega\": " << json_number(p.body.omega);
    if (!disc) {
      out << ", \"corners\": [";
      for (std::size_t v = 0; v < p.shape.vertices.size(); ++v)
        out << (v ? ", [" : "[") << json_number(p.shape.vertices[v].x()) << ", "
            << json_number(p.shape.vertices[v].y()) << "]";
      out << "]";
    }
    out << "}";
  }
  out << "\n  ],\n";
  out << "  \"output\": {\"sample_every\": " << options.sample_every << ", \"floor_contacts\": "
      << (floor ? "true" : "false") << "}\n}\n";
  return particles.size();
}

}  // namespace polydem
