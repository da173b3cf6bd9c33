// The fast broadphases against brute_force, step by step: bodies of mixed sizes and shapes
// (discs, polygons, fixed walls) wander at random for thousands of steps while new ones are
// inserted, old ones removed and all put in a new order; the pair lists must be identical at
// every step (with a skin: a superset, and no pair farther apart than the skin allows).
#include <gtest/gtest.h>

#include <algorithm>

#include "broadphase/brute_force/brute_force.hpp"
#include "broadphase/cell_list/cell_list.hpp"
#include "broadphase/sweep_and_prune/sweep_and_prune.hpp"
#include "geom/shape_generator.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

void add_random_body(World& w, Rng& rng) {
  NewBody body;
  const double r = rng.uniform(0.004, 0.03);  // a wide size mix
  body.shape = rng.uniform() < 0.5 ? w.shapes.add(make_disc(r))
                                   : w.shapes.add(make_polygon(roundish_polygon_corners(7, r, 0.7, 0.5, rng)));
  body.position = Vec2(rng.uniform(0, 1), rng.uniform(0, 1));
  body.angle = rng.uniform(0, 6.3);
  w.bodies.add(body, w.shapes, 0);
}

// Two fixed walls, overlapping each other (never a pair), and 300 bodies.
void fill_world(World& w, Rng& rng) {
  for (const auto& [lo, hi] : {std::pair{Vec2(-0.1, -0.1), Vec2(1.1, 0)}, std::pair{Vec2(-0.1, -0.1), Vec2(0, 1.1)}}) {
    NewBody wall;
    Vec2 centroid;
    wall.shape = w.shapes.add(make_polygon({lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}, &centroid));
    wall.position = centroid;
    wall.fixed = true;
    w.bodies.add(wall, w.shapes, 0);
  }
  for (int k = 0; k < 300; ++k) add_random_body(w, rng);
}

// Puts the mobile bodies in a random order (walls stay first), as the spatial sort renumbers.
void shuffle_bodies(World& w, Rng& rng) {
  std::vector<std::uint32_t> order(w.bodies.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  for (std::size_t k = order.size() - 1; k > 2; --k)
    std::swap(order[k], order[2 + static_cast<std::size_t>(rng.uniform() * static_cast<double>(k - 1))]);
  w.reorder_bodies(order);
}

// With skin > 0 the fast set must hold every pair brute_force finds, and only pairs whose boxes
// grown by twice the skin overlap (each body is inside its box grown at the last sort).
void check_against_brute_force(Broadphase& fast, unsigned threads, int steps, double skin = 0) {
  World w;
  Rng rng(31);
  fill_world(w, rng);
  ThreadPoolTaskSystem tasks(threads);
  BruteForceBroadphase reference;
  PairList expected, got;
  std::size_t most = 0;
  for (int step = 0; step < steps; ++step) {
    ParticleStore& b = w.bodies;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (b.fixed(i)) continue;
      // Small random moves (a few percent of a particle) as in a time step, turning too.
      b.position[i] += Vec2(rng.uniform(-0.002, 0.002), rng.uniform(-0.002, 0.002));
      b.position[i] = b.position[i].cwiseMax(Vec2(-0.05, -0.05)).cwiseMin(Vec2(1.05, 1.05));
      b.angle[i] += rng.uniform(-0.05, 0.05);
    }
    if (step % 7 == 3) add_random_body(w, rng);
    if (step % 11 == 5) add_random_body(w, rng), add_random_body(w, rng);
    if (step % 97 == 50) {
      std::vector<char> doomed(b.size(), 0);
      for (int k = 0; k < 5; ++k) doomed[2 + static_cast<std::size_t>(rng.uniform() * (b.size() - 2))] = 1;
      w.remove_bodies(doomed);
    }
    if (step % 13 == 6) {
      shuffle_bodies(w, rng);
      if (step % 2 == 0) add_random_body(w, rng);  // one arrives after the renumbering
    }
    if (step % 29 == 10) shuffle_bodies(w, rng), shuffle_bodies(w, rng);  // two renumberings in one step
    w.corners.update(w, tasks);
    reference.find_pairs(w, tasks, expected);
    fast.find_pairs(w, tasks, got);
    if (skin == 0) {
      ASSERT_EQ(got, expected) << "step " << step << ", " << b.size() << " bodies";
    } else {
      ASSERT_TRUE(std::includes(got.begin(), got.end(), expected.begin(), expected.end())) << "step " << step;
      const Vec2 grow(2 * skin, 2 * skin);
      const std::vector<Box>& tight = w.corners.boxes();
      for (const Pair& p : got)
        ASSERT_TRUE(overlap({tight[p.i].lo - grow, tight[p.i].hi + grow}, {tight[p.j].lo - grow, tight[p.j].hi + grow}))
            << "step " << step << ": " << p.i << ", " << p.j << " are farther apart than the skin allows";
    }
    most = std::max(most, expected.size());
  }
  EXPECT_GT(most, 200u) << "too few pairs to mean anything";
}

TEST(SweepAndPrune, SamePairsAsBruteForceEveryStep) {
  for (unsigned threads : {1u, 2u}) {
    SweepAndPruneBroadphase sap;
    check_against_brute_force(sap, threads, 3000);
  }
}

// With a skin the sort is skipped while no box leaves its margin, also across renumberings,
// which the sweep follows by renaming what it holds: the set must stay complete.
TEST(SweepAndPrune, WithASkinFollowsRenumberings) {
  SweepAndPruneBroadphase sap(0.004);
  check_against_brute_force(sap, 2, 3000, 0.004);
}

// A renumbering moves no body: the sweep renames the pairs it holds instead of sorting boxes
// grown afresh, which would give another superset (bodies have moved inside their margins since
// the boxes were grown).
TEST(SweepAndPrune, RenamesItsPairsAcrossARenumbering) {
  World w;
  Rng rng(33);
  fill_world(w, rng);
  ThreadPoolTaskSystem tasks(1);
  SweepAndPruneBroadphase sap(0.004);
  PairList scratch;
  w.corners.update(w, tasks);
  const PairList grown = *sap.current_pairs(w, tasks, scratch).pairs;
  ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!b.fixed(i)) b.position[i] += Vec2(rng.uniform(-0.003, 0.003), rng.uniform(-0.003, 0.003));
  w.corners.update(w, tasks);
  const Broadphase::Found moved = sap.current_pairs(w, tasks, scratch);
  ASSERT_FALSE(moved.changed) << "every body stays inside its margin";
  shuffle_bodies(w, rng);
  w.corners.update(w, tasks);
  const Broadphase::Found renamed = sap.current_pairs(w, tasks, scratch);
  EXPECT_TRUE(renamed.changed) << "the pairs' numbers changed";
  const std::vector<std::uint32_t>& map = b.last_renumbering();
  PairList expected;
  for (const Pair& p : grown) expected.push_back({std::min(map[p.i], map[p.j]), std::max(map[p.i], map[p.j])});
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(*renamed.pairs, expected);
  SweepAndPruneBroadphase fresh(0.004);
  EXPECT_NE(*fresh.current_pairs(w, tasks, scratch).pairs, expected) << "a rebuild would give the same: no test";
}

// The posing pass's box check (boxes_posed) stands in for the serial one: two sweeps with a
// skin, one told of every posed range (in scrambled order, as threads would tell it), one not,
// give the same pairs and the same `changed` at every step; an unchanged set is the last one;
// and both the skipped and the sorted steps happen.
TEST(SweepAndPrune, BoxesCheckedWhilePosedGiveTheSamePairs) {
  World w;
  Rng rng(32);
  fill_world(w, rng);
  ThreadPoolTaskSystem tasks(1);
  SweepAndPruneBroadphase told(0.004), untold(0.004);
  PairList scratch, last;
  int skipped = 0, sorted = 0;
  for (int step = 0; step < 600; ++step) {
    ParticleStore& b = w.bodies;
    if (step % 3 == 0) {
      for (std::size_t i = 0; i < b.size(); ++i)
        if (!b.fixed(i)) b.position[i] += Vec2(rng.uniform(-0.003, 0.003), rng.uniform(-0.003, 0.003));
    }
    if (step % 50 == 7) add_random_body(w, rng);
    w.corners.update(w, tasks);
    for (std::size_t end = b.size(); end > 0; end -= std::min<std::size_t>(end, 37))
      told.boxes_posed(w, end - std::min<std::size_t>(end, 37), end);
    const Broadphase::Found a = told.current_pairs(w, tasks, scratch);
    const Broadphase::Found c = untold.current_pairs(w, tasks, scratch);
    ASSERT_EQ(*a.pairs, *c.pairs) << "step " << step;
    ASSERT_EQ(a.changed, c.changed) << "step " << step;
    if (!a.changed) {
      ASSERT_EQ(*a.pairs, last) << "step " << step;
    }
    (a.changed ? sorted : skipped) += 1;
    last = *a.pairs;
  }
  EXPECT_GT(skipped, 100);
  EXPECT_GT(sorted, 100);
}

TEST(CellList, SamePairsAsBruteForceEveryStep) {
  CellListBroadphase automatic{std::nullopt};
  check_against_brute_force(automatic, 2, 1000);
  CellListBroadphase tiny{0.003};  // smaller than every body: each spans many cells
  check_against_brute_force(tiny, 1, 200);
}

}  // namespace
}  // namespace polydem
