// The run's files: final.csv must read back to the exact doubles, the state hash must see every
// bit and be independent of storage order, summary.json must hold the promised keys.
#include "sim/run_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/atomic_file.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunReport, ExactTextRoundTripsEveryDouble) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, std::nextafter(1.0, 2.0), 0.0, -0.0})
    EXPECT_EQ(std::stod(exact(v)), v) << exact(v);
}

TEST(RunReport, FinalCsvReadsBackBitForBit) {
  const std::string dir = test::temp_dir("final");
  auto run = test::run_case(R"(
timestep 1e-4
gravity 0 -9.81
source fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 20 radii 0.01,0.02 seed 5
run 37
)");
  const ParticleStore& b = run->world().bodies;
  write_final_csv(dir + "/final.csv", b);
  std::ifstream in(dir + "/final.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,x,y,angle,vx,vy,omega");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 7u);
    // Rows in id order; the store's order is spatial (sorted at step 0).
    EXPECT_EQ(v[0], static_cast<double>(rows));
    const std::size_t i = static_cast<std::size_t>(std::find(b.id.begin(), b.id.end(), rows) - b.id.begin());
    ASSERT_LT(i, b.size());
    EXPECT_EQ(v[1], b.position[i].x());
    EXPECT_EQ(v[2], b.position[i].y());
    EXPECT_EQ(v[4], b.velocity[i].x());
    EXPECT_EQ(v[5], b.velocity[i].y());
    ++rows;
  }
  EXPECT_EQ(rows, 20u);
}

TEST(RunReport, StateHashSeesOneBitAndIgnoresStorageOrder) {
  ShapeLibrary shapes;
  const std::uint32_t s = shapes.add(make_disc(0.01));
  ParticleStore a, b;
  NewBody p;
  p.shape = s;
  p.position = Vec2(0.25, 0.5);
  a.add(p, shapes, 0);
  p.position = Vec2(0.75, 0.5);
  a.add(p, shapes, 0);
  // The same two particles stored the other way round (ids follow insertion, so swap them back).
  b.add(p, shapes, 0);
  p.position = Vec2(0.25, 0.5);
  b.add(p, shapes, 0);
  std::swap(b.id[0], b.id[1]);
  EXPECT_EQ(state_hash(a), state_hash(b));
  b.velocity[0].x() = std::nextafter(0.0, 1.0);
  EXPECT_NE(state_hash(a), state_hash(b));
}

TEST(RunReport, SummaryJsonHoldsTheContractKeys) {
  const std::string dir = test::temp_dir("summary");
  auto run = test::run_case("timestep 1e-4\nsource fill_region xlo 0 xhi 1 ylo 0 yhi 1 count 5\nrun 10\n");
  write_summary_json(dir + "/summary.json", *run->sim, run->script, {"x.case", 3, 0.5, -1, ""});
  const std::string json = slurp(dir + "/summary.json");
  for (const char* key : {"\"particles\": 5", "\"steps\": 10", "\"threads\": 3", "\"wall_seconds\": 0.5",
                          "\"particle_steps_per_second\": 100", "\"stage_seconds\": {", "\"predict\":",
                          "\"broadphase\":", "\"force\":", "\"state_hash\": \"0x"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

TEST(RunReport, AtomicWriteLeavesNoTemporaryAndReplacesTheOldFile) {
  const std::string dir = test::temp_dir("atomic");
  write_file_atomically(dir + "/f.txt", [](std::ostream& o) { o << "old"; });
  write_file_atomically(dir + "/f.txt", [](std::ostream& o) { o << "new"; });
  EXPECT_EQ(slurp(dir + "/f.txt"), "new");
  EXPECT_FALSE(std::ifstream(temporary_path(dir + "/f.txt")).good());
  EXPECT_THROW(write_file_atomically("/nonexistent-dir/f.txt", [](std::ostream&) {}), std::runtime_error);
}

}  // namespace
}  // namespace polydem
