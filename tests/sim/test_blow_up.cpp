// A run that is no longer physics stops and says where, when, what and what to change.
#include <gtest/gtest.h>

#include "support/case_run.hpp"
#include "support/sample_cases.hpp"

namespace polydem {
namespace {

std::string failure_of(const std::string& text) {
  try {
    test::run_case(text);
  } catch (const SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(BlowUp, ADiscSinkingIntoTheFloorStopsTheRunNamingBoth) {
  const std::string message = failure_of(test::kSinkingDisc + "run 2000\n");
  EXPECT_NE(message.find("blew up"), std::string::npos) << message;
  EXPECT_NE(message.find("wall -1 and particle 0"), std::string::npos) << message;
  EXPECT_NE(message.find("of the smaller radius"), std::string::npos) << message;
  EXPECT_NE(message.find("raise the stiffness"), std::string::npos) << message;
}

TEST(BlowUp, AStiffEnoughContactRunsThrough) {
  EXPECT_EQ(failure_of(R"(timestep 1e-5
gravity 0 -9.81
boundary box xlo -0.1 xhi 0.1 ylo 0 yhi 0.1 side_walls no
source particle x 0 y 0.005 radius 0.005
force hooke kn 1e6 damping 100
run 2000
)"),
            "");
}

}  // namespace
}  // namespace polydem

namespace polydem {
namespace {

TEST(BlowUp, AParticleFallingPastTheFloorForEverStopsTheRun) {
  // A disc launched sideways off a short floor, with no drain: it falls without end.
  const std::string message = failure_of(R"(timestep 1e-3
gravity 0 -9.81
boundary box xlo -0.05 xhi 0.05 ylo 0 yhi 0.01 side_walls no thickness 0.01
source particle x 0 y 0.02 vx 1 radius 0.005
force hooke kn 1e5 damping 10
run 5000
)");
  EXPECT_NE(message.find("particle 0 left the domain"), std::string::npos) << message;
  EXPECT_NE(message.find("boundary drain below"), std::string::npos) << message;
}

}  // namespace
}  // namespace polydem
