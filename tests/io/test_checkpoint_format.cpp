// A sealed checkpoint opens only whole: every byte changed, every cut and every header field
// is checked, and the message says which and names the file.
#include <gtest/gtest.h>

#include "core/state_stream.hpp"
#include "io/checkpoint_format.hpp"

namespace polydem {
namespace {

std::string error_of(const std::string& bytes) {
  try {
    unseal_checkpoint(bytes, "out/checkpoint/step_000000001000.ckpt");
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointFormat, OpensWhatItSealed) {
  std::string payload(1000, '\0');
  for (std::size_t k = 0; k < payload.size(); ++k) payload[k] = static_cast<char>(k * 7);
  const std::string sealed = seal_checkpoint(payload);
  EXPECT_EQ(sealed.size(), payload.size() + kCheckpointHeaderBytes);
  EXPECT_EQ(sealed.compare(0, 8, "PDEMCKPT"), 0);
  EXPECT_EQ(unseal_checkpoint(sealed, "x"), payload);
}

TEST(CheckpointFormat, EveryChangedByteOfThePayloadIsCaught) {
  const std::string sealed = seal_checkpoint(std::string(300, 'a'));
  for (std::size_t k = kCheckpointHeaderBytes; k < sealed.size(); ++k) {
    std::string damaged = sealed;
    damaged[k] ^= 0x10;
    const std::string what = error_of(damaged);
    ASSERT_NE(what.find("checksum mismatch"), std::string::npos) << "byte " << k << ": " << what;
    ASSERT_NE(what.find("step_000000001000.ckpt"), std::string::npos);
  }
}

TEST(CheckpointFormat, CutsHeadersAndVersionsAreCaught) {
  const std::string sealed = seal_checkpoint(std::string(300, 'a'));
  for (std::size_t keep : {std::size_t{0}, std::size_t{10}, kCheckpointHeaderBytes, sealed.size() - 1})
    EXPECT_FALSE(error_of(sealed.substr(0, keep)).empty()) << keep;
  EXPECT_NE(error_of(sealed.substr(0, 200)).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(sealed + "x").find("overlong"), std::string::npos);
  std::string other = sealed;
  other[0] = 'X';
  EXPECT_NE(error_of(other).find("not a polydem checkpoint"), std::string::npos);
  other = sealed;
  other[8] = 9;  // format version 9
  EXPECT_NE(error_of(other).find("format version 9"), std::string::npos) << error_of(other);
}

}  // namespace
}  // namespace polydem
