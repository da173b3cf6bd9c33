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

}  // namespace polydem::test
