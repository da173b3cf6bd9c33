// cases/heptagons_in_box.case, shortened with -var, with each fast plugin swapped for its slow
// twin: broadphases must give bit-identical trajectories, the narrowphases too (they agree on
// every overlap verdict and the force law reads nothing else of them), and the thread count
// must not matter. (The force-law twins are compared in test_overlap_area.cpp, within rounding.)
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "geom/polygon_distance.hpp"
#include "geom/polygon_overlap.hpp"
#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

std::string case_text() {
  std::ifstream in(std::string(POLYDEM_SOURCE_DIR) + "/cases/heptagons_in_box.case");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  std::uint64_t hash;
  std::size_t touching;
};

Outcome run(const Variables& vars, unsigned threads = 1, const std::string& text = case_text()) {
  Variables v{{"count", "150"}, {"fill_top", "0.2"}, {"steps", "10000"}};
  for (const auto& [k, x] : vars) v[k] = x;
  const std::string dir = test::temp_dir("heptagons");
  auto r = test::run_case(text, threads, dir, v, "heptagons_in_box.case");
  std::size_t touching = 0;
  for (const Contact& c : r->world().contacts.records()) touching += c.touching;
  return {state_hash(r->world().bodies), touching};
}

TEST(HeptagonsInBox, FastAndSlowTwinsGiveTheSameTrajectory) {
  const Outcome fast = run({});
  EXPECT_GT(fast.touching, 100u) << "the heptagons must have piled up";
  EXPECT_EQ(run({{"broadphase", "brute_force"}}).hash, fast.hash) << "sweep_and_prune vs brute_force";
  EXPECT_EQ(run({{"broadphase", "cell_list"}}).hash, fast.hash) << "cell_list vs brute_force";
  EXPECT_EQ(run({{"narrowphase", "exhaustive"}}).hash, fast.hash) << "closest_feature vs exhaustive";
}

TEST(HeptagonsInBox, SkinChangesNothingButTheWork) {
  // A skin makes the pair list a superset that is re-sorted only when a body leaves its grown
  // box; candidates that do not touch get no force and keep no history, so the trajectory is
  // the same bits. Skins from a tenth of a radius to a whole one (radius 5 mm).
  auto with_skin = [](const std::string& skin) {
    std::string text = case_text();
    const std::string line = "broadphase  ${broadphase}";
    return text.replace(text.find(line), line.size(), "broadphase sweep_and_prune skin " + skin);
  };
  const Outcome exact = run({});
  for (const char* skin : {"0.0005", "0.005"})
    EXPECT_EQ(run({}, 1, with_skin(skin)).hash, exact.hash) << "skin " << skin;
  EXPECT_EQ(run({}, 2, with_skin("0.002")).hash, exact.hash) << "skin, 2 threads";
}

// The case's pile of 150 heptagons, settled for `settle` steps, then stepped 1500 times more one
// step at a time: after each, `check(world, record)` sees the record of every polygon pair. Stops
// at the first fatal failure inside `check`.
template <class Check>
void check_every_polygon_pair_each_step(const char* name, const char* settle, Check check) {
  const std::string dir = test::temp_dir(name);
  auto r = test::run_case(case_text(), 1, dir, {{"count", "150"}, {"fill_top", "0.2"}, {"steps", settle}},
                          "heptagons_in_box.case");
  const World& w = r->world();
  for (int step = 0; step < 1500; ++step) {
    r->sim->run(1, 1, nullptr);
    for (const Contact& c : w.contacts.records()) {
      if (w.corners.count(c.i) == 0 || w.corners.count(c.j) == 0) continue;
      check(w, c);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(HeptagonsInBox, BoundedGapsNeverHideAContact) {
  // closest_feature does not measure a pair whose last gap exceeds both bodies' motion since; it
  // keeps the gap less the motion. Checked every step of a settling pile against the exhaustive
  // reference: every pair it calls apart is apart, by at least the gap it holds.
  std::size_t bounded = 0, measured_apart = 0;
  check_every_polygon_pair_each_step("bounded_gaps", "3000", [&](const World& w, const Contact& c) {
    if (c.touching) return;
    const PolygonDistance exact =
        exhaustive_distance({w.corners.of(c.i), w.corners.count(c.i)}, {w.corners.of(c.j), w.corners.count(c.j)});
    ASSERT_FALSE(exact.overlap) << "step " << w.step << ": pair " << c.i << "-" << c.j << " overlaps, called apart";
    ASSERT_LE(c.distance, exact.distance) << "step " << w.step << ": pair " << c.i << "-" << c.j;
    (c.distance < exact.distance ? bounded : measured_apart)++;
  });
  EXPECT_GT(bounded, 10 * measured_apart) << "most separated pairs keep a bound rather than being measured";
}

TEST(HeptagonsInBox, TouchingPairsAreExactlyThoseThatOverlap) {
  // closest_feature passes pairs that touched at the last step on to overlap_area unmeasured; the
  // law clears `touching` where the clipped overlap has no area. Checked every step of a settling
  // pile against the exhaustive distance and the clipped area (clip_overlap is itself checked
  // against CGAL in test_overlap_area.cpp): nothing that came apart stays touching, nothing that
  // overlaps is missed. It fails if the law does not clear `touching`.
  std::size_t touching = 0, parted = 0;
  check_every_polygon_pair_each_step("passed_on", "10000", [&](const World& w, const Contact& c) {
    const PolygonView a{w.corners.of(c.i), w.corners.count(c.i)}, b{w.corners.of(c.j), w.corners.count(c.j)};
    OverlapPolygon overlap;
    clip_overlap(a, b, overlap);
    const bool has_area = overlap_geometry(overlap, Vec2(1, 0)).area > 0;
    ASSERT_EQ(c.touching, has_area) << "step " << w.step << ": pair " << c.i << "-" << c.j;
    if (c.touching) {
      ASSERT_TRUE(exhaustive_distance(a, b).overlap) << "step " << w.step;
    }
    touching += c.touching;
    parted += !c.touching && c.distance == 0;  // passed on, came apart: measured next step
  });
  EXPECT_GT(touching, 1500u * 100) << "the pile must press its heptagons together";
  EXPECT_GT(parted, 0u) << "some contacts must have come apart while passed on";
  RecordProperty("touching_pair_steps", std::to_string(touching));
  RecordProperty("parted_while_passed_on", std::to_string(parted));
}

TEST(HeptagonsInBox, SameBitsForOneTwoAndFourThreads) {
  const Outcome one = run({}, 1);
  EXPECT_EQ(run({}, 2).hash, one.hash);
  EXPECT_EQ(run({}, 4).hash, one.hash);
  EXPECT_NE(run({{"seed", "2"}}, 2).hash, one.hash) << "the hash must see the state";
}

TEST(HeptagonsInBox, DiscsAndPolygonsShareACase) {
  // The case's heptagons plus a second source of discs: both force laws' disc-polygon paths.
  std::string text = case_text();
  text.replace(text.find("broadphase  ${broadphase}"), 0,
               "source fill_region xlo 0.005 xhi 0.245 ylo 0.22 yhi 0.3 count 60 radii 0.004 seed 4\n");
  const std::string dir = test::temp_dir("mixed");
  auto r = test::run_case(text, 2, dir, {{"count", "100"}, {"fill_top", "0.2"}, {"steps", "20000"}}, "mixed.case");
  const World& w = r->world();
  std::size_t mixed = 0;
  for (const Contact& c : w.contacts.records())
    mixed += c.touching && w.shapes[w.bodies.shape[c.i]].kind != w.shapes[w.bodies.shape[c.j]].kind &&
             !w.bodies.fixed(c.i) && !w.bodies.fixed(c.j);
  EXPECT_GT(mixed, 20u) << "discs resting on heptagons";
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    if (w.bodies.fixed(i)) continue;
    ASSERT_TRUE(w.bodies.position[i].allFinite());
    EXPECT_GT(w.bodies.position[i].y(), 0.0) << "nothing falls through the floor";
  }
}

}  // namespace
}  // namespace polydem
