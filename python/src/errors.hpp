#pragma once
// polydem's Python exceptions, made once when the module is imported, and the raising of each
// from the engine's C++ exception with its details as attributes:
//   polydem.Error            the base of all (a RuntimeError)
//   polydem.CaseError        file, line, column, word, message: the case file's error
//   polydem.RunError         step, particle (-1 where none): a run that cannot go on
//   polydem.CheckpointError  resume found no checkpoint, or one of another case
//   polydem.OutputError      the output directory cannot be made, written or locked
//   polydem.Warning          the engine's warnings (a UserWarning)
#include <pybind11/pybind11.h>

#include <string>

#include "case/case_error.hpp"
#include "sim/simulation.hpp"

namespace polydem::python {

void add_errors(pybind11::module_& m);

[[noreturn]] void raise_case_error(const CaseError& e);
[[noreturn]] void raise_run_error(const std::string& message, long long step, long long particle);
[[noreturn]] void raise_checkpoint_error(const std::string& message);
[[noreturn]] void raise_output_error(const std::string& message);
// Issues `message` as a polydem.Warning; throws error_already_set when warnings are errors.
void warn(const std::string& message);

}  // namespace polydem::python
