#pragma once
// `polydem export`: a case resolved into the neutral model of validation/MODEL.md, every
// particle it will ever hold with its mass properties and insertion step, its walls, contact
// law, clock and gravity, so that translators can write the same system for YADE, LIGGGHTS
// and LAMMPS. The case's stages are set up as for a run, but no step is taken: particles a
// source pours later come from its plan(), the insertions it makes when no spot is busy.
#include <ostream>
#include <stdexcept>
#include <string>

#include "../case/case_script.hpp"
#include "../sim/simulation.hpp"

namespace polydem {

// The case cannot be written as a model (a stage without a counterpart, several time steps);
// the message says which line and what to change.
struct ExportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct ExportOptions {
  long long sample_every = 0;  // >0: the model asks every code for the state every this many steps
};

// Sets up `sim` from `script` (without running) and writes the model as JSON to `out`.
// Returns the number of particles written.
std::size_t export_model(CaseScript& script, Simulation& sim, const ExportOptions& options, std::ostream& out);

}  // namespace polydem
