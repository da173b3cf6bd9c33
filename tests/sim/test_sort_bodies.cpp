// `sort every N`: putting the bodies in spatial order changes where they are stored, never how
// they move. The reference is the same run unsorted: one step after a sort, with contact history
// (springs, old areas, closest features) carried through the renumbering, every body moves as
// in the unsorted run up to the rounding of sums taken in another order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/run_report.hpp"
#include "support/case_run.hpp"
#include "support/sample_cases.hpp"
#include "support/shell.hpp"

namespace polydem {
namespace {

// Discs in a box with friction, and heptagons poured onto a bed (overlap areas, Gear).
const std::string& kDiscs = test::kDiscBox;
const std::string& kHeptagons = test::kHeptagonPour;

// The default stages, a heap poured from a point, a drain removing what falls off the floor.
const std::string& kPouredHeap = test::kPointPourHeap;

struct Motion {
  Vec2 velocity;
  double omega;
};

std::map<std::int64_t, Motion> motion_by_id(const ParticleStore& b) {
  std::map<std::int64_t, Motion> m;
  for (std::size_t i = 0; i < b.size(); ++i) m[b.id[i]] = {b.velocity[i], b.omega[i]};
  return m;
}

TEST(SortBodies, OneStepAfterASortMovesEveryBodyAsUnsorted) {
  for (const std::string& base : {kDiscs, kHeptagons, kPouredHeap}) {
    const std::string steps = base == kDiscs ? "1500" : base == kHeptagons ? "12000" : "60000";
    // Unsorted up to here, then one step with or without a sort at its start.
    const auto run = [&](const char* sort_last) {
      return test::run_case(base + "sort every 0\nrun " + steps + "\n" + sort_last + "\nrun 1\n");
    };
    auto plain = run("sort every 0");
    auto sorted = run("sort every 1");
    EXPECT_EQ(plain->sim->sorts(), 0);
    EXPECT_EQ(sorted->sim->sorts(), 1);
    const ParticleStore& a = plain->world().bodies;
    const ParticleStore& b = sorted->world().bodies;
    ASSERT_EQ(a.size(), b.size());
    std::size_t moved = 0, springs = 0;
    for (std::size_t i = 0; i < a.size(); ++i) moved += a.id[i] != b.id[i];
    for (const Contact& c : sorted->world().contacts.records()) springs += c.touching && c.tangential_spring != 0;
    EXPECT_GT(moved, a.size() / 2) << "the sort must have moved most bodies";
    EXPECT_GT(springs, 20u) << steps << " steps: the test needs contacts with history";
    // What one step's contact forces change in a velocity, for scale.
    double change = 0;
    const std::map<std::int64_t, Motion> ma = motion_by_id(a), mb = motion_by_id(b);
    double worst = 0;
    for (const auto& [id, m] : ma) {
      const Motion& n = mb.at(id);
      worst = std::max({worst, (m.velocity - n.velocity).norm(), std::abs(m.omega - n.omega) * 0.005});
      change = std::max(change, m.velocity.norm());
    }
    EXPECT_LT(worst, 1e-12 * std::max(1.0, change)) << steps << " steps: the sort changed the motion by " << worst;
    EXPECT_EQ(state_hash(plain->world().bodies) == state_hash(sorted->world().bodies), worst == 0);
  }
}

// What a user reads does not show the storage order: the same rows, in id order, with i the
// lower id of each contact, whether the last step sorted or not.
std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(test::slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cut(line);
    for (std::string cell; std::getline(cut, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(SortBodies, OutputsListParticlesAndContactsInIdOrder) {
  const auto run = [&](const char* sort_last, const std::string& dir) {
    auto r = test::run_case(kDiscs + "output particles_csv\noutput contacts_csv\nsort every 0\nrun 1500\n" +
                                sort_last + "\nrun 1\n",
                            1, dir);
    r->sim->finish();  // the outputs write their files
    return r;
  };
  const std::string plain_dir = test::temp_dir("unsorted_out"), sorted_dir = test::temp_dir("sorted_out");
  run("sort every 0", plain_dir);
  auto sorted = run("sort every 1", sorted_dir);
  ASSERT_EQ(sorted->sim->sorts(), 1);
  for (const char* file : {"/particles.csv", "/contacts.csv"}) {
    const auto a = csv_rows(plain_dir + file), b = csv_rows(sorted_dir + file);
    ASSERT_EQ(a.size(), b.size()) << file;
    ASSERT_GT(a.size(), 100u) << file;
    EXPECT_EQ(a[0], b[0]) << file;
    for (std::size_t r = 1; r < a.size(); ++r) {
      ASSERT_EQ(a[r].size(), b[r].size());
      EXPECT_EQ(a[r][0], b[r][0]) << file << " row " << r;
      if (std::string(file) == "/contacts.csv") {
        EXPECT_EQ(a[r][1], b[r][1]) << file << " row " << r;
        EXPECT_LT(std::stoll(a[r][0]), std::stoll(a[r][1])) << file << " row " << r;
        // The force on j: the same up to the order of the sums that made it.
        for (std::size_t col : {8u, 9u})
          EXPECT_NEAR(std::stod(a[r][col]), std::stod(b[r][col]), 1e-12) << file << " row " << r;
      }
    }
  }
}

// Sorted every few steps through a whole pour: the same bits on 1 and 3 threads.
TEST(SortBodies, SortedRunsAreTheSameOnAnyThreadCount) {
  const std::string text = kHeptagons + "sort every 7\nrun 12000\n";
  auto one = test::run_case(text, 1);
  auto three = test::run_case(text, 3);
  EXPECT_EQ(one->sim->sorts(), (12000 + 6) / 7);
  std::size_t touching = 0;
  for (const Contact& c : one->world().contacts.records()) touching += c.touching;
  EXPECT_GT(touching, 25u) << "the pour must have piled up";
  EXPECT_EQ(state_hash(one->world().bodies), state_hash(three->world().bodies));
  EXPECT_EQ(one->world().bodies.id, three->world().bodies.id);
}

}  // namespace
}  // namespace polydem
