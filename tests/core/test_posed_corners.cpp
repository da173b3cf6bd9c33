// Posed corners against their definition (each corner of the body's Shape, turned by its angle
// and moved to its position), with a pose kept while bodies are poured in one by one and
// renumbered by a spatial sort: the corners it keeps in its own frame must follow the store.
#include "core/posed_corners.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/spatial_order.hpp"
#include "core/world.hpp"
#include "sched/task_system.hpp"
#include "support/posed_polygon.hpp"

namespace polydem {
namespace {

// Every body's corners as the definition gives them (libm's sin and cos: within a few ulps of
// the engine's sin_cos, so compared to 1e-15 m on bodies of centimetres).
void expect_posed_as_defined(const World& w, const PosedCorners& posed, const std::string& what) {
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const std::vector<Vec2>& local = w.shapes[b.shape[i]].vertices;
    ASSERT_EQ(posed.count(i), static_cast<int>(local.size())) << what << ", body " << i;
    const test::Posed expected = test::place(local, b.position[i], b.angle[i]);
    for (std::size_t k = 0; k < local.size(); ++k)
      EXPECT_NEAR((posed.of(i)[k] - expected.corners[k]).norm(), 0.0, 1e-15) << what << ", body " << i << " corner " << k;
  }
}

TEST(PosedCorners, FollowTheStoreAsBodiesArriveAndAreRenumbered) {
  World w;
  SerialTaskSystem tasks;
  PosedCorners kept;  // posed after every arrival, as the engine's step does during a pour
  for (int n = 0; n < 40; ++n) {
    NewBody body;
    body.position = Vec2(0.3 - 0.013 * n, 0.01 * (n % 7));
    body.angle = 0.37 * n;
    if (n % 5 == 4) {
      body.shape = w.shapes.add(make_disc(0.004));
    } else {
      // each its own shape
      body.shape = w.shapes.add(make_polygon(test::regular_polygon(3 + n % 6, 0.004 + 0.0001 * n, {0, 0}, 0.1 * n)));
    }
    w.bodies.add(body, w.shapes, 0);
    kept.update(w, tasks);
    if (n % 9 == 0) expect_posed_as_defined(w, kept, "after " + std::to_string(n + 1) + " arrivals");
  }
  expect_posed_as_defined(w, kept, "after the pour");
  sort_spatially(w);  // renumbers the bodies (and their shapes): the kept pose must start afresh
  ASSERT_NE(w.bodies.id[0], 0) << "the sort must have moved the first body for this to test anything";
  kept.update(w, tasks);
  expect_posed_as_defined(w, kept, "after the sort");
  PosedCorners fresh;
  fresh.update(w, tasks);
  for (std::size_t i = 0; i < w.bodies.size(); ++i)
    for (int k = 0; k < fresh.count(i); ++k) EXPECT_EQ(kept.of(i)[k], fresh.of(i)[k]) << "body " << i;
}

}  // namespace
}  // namespace polydem
