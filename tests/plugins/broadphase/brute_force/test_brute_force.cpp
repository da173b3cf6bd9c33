// brute_force against the definition of its output: every pair with overlapping boxes, at least
// one body mobile, sorted, each once; computed here by a plain double loop.
#include "broadphase/brute_force/brute_force.hpp"

#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "geom/bounding_box.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

TEST(BruteForce, FindsExactlyTheOverlappingBoxes) {
  World w;
  Rng rng(7);
  // A fixed floor slab and many discs of mixed sizes, some touching, some not.
  NewBody slab;
  slab.shape = w.shapes.add(make_polygon({Vec2(-1, -0.1), Vec2(1, -0.1), Vec2(1, 0), Vec2(-1, 0)}));
  slab.position = Vec2(0, -0.05);
  slab.fixed = true;
  w.bodies.add(slab, w.shapes, 0);
  w.bodies.add(slab, w.shapes, 0);  // a second fixed body overlapping the first: never a pair
  for (int k = 0; k < 400; ++k) test::add_disc(w, rng.uniform(0.005, 0.02), Vec2(rng.uniform(-1, 1), rng.uniform(-0.02, 0.5)));
  for (unsigned threads : {1u, 3u}) {
    ThreadPoolTaskSystem tasks(threads);
    w.corners.update(w, tasks);
    BruteForceBroadphase broadphase;
    PairList pairs;
    broadphase.find_pairs(w, tasks, pairs);
    PairList expected;
    for (std::uint32_t i = 0; i < w.bodies.size(); ++i)
      for (std::uint32_t j = i + 1; j < w.bodies.size(); ++j) {
        if (w.bodies.fixed(i) && w.bodies.fixed(j)) continue;
        const Box a = bounding_box(w.shapes[w.bodies.shape[i]], w.bodies.position[i], w.bodies.angle[i]);
        const Box b = bounding_box(w.shapes[w.bodies.shape[j]], w.bodies.position[j], w.bodies.angle[j]);
        if (overlap(a, b)) expected.push_back({i, j});
      }
    EXPECT_GT(expected.size(), 100u);
    EXPECT_EQ(pairs, expected) << threads << " threads";
  }
}

TEST(BoundingBox, RotatedPolygonBoxIsTight) {
  const Shape square = make_polygon({Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)});
  const Box b = bounding_box(square, Vec2(3, 4), M_PI / 4);
  EXPECT_NEAR(b.lo.x(), 3 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.hi.y(), 4 + std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace polydem
