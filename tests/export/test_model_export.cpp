// polydem export: the model must describe what a run actually does. The reference is the run
// itself: with no forces, every particle flies straight from its insertion state, so the run's
// final positions follow from the exported insertion steps and states alone.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "export/model_export.hpp"
#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

struct Exported {
  std::string json;
  std::size_t count = 0;
};

Exported export_text(const std::string& text) {
  Registry registry;
  register_builtin_plugins(registry);
  CaseScript script = read_case_text(text, "export.case", {}, registry);
  SerialTaskSystem tasks;
  Simulation sim(registry, tasks);
  sim.warn = sim.inform = [](const std::string&) {};
  std::ostringstream out;
  Exported e;
  e.count = export_model(script, sim, {}, out);
  e.json = out.str();
  return e;
}

struct ModelParticle {
  long long step;
  double x, y, vx, vy, mass;
};

// The particle lines of the model, in order (one particle per line, as export writes them).
std::vector<ModelParticle> particles_of(const std::string& json) {
  const std::regex line(R"re(\{"id": \d+, "step": (\d+), .*"mass": ([^,]+), .*"x": ([^,]+), "y": ([^,]+), "angle": [^,]+, "vx": ([^,]+), "vy": ([^,]+),)re");
  std::vector<ModelParticle> out;
  std::istringstream in(json);
  for (std::string text; std::getline(in, text);) {
    std::smatch m;
    if (!std::regex_search(text, m, line)) continue;
    out.push_back({std::stoll(m[1]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]), std::stod(m[6]),
                   std::stod(m[2])});
  }
  return out;
}

// A point source pouring sideways-spread discs without gravity: far enough apart never to touch.
const char* const kPour = R"(timestep 1e-3
gravity 0 0
boundary box xlo -1 xhi 1 ylo 0 yhi 1 side_walls no
source point_source x 0 y 0.5 spread 0.002 rate 37 count 12 vy -1 radii 0.004,0.006 seed 7 density 2000
force hooke kn 1e5 damping 10
integrator velocity_verlet
run 400
)";

TEST(ModelExport, PouredParticlesMatchTheRunThatPoursThem) {
  const Exported e = export_text(kPour);
  const std::vector<ModelParticle> model = particles_of(e.json);
  ASSERT_EQ(model.size(), 12u);
  ASSERT_EQ(e.count, 12u);
  auto run = test::run_case(kPour);
  const ParticleStore& b = run->world().bodies;
  const std::vector<std::size_t> order = mobile_in_id_order(b);
  ASSERT_EQ(order.size(), model.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    // Free flight from the state the model gives, for the steps after insertion.
    const double flight = static_cast<double>(400 - model[k].step) * 1e-3;
    EXPECT_NEAR(b.position[i].x(), model[k].x + model[k].vx * flight, 1e-12) << "particle " << k;
    EXPECT_NEAR(b.position[i].y(), model[k].y + model[k].vy * flight, 1e-12) << "particle " << k;
    EXPECT_DOUBLE_EQ(b.mass[i], model[k].mass);
    if (k > 0) {
      EXPECT_GE(model[k].step, model[k - 1].step);
    }
  }
  // Particle k is due at k / 37 s: the first before the run, the next ones at their step.
  EXPECT_EQ(model[0].step, 0);
  // Particle 1 is due at 1/37 = 0.02703 s: step 28 starts at t = 0.028, the first at or after
  // that, inserts it, so in the model it exists once 29 steps are done.
  EXPECT_EQ(model[1].step, 29);
}

TEST(ModelExport, DescribesWallsLawAndClock) {
  const Exported e = export_text(kPour);
  EXPECT_NE(e.json.find("\"timestep\": 0.001"), std::string::npos);
  EXPECT_NE(e.json.find("\"steps\": 400"), std::string::npos);
  EXPECT_NE(e.json.find("{\"name\": \"floor\", \"point\": [-1, 0], \"normal\": [0, 1]"), std::string::npos);
  EXPECT_NE(e.json.find("\"model\": \"hooke\", \"kn\": 1e+05"), std::string::npos);
  EXPECT_NE(e.json.find("\"gamma_n\": 10"), std::string::npos);
}

void expect_refused(const std::string& text, const std::string& words) {
  try {
    export_text(text);
    ADD_FAILURE() << "exported without complaint; expected: " << words;
  } catch (const ExportError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ModelExport, RefusesWhatThePeersCannotRunWithTheFix) {
  std::string restitution = kPour;
  restitution.replace(restitution.find("damping 10"), 10, "restitution 0.5");
  expect_refused(restitution, "give 'damping GAMMA_N' instead");
  std::string area = kPour;
  area.replace(area.find("force hooke kn 1e5 damping 10"), 29, "force overlap_area modulus 1e7");
  expect_refused(area, "no counterpart");
  std::string wall = kPour;
  wall.replace(wall.find("damping 10"), 10, "damping 10 wall_friction 0.1");
  expect_refused(wall, "one friction for grains and walls");
  std::string rain = kPour;
  const std::size_t line = rain.find("source point_source");
  rain.replace(line, rain.find('\n', line) - line, "source rain xlo -0.5 xhi 0.5 y 0.5 count 12 per_layer 1 period 0.1");
  expect_refused(rain, "cannot list its insertions");
  expect_refused(std::string(kPour) + "gravity 0 -9.81\nrun 10\n", "move this line up");
}

}  // namespace
}  // namespace polydem
