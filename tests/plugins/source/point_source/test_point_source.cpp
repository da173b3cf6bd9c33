// point_source pours on schedule (particle k at k / rate, its pour time recorded), waits while
// its spot is taken, is reproducible by seed, and is done after `count` particles.
#include <gtest/gtest.h>

#include "case/case_error.hpp"

#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

TEST(PointSource, PoursOnScheduleAndRecordsPourTimes) {
  // 20 particles a second, launched down at 1 m/s: each clears the spot (one diameter) within
  // 0.02 s, well before the next is due.
  auto run = test::run_case(R"(timestep 1e-4
gravity 0 -9.81
source point_source x 0.5 y 1 rate 20 count 10 radii 0.01 shape roundish vy -1 seed 3
force overlap_area
run 3000
)");
  const ParticleStore& b = run->world().bodies;
  ASSERT_EQ(b.mobile_count(), 6u);  // t = 0.3 s: particles due at 0, 0.05, ..., 0.25
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double due = static_cast<double>(b.id[i]) / 20;
    EXPECT_GE(b.pour_time[i], due - 1e-12);
    EXPECT_LT(b.pour_time[i], due + 1.5e-4) << "no later than the next step";
    EXPECT_EQ(run->world().shapes[b.shape[i]].vertices.size(), 7u);
  }
}

TEST(PointSource, WaitsWhileItsSpotIsTaken) {
  // No gravity: the first particle never moves away, so nothing else fits.
  auto run = test::run_case(R"(timestep 1e-4
source point_source x 0 y 0 rate 1000 count 5 radii 0.01
run 100
)");
  EXPECT_EQ(run->world().bodies.mobile_count(), 1u);
}

// A spot inside the floor slab pours nothing, ever: refused at the source's line, whether the
// first particle is due at once or later in the run. The same spot above the floor pours.
TEST(PointSource, ASpotInsideAWallIsRefusedAtItsLine) {
  const std::string walls = "timestep 1e-4\ngravity 0 -9.81\nboundary box xlo -0.5 xhi 0.5 ylo 0 yhi 0.3 thickness 0.02\n";
  for (const char* start : {"0", "0.05"}) {
    try {
      test::run_case(walls + "source point_source x 0 y -0.01 rate 100 count 5 radii 0.005 seed 1 start " + start +
                     "\nrun 1000\n");
      ADD_FAILURE() << "a spot in the floor, start " << start;
    } catch (const CaseError& e) {
      EXPECT_EQ(e.where().line, 4) << e.what();
      EXPECT_NE(std::string(e.what()).find("lies in a wall or floor"), std::string::npos) << e.what();
    }
  }
  auto fine = test::run_case(walls + "source point_source x 0 y 0.1 rate 100 count 5 radii 0.005 seed 1\nrun 5000\n");
  EXPECT_EQ(fine->world().bodies.mobile_count(), 5u);
}

TEST(PointSource, SameSeedSamePour) {
  const std::string text = R"(timestep 1e-4
gravity 0 -9.81
source point_source x 0 y 1 spread 0.02 rate 200 count 20 radii 0.005,0.008 shape roundish seed ${s}
force overlap_area
run 1500
)";
  auto a = test::run_case(text, 1, ".", {{"s", "4"}});
  auto b = test::run_case(text, 2, ".", {{"s", "4"}});
  auto c = test::run_case(text, 1, ".", {{"s", "5"}});
  EXPECT_EQ(a->world().bodies.mobile_count(), 20u);
  EXPECT_EQ(state_hash(a->world().bodies), state_hash(b->world().bodies));
  EXPECT_NE(state_hash(a->world().bodies), state_hash(c->world().bodies));
}

}  // namespace
}  // namespace polydem
