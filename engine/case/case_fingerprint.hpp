#pragma once
// What a checkpoint remembers of its case, so that a resumed run can refuse a case that would
// take another course: every command's words after variable substitution, in order. Comments,
// blanks, variable lines that end up with the same values, the thread count and the checkpoint
// interval change nothing; any other change refuses the resume (also ones that would be
// harmless, such as a new output: it would shift the stages the checkpoint holds).
#include <cstdint>
#include <string>
#include <vector>

#include "case_script.hpp"

namespace polydem {

std::vector<std::string> resolved_commands(const CaseScript& script);
std::uint64_t case_fingerprint(const std::vector<std::string>& commands);  // FNV-1a

// Empty if the script's commands are `saved`; else what differs, first difference named by
// line, e.g. "line 14 is now 'force hooke kn 2e6', the checkpointed run had 'force hooke kn 1e6'".
std::string case_difference(const CaseScript& script, const std::vector<std::string>& saved);

}  // namespace polydem
