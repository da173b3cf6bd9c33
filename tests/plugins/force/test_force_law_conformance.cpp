// Properties every registered force law must have, checked over random disc-disc, disc-polygon
// and polygon-polygon contacts (those the law handles): Newton's third law with the torques
// balanced about any point, no force without overlap, no attractive normal force, friction
// never above mu |F_n|, and the same force magnitudes when the pair is rotated and translated.
#include <gtest/gtest.h>

#include <cmath>

#include "builtin_plugins.hpp"
#include "core/registry.hpp"
#include "core/world.hpp"
#include "geom/shape_generator.hpp"
#include "narrowphase/exhaustive/exhaustive.hpp"
#include "sched/task_system.hpp"

namespace polydem {
namespace {

constexpr double kFriction = 0.4;

struct Pose {
  Vec2 position, velocity;
  double angle, omega;
};

struct PairCase {
  ShapeKind kind_a, kind_b;
  std::vector<Vec2> corners_a, corners_b;  // polygons
  double radius_a = 0.01, radius_b = 0.01;  // discs
  Pose a, b;
};

// The contact of the pair after the law has run `rounds` times on the same configuration (so
// that the tangential spring has a history), seen in a frame turned by `turn` and shifted.
struct Outcome {
  Contact contact;
  ContactLoad load;
  Vec2 position_a, position_b;
};

Outcome evaluate(ForceLaw& law, const PairCase& pc, double turn, const Vec2& shift, int rounds) {
  World w;
  w.dt = 1e-5;
  const double c = std::cos(turn), s = std::sin(turn);
  auto add = [&](ShapeKind kind, const std::vector<Vec2>& corners, double radius, const Pose& pose) {
    NewBody body;
    body.shape = w.shapes.add(kind == ShapeKind::Disc ? make_disc(radius) : make_polygon(corners));
    body.position = rotate(pose.position, c, s) + shift;
    body.velocity = rotate(pose.velocity, c, s);
    body.angle = pose.angle + turn;
    body.omega = pose.omega;
    body.density = 2000;
    w.bodies.add(body, w.shapes, 0);
  };
  add(pc.kind_a, pc.corners_a, pc.radius_a, pc.a);
  add(pc.kind_b, pc.corners_b, pc.radius_b, pc.b);
  SerialTaskSystem tasks;
  w.corners.update(w, tasks);
  w.contacts.update({{0, 1}});
  ExhaustiveNarrowphase narrowphase;
  narrowphase.detect(w, tasks);
  for (int k = 0; k < rounds; ++k) law.compute(w, tasks);
  return {w.contacts.records()[0], w.contacts.loads()[0], w.bodies.position[0], w.bodies.position[1]};
}

std::vector<PairCase> random_cases(Rng& rng, int count) {
  std::vector<PairCase> out;
  const ShapeKind kinds[3][2] = {{ShapeKind::Disc, ShapeKind::Disc},
                                 {ShapeKind::Disc, ShapeKind::Polygon},
                                 {ShapeKind::Polygon, ShapeKind::Polygon}};
  for (int k = 0; k < count; ++k) {
    PairCase pc;
    pc.kind_a = kinds[k % 3][0];
    pc.kind_b = kinds[k % 3][1];
    pc.radius_a = rng.uniform(0.005, 0.015);
    pc.radius_b = rng.uniform(0.005, 0.015);
    pc.corners_a = roundish_polygon_corners(3 + k % 9, pc.radius_a, 1, 0.7, rng);
    pc.corners_b = roundish_polygon_corners(3 + k % 7, pc.radius_b, 1, 0.7, rng);
    const double reach = (pc.radius_a + pc.radius_b) * rng.uniform(0.7, 1.1);  // some apart, most touching
    const double t = rng.uniform(0, 2 * M_PI);
    pc.a = {Vec2(0, 0), Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(0, 6.3), rng.uniform(-50, 50)};
    pc.b = {Vec2(reach * std::cos(t), reach * std::sin(t)), Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)),
            rng.uniform(0, 6.3), rng.uniform(-50, 50)};
    out.push_back(pc);
  }
  return out;
}

std::unique_ptr<ForceLaw> build(const PluginInfo& info) {
  std::vector<std::string> words;
  for (const ParamSpec& s : info.params)
    if (s.name == "friction") words = {"friction", std::to_string(kFriction)};
  return stage_cast<ForceLaw>(info.create(ParamSet::parse(info.params, words)), info);
}

class ForceLawConformance : public testing::TestWithParam<std::string> {};

TEST_P(ForceLawConformance, Properties) {
  Registry registry;
  register_builtin_plugins(registry);
  const PluginInfo& info = registry.get(StageKind::Force, GetParam());
  Rng rng(17);
  int touching = 0, sliding = 0;
  for (const PairCase& pc : random_cases(rng, 600)) {
    auto law = build(info);
    if (!law->handles(pc.kind_a, pc.kind_b)) continue;
    const Outcome o = evaluate(*law, pc, 0, Vec2(0, 0), 5);
    const Contact& c = o.contact;
    const ContactLoad& l = o.load;
    if (!c.touching) {
      EXPECT_EQ(l.force, Vec2(0, 0));
      EXPECT_EQ(l.torque_i, 0.0);
      EXPECT_EQ(l.torque_j, 0.0);
      continue;
    }
    ++touching;
    const double scale = l.force.norm() * 0.05 + 1e-300;
    // Newton's third law holds by construction (i receives -force); the torques must then balance
    // about any point: arbitrary pivots here.
    for (const Vec2& pivot : {Vec2(0, 0), Vec2(0.3, -0.7), Vec2(-2, 5)}) {
      const double total = l.torque_i + l.torque_j + cross(o.position_a - pivot, Vec2(-l.force)) +
                           cross(o.position_b - pivot, l.force);
      EXPECT_NEAR(total, 0.0, 1e-12 * scale * (1 + (o.position_a - pivot).norm())) << info.name;
    }
    const double fn = l.force.dot(c.normal);
    EXPECT_GE(fn, 0.0) << info.name << ": attractive normal force";
    const double ft = (l.force - fn * c.normal).norm();
    EXPECT_LE(ft, kFriction * fn * (1 + 1e-12) + 1e-300) << info.name << ": friction above mu F_n";
    sliding += fn > 0 && ft > 0.999 * kFriction * fn;
    // Frame invariance: turned and shifted, the same magnitudes.
    const Outcome r = evaluate(*build(info), pc, 1.1, Vec2(3.5, -2.25), 5);
    ASSERT_TRUE(r.contact.touching) << info.name;
    EXPECT_NEAR(r.load.force.norm(), l.force.norm(), 1e-9 * l.force.norm()) << info.name;
    EXPECT_NEAR(r.load.torque_i, l.torque_i, 1e-9 * (std::abs(l.torque_i) + scale * 0.01)) << info.name;
    EXPECT_NEAR(r.load.torque_j, l.torque_j, 1e-9 * (std::abs(l.torque_j) + scale * 0.01)) << info.name;
  }
  EXPECT_GT(touching, 100) << info.name << " was exercised on too few contacts";
  EXPECT_GT(sliding, 20) << info.name << ": the friction cap was hardly reached, so it was hardly tested";
}

std::vector<std::string> force_law_names() {
  Registry registry;
  register_builtin_plugins(registry);
  std::vector<std::string> names;
  for (const PluginInfo* p : registry.of_kind(StageKind::Force)) names.push_back(p->name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryForceLaw, ForceLawConformance, testing::ValuesIn(force_law_names()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace polydem
