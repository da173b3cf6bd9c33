// What a checkpoint remembers of its case: the commands after substitution. Layout, comments
// and the checkpoint interval do not count; a changed value does, named by its line.
#include <gtest/gtest.h>

#include "builtin_plugins.hpp"
#include "case/case_fingerprint.hpp"
#include "case/case_reader.hpp"

namespace polydem {
namespace {

CaseScript read(const std::string& text, const Variables& vars = {}) {
  Registry registry;
  register_builtin_plugins(registry);
  return read_case_text(text, "c.case", vars, registry);
}

const char* const kCase = "variable kn 1e5\ntimestep 1e-4\nforce hooke kn ${kn}\nrun 10\n";

TEST(CaseFingerprint, LayoutCommentsAndCheckpointIntervalDoNotCount) {
  const CaseScript a = read(kCase);
  const CaseScript b = read("# a comment\nvariable kn 1e5\ncheckpoint every 50\ntimestep    1e-4\n\nforce hooke  kn ${kn}  # soft\nrun 10\n");
  EXPECT_EQ(b.checkpoint_every, 50);
  EXPECT_EQ(case_fingerprint(resolved_commands(a)), case_fingerprint(resolved_commands(b)));
  EXPECT_EQ(case_difference(b, resolved_commands(a)), "");
  EXPECT_EQ(resolved_commands(a).at(1), "force hooke kn 1e5");
}

TEST(CaseFingerprint, AChangedValueIsNamedByItsLine) {
  const CaseScript a = read(kCase);
  const CaseScript b = read(kCase, {{"kn", "2e5"}});
  EXPECT_NE(case_fingerprint(resolved_commands(a)), case_fingerprint(resolved_commands(b)));
  const std::string what = case_difference(b, resolved_commands(a));
  EXPECT_NE(what.find("c.case:3 is now 'force hooke kn 2e5'"), std::string::npos) << what;
  EXPECT_NE(case_difference(read(std::string(kCase) + "run 5\n"), resolved_commands(a)).find("new"), std::string::npos);
}

TEST(CaseFingerprint, CheckpointLineIsChecked) {
  Registry registry;
  register_builtin_plugins(registry);
  EXPECT_THROW(read_case_text("checkpoint each 5\n", "c.case", {}, registry), CaseError);
  EXPECT_THROW(read_case_text("checkpoint every -5\n", "c.case", {}, registry), CaseError);
}

}  // namespace
}  // namespace polydem
