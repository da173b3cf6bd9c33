#pragma once
// Case texts that several tests run, without their run lines (each test adds what it runs).
#include <string>

namespace polydem::test {

// Enough discs that every parallel loop is cut into several blocks (bodies and contacts: 128 per
// block, pairs: 64 rows), colliding and settling with friction in a box.
inline const std::string kDiscBox = R"(
timestep 5e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.3 ylo 0 yhi 0.5
source fill_region xlo 0 xhi 0.3 ylo 0 yhi 0.3 count 900 radii 0.003,0.0045 fractions 0.6,0.4 seed 11
force hooke kn 1e6 restitution 0.4 friction 0.5
)";

// Heptagons poured into a box onto a bed of them: the Gear corrector, the sweep told of poses,
// a source inserting between steps (which re-poses the new layout), overlap areas.
inline const std::string kHeptagonPour = R"(
timestep 2e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.1 ylo 0 yhi 0.2
source fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.1 count 40 radii 0.004,0.006 fractions 0.5,0.5 shape regular corners 7 seed 5
source point_source x 0.05 y 0.15 spread 0.004 rate 800 count 24 radii 0.004,0.006 shape regular corners 7 seed 6
broadphase sweep_and_prune skin 5e-4
narrowphase closest_feature
force overlap_area modulus 1e7 damping 0.3 friction 0.5
integrator gear order 3
)";

// A small heap poured from a point onto a floor with open sides, a drain below, with the default
// broadphase, narrowphase and integrator (brute_force, exhaustive, velocity_verlet). The time step is below the force law's stable
// estimate (4.07e-5 s for the lightest particle): at 5e-5 s one realization of this pour (reached
// by sorting the bodies at other steps) kept a particle rocking on the floor, its stiff contact
// pumping energy, and never settled.
inline const std::string kPointPourHeap = R"(timestep 4e-5
gravity 0 -9.81
boundary box xlo -0.5 xhi 0.5 ylo 0 yhi 1 side_walls no
boundary drain below -0.1
source point_source x 0 y 0.15 spread 0.005 rate 50 count 60 radii 0.005,0.007 shape roundish seed 1
force overlap_area modulus 1e7 damping 0.3 friction 0.5
)";

// A disc on a floor too soft for it (kn = 1 N/m per metre cannot hold 0.2 kg): it sinks in, and
// the run blows up at its check of step 100.
inline const std::string kSinkingDisc = R"(timestep 1e-4
gravity 0 -9.81
boundary box xlo -0.1 xhi 0.1 ylo 0 yhi 0.1 side_walls no
source particle x 0 y 0.005 radius 0.005
force hooke kn 1 damping 10
)";

}  // namespace polydem::test
