// Inputs that broke the case reader's fuzz target (tests/fuzz/): a crash, a sanitizer report or
// an out-of-memory, found by the fuzzer or by hand while checking what it reaches. Each is kept
// as the text that did it; reading it must now end in a script or in a CaseError. Under the
// sanitizer presets these also show the undefined behaviour is gone.
#include <gtest/gtest.h>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"

namespace polydem {
namespace {

class CaseReaderFuzzFinding : public ::testing::Test {
 protected:
  CaseReaderFuzzFinding() { register_builtin_plugins(registry); }
  CaseScript read(const std::string& text) { return read_case_text(text, "fuzz.case", {}, registry); }
  Registry registry;
};

// rain's default per_layer, a quarter of what fits across the band, was cast from a double to a
// long long unchecked: tiny radii in a wide band fit ~1e299 across (UBSan: float-cast-overflow).
TEST_F(CaseReaderFuzzFinding, RainWithMoreParticlesAcrossThanALongLongHolds) {
  const CaseScript s = read("source rain xlo -1 xhi 1 y 0 count 5 radii 1e-300\n");
  ASSERT_EQ(s.commands.size(), 1u);
}

// Variables expand without limit: 12 lines of `variable vN ${vM}` x 8 (666 bytes) asked for a
// 2 GiB string (libFuzzer: out-of-memory). A line may now grow to 1 MiB, then it is a CaseError.
TEST_F(CaseReaderFuzzFinding, VariablesThatDoubleEachLineStopAtALimit) {
  std::string text = "variable a 0123456789abcdef\n";
  std::string previous = "a";
  for (int k = 0; k < 12; ++k) {
    const std::string name = "v" + std::to_string(k);
    text += "variable " + name + " ";
    for (int r = 0; r < 8; ++r) text += "${" + previous + "}";
    text += "\n";
    previous = name;
  }
  try {
    read(text);
    FAIL() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.where().line, 7) << e.what();  // v5, 16 * 8^6 bytes, is the first over 1 MiB
    EXPECT_NE(e.message().find("longer than 1048576 bytes"), std::string::npos) << e.what();
  }
}

// Just under the limit still reads: the limit is on size, not on nesting.
TEST_F(CaseReaderFuzzFinding, ALongButBoundedExpansionReads) {
  const CaseScript s = read("variable a 0123456789abcdef\nvariable b ${a}${a}${a}${a}\nvariable c ${b}${b}${b}${b}\n");
  EXPECT_EQ(s.variables.at("c").size(), 256u);
}

}  // namespace
}  // namespace polydem
