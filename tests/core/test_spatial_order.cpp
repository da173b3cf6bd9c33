// Spatial sorting: the order against one built here from its definition, the locality it buys
// on a shuffled grid, and the store's permutation (every array moved with its body, a bad order
// refused).
#include "core/spatial_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/world.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

// The order from its definition: walls as they were, then particles by the strip (one largest
// diameter, 0.012, across the short side) and their cell along it, then present index.
std::vector<std::uint32_t> order_by_definition(const ParticleStore& b) {
  Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!b.fixed(i)) lo = lo.cwiseMin(b.position[i]), hi = hi.cwiseMax(b.position[i]);
  const bool rows = hi.x() - lo.x() >= hi.y() - lo.y();
  std::vector<std::uint32_t> walls, particles;
  for (std::uint32_t i = 0; i < b.size(); ++i) (b.fixed(i) ? walls : particles).push_back(i);
  const auto key = [&](std::uint32_t i) {
    const Vec2 at = (b.position[i] - lo) / 0.012;
    const double strip = std::floor(rows ? at.y() : at.x()), place = std::floor(rows ? at.x() : at.y());
    return std::pair{strip, place};
  };
  std::stable_sort(particles.begin(), particles.end(), [&](auto p, auto q) { return key(p) < key(q); });
  walls.insert(walls.end(), particles.begin(), particles.end());
  return walls;
}

TEST(SpatialOrder, WallsFirstThenParticlesStripByStrip) {
  for (const Vec2& extent : {Vec2(1.0, 0.4), Vec2(0.3, 0.8)}) {  // rows, then columns
    World w;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    NewBody wall;
    wall.shape = w.shapes.add(make_polygon({{-1, -0.1}, {1, -0.1}, {1, 0}, {-1, 0}}));
    wall.fixed = true;
    // Walls among the particles, as when a boundary is declared after a source.
    for (int k = 0; k < 300; ++k) {
      if (k % 97 == 5) w.bodies.add(wall, w.shapes, 0);
      test::add_disc(w, k % 3 ? 0.004 : 0.006, Vec2(extent.x() * u(rng) - 0.3, extent.y() * u(rng) + 0.2));
    }
    const std::vector<std::uint32_t> expected = order_by_definition(w.bodies);
    ASSERT_EQ(expected.size(), 304u);
    EXPECT_TRUE(w.bodies.fixed(expected[3]) && !w.bodies.fixed(expected[4]));
    EXPECT_EQ(spatial_order(w.bodies), expected) << extent.transpose();
  }
}

// A 60 x 60 grid of touching discs stored in random order: after the sort, grid neighbours lie
// next to each other or a row (60) apart in the store, where before they lay a third of the
// store apart.
TEST(SpatialOrder, NeighboursEndUpNearInTheStore) {
  World w;
  constexpr int kSide = 60;
  std::vector<int> cells(kSide * kSide);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), std::mt19937(7));
  for (int c : cells) test::add_disc(w, 0.005, Vec2(0.01 * (c % kSide), 0.01 * (c / kSide)));
  const auto mean_gap = [&](const ParticleStore& b) {
    std::vector<std::size_t> at(b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
      at[static_cast<std::size_t>(std::lround(b.position[i].x() / 0.01) + kSide * std::lround(b.position[i].y() / 0.01))] = i;
    double sum = 0;
    int n = 0;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x + 1 < kSide; ++x) {
        sum += std::abs(static_cast<double>(at[y * kSide + x]) - static_cast<double>(at[y * kSide + x + 1]));
        sum += std::abs(static_cast<double>(at[x * kSide + y]) - static_cast<double>(at[(x + 1) * kSide + y]));
        n += 2;
      }
    return sum / n;
  };
  const double before = mean_gap(w.bodies);
  w.reorder_bodies(spatial_order(w.bodies));
  const double after = mean_gap(w.bodies);
  EXPECT_GT(before, 1000);  // a third of 3600
  EXPECT_LT(after, 31);  // (1 + 60) / 2
}

// Each particle its own polygon, stored in arrival order: after the sort the shapes follow the
// bodies, every body keeps its own outline, and the library still finds a shape it holds.
TEST(SpatialOrder, ShapesFollowTheBodies) {
  World w;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  const std::uint32_t spare = w.shapes.add(make_disc(0.02));  // first in, used by no body
  std::vector<Shape> outline;  // by id
  for (int k = 0; k < 200; ++k) {
    NewBody p;
    const double r = 0.004 + 0.002 * u(rng);
    p.shape = w.shapes.add(make_polygon({{r, 0}, {0, r}, {-r, -0.5 * r * u(rng)}}));
    p.position = Vec2(u(rng), 0.3 * u(rng));
    outline.push_back(w.shapes[p.shape]);
    w.bodies.add(p, w.shapes, 0);
  }
  ASSERT_EQ(spare, 0u);
  sort_spatially(w);
  const ParticleStore& b = w.bodies;
  EXPECT_TRUE(b.id[0] != 0 || b.id[1] != 1) << "the sort must have moved bodies";
  for (std::uint32_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(b.shape[i], i) << "shapes in the order of first use";
    EXPECT_EQ(w.shapes[b.shape[i]].vertices, outline[static_cast<std::size_t>(b.id[i])].vertices);
  }
  ASSERT_EQ(w.shapes.size(), 201u);
  EXPECT_EQ(w.shapes[200].radius, 0.02) << "the unused shape goes last";
  EXPECT_EQ(w.shapes.add(outline[5]), b.shape[static_cast<std::size_t>(std::find(b.id.begin(), b.id.end(), 5) - b.id.begin())]);
  EXPECT_EQ(w.shapes.add(make_disc(0.02)), 200u);
  EXPECT_THROW(w.shapes.reorder({0, 0}), std::invalid_argument);
}

TEST(ParticleStore, PermuteMovesEveryArrayWithItsBody) {
  World w;
  for (int k = 0; k < 5; ++k) {
    const std::size_t i = test::add_disc(w, 0.01 + 0.001 * k, Vec2(k, -k), Vec2(2 * k, 3), 0.1 * k, 1000 + k);
    w.bodies.position_derivatives[i][3] = Vec2(k, k);
    w.bodies.angle_derivatives[i][1] = 7.0 * k;
    w.bodies.force[i] = Vec2(-k, 0);
    w.bodies.size_class[i] = static_cast<std::uint8_t>(k);
  }
  const ParticleStore before = w.bodies;
  const std::vector<std::uint32_t> order{3, 0, 4, 1, 2};
  const std::vector<std::uint32_t> map = w.bodies.permute(order);
  const ParticleStore& b = w.bodies;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t old = order[k];
    EXPECT_EQ(map[old], k);
    EXPECT_EQ(b.id[k], before.id[old]);
    EXPECT_EQ(b.position[k], before.position[old]);
    EXPECT_EQ(b.velocity[k], before.velocity[old]);
    EXPECT_EQ(b.omega[k], before.omega[old]);
    EXPECT_EQ(b.force[k], before.force[old]);
    EXPECT_EQ(b.mass[k], before.mass[old]);
    EXPECT_EQ(b.inv_inertia[k], before.inv_inertia[old]);
    EXPECT_EQ(b.radius[k], before.radius[old]);
    EXPECT_EQ(b.shape[k], before.shape[old]);
    EXPECT_EQ(b.position_derivatives[k][3], before.position_derivatives[old][3]);
    EXPECT_EQ(b.angle_derivatives[k][1], before.angle_derivatives[old][1]);
    EXPECT_EQ(b.size_class[k], before.size_class[old]);
  }
  EXPECT_NE(b.renumber_version(), before.renumber_version());
  EXPECT_NE(b.layout_version(), before.layout_version());
  EXPECT_THROW(w.bodies.permute({0, 1, 1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(w.bodies.permute({0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(w.bodies.permute({0, 1, 2, 3, 9}), std::invalid_argument);
}

}  // namespace
}  // namespace polydem
