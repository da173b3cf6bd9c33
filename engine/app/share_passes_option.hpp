#pragma once
// `--share-passes auto|always`, shared by `polydem run` and `polydem bench`: whether steps may
// run on one thread while sharing them has not paid (Simulation::adaptive_sharing,
// sched/sharing_policy.hpp). Results are the same either way.
#include <optional>
#include <string>

namespace polydem {

// true for auto (adaptive), false for always; nothing for any other word.
inline std::optional<bool> parse_share_passes(const std::string& word) {
  if (word == "auto") return true;
  if (word == "always") return false;
  return std::nullopt;
}

inline const char* share_passes_expected() { return "--share-passes expects auto or always"; }

}  // namespace polydem
