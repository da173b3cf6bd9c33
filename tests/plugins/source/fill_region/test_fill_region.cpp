// fill_region places what it is asked: the count, inside the region, without overlaps (with
// walls too), by the size fractions, the same for the same seed; and says so when it cannot.
#include <gtest/gtest.h>

#include <cmath>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "geom/disc_contacts.hpp"
#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

void expect_no_overlaps(const World& w) {
  const ParticleStore& b = w.bodies;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j) {
      const Shape& si = w.shapes[b.shape[i]];
      const Shape& sj = w.shapes[b.shape[j]];
      if (si.kind != ShapeKind::Disc && sj.kind != ShapeKind::Disc) continue;
      const double gap = si.kind == ShapeKind::Disc && sj.kind == ShapeKind::Disc
                             ? disc_disc(b.position[i], si.radius, b.position[j], sj.radius).distance
                         : si.kind == ShapeKind::Disc
                             ? disc_polygon(b.position[i], si.radius, sj, b.position[j], b.angle[j]).distance
                             : disc_polygon(b.position[j], sj.radius, si, b.position[i], b.angle[i]).distance;
      ASSERT_GE(gap, 0.0) << "bodies " << i << " and " << j;
    }
}

TEST(FillRegion, RandomPlacementWithinRegionWithoutOverlap) {
  auto run = test::run_case(R"(timestep 1e-4
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.3
source fill_region xlo -0.05 xhi 0.25 ylo -0.02 yhi 0.2 count 400 radii 0.003,0.006 fractions 3,1 seed 4
)");
  const World& w = run->world();
  EXPECT_EQ(w.bodies.mobile_count(), 400u);
  int small = 0;
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    if (w.bodies.fixed(i)) continue;
    const double r = w.bodies.radius[i];
    EXPECT_GE(w.bodies.position[i].x() - r, -0.05);
    EXPECT_LE(w.bodies.position[i].y() + r, 0.2);
    small += r == 0.003;
  }
  EXPECT_NEAR(small / 400.0, 0.75, 0.07);  // number fractions 3:1, binomial spread ~0.02
  expect_no_overlaps(w);                  // also keeps clear of the walls the region overlaps
}

TEST(FillRegion, LatticeAndSeeds) {
  const std::string text = "timestep 1e-4\nsource fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.1 count 16 radii 0.01 pattern lattice\n";
  auto lattice = test::run_case(text);
  EXPECT_EQ(lattice->world().bodies.mobile_count(), 16u);
  EXPECT_DOUBLE_EQ(lattice->world().bodies.position[0].x(), 0.01);
  expect_no_overlaps(lattice->world());
  const std::string random = "timestep 1e-4\nsource fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 50 seed ${s}\n";
  auto a = test::run_case(random, 1, ".", {{"s", "1"}});
  auto b = test::run_case(random, 1, ".", {{"s", "1"}});
  auto c = test::run_case(random, 1, ".", {{"s", "2"}});
  EXPECT_EQ(state_hash(a->world().bodies), state_hash(b->world().bodies));
  EXPECT_NE(state_hash(a->world().bodies), state_hash(c->world().bodies));
}

TEST(FillRegion, HexagonalPackingIsDenseAndOverlapFree) {
  // 2 r pitch, rows sqrt(3) r apart: 10 and 9 per row by turns, 11 rows in 0.2 m for r = 0.01.
  auto run = test::run_case("timestep 1e-4\nsource fill_region xlo 0 xhi 0.2001 ylo 0 yhi 0.2001 count 105 "
                            "radii 0.01 pattern hexagonal\n");
  const World& w = run->world();
  EXPECT_EQ(w.bodies.mobile_count(), 105u);
  expect_no_overlaps(w);
  EXPECT_NEAR(w.bodies.position[10].y() - w.bodies.position[0].y(), std::sqrt(3.0) * 0.01, 1e-10);
  EXPECT_NEAR(w.bodies.position[10].x() - w.bodies.position[0].x(), 0.01, 1e-10);  // shifted half a pitch
  EXPECT_THROW(test::run_case("timestep 1e-4\nsource fill_region xlo 0 xhi 0.2001 ylo 0 yhi 0.2001 count 106 "
                              "radii 0.01 pattern hexagonal\n"),
               CaseError);  // one more than fits
}

TEST(FillRegion, TooManyDiscsIsAnErrorAtTheSourceLine) {
  try {
    // 25 discs of radius r in a square of side 10 r: a square lattice would hold them, random
    // placement does not (0.785 of the region: below every bound refused when the case is read).
    test::run_case("timestep 1e-4\nsource fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.1 count 25 radii 0.01\n");
    FAIL() << "expected an error";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("placed only"), std::string::npos) << e.what();
  }
}

// A count that surely cannot fit is refused when the case is read, at the count's value, by the
// bounds written here: all of the region for a mixture, pi / sqrt 12 for equal circles, 0.547
// (random sequential adsorption) for 100 or more equal circles placed at random. Just below each
// bound the case reads.
TEST(FillRegion, ACountThatCannotFitIsRefusedWhenTheCaseIsRead) {
  const double region = 0.1 * 0.1;
  auto fraction = [&](int count, double r) { return count * M_PI * r * r / region; };
  auto refused = [&](const std::string& rest) {
    Registry registry;
    register_builtin_plugins(registry);
    try {
      read_case_text("timestep 1e-4\nsource fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.1 " + rest + "\nrun 1\n", "t.case", {},
                     registry);
    } catch (const CaseError& e) {
      EXPECT_EQ(e.where().line, 2);
      EXPECT_EQ(rest.substr(6, e.where().word.size()), e.where().word) << "points at the count: " << e.what();
      EXPECT_NE(e.message().find("of the region by their bounding circles"), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  // Equal circles at random, 100 or more: the jamming bound 0.547.
  EXPECT_LT(fraction(435, 0.002), 0.5470735);
  EXPECT_FALSE(refused("count 435 radii 0.002"));
  EXPECT_GT(fraction(436, 0.002), 0.5470735);
  EXPECT_TRUE(refused("count 436 radii 0.002"));
  // The same count on a hexagonal lattice: only pi / sqrt 12 bounds it.
  EXPECT_FALSE(refused("count 436 radii 0.002 pattern hexagonal"));
  EXPECT_GT(fraction(723, 0.002), M_PI / std::sqrt(12.0));
  EXPECT_TRUE(refused("count 723 radii 0.002 pattern hexagonal"));
  // A mixture (half of radius 0.01, half 0.005): only the region's area bounds it.
  const double mean = M_PI * (0.01 * 0.01 + 0.005 * 0.005) / 2;
  EXPECT_LT(50 * mean, region);
  EXPECT_FALSE(refused("count 50 radii 0.01,0.005 fractions 1,1"));
  EXPECT_GT(51 * mean, region);
  EXPECT_TRUE(refused("count 51 radii 0.01,0.005 fractions 1,1"));
}

}  // namespace
}  // namespace polydem
