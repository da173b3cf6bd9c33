#pragma once
// Thirty discs (radius 1 cm, 2500 kg/m^2) side by side on a floor, damped until they rest: a
// state whose floor load and stresses are known by hand. `probe_line` adds the probe under test.
#include <string>

#include "case_run.hpp"

namespace polydem::test {

inline std::unique_ptr<CaseRun> resting_row(const std::string& probe_line, const std::string& out_dir) {
  return run_case(R"(timestep 2e-5
gravity 0 -9.81
boundary box xlo 0 xhi 1 ylo 0 yhi 1 side_walls no
source fill_region xlo 0.1 xhi 0.9 ylo 0.001 yhi 0.0231 count 30 radii 0.01 pattern lattice
force hooke kn 1e6 restitution 0.2 friction 0.5
)" + probe_line + "\nrun 20000\n",
                  1, out_dir);
}

}  // namespace polydem::test
