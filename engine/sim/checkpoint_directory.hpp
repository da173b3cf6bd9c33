#pragma once
// A run's checkpoints, in OUT/checkpoint/: step_<step, 12 digits>.ckpt, each written whole
// under a temporary name, fsynced and renamed, the newest two kept. Loading takes the newest
// file that is whole (size and checksum, checkpoint_format.hpp) and falls back to the one
// before, saying why. A payload is the case's resolved commands, then Simulation::save_state.
#include <functional>
#include <string>
#include <vector>

#include "case/case_script.hpp"
#include "simulation.hpp"

namespace polydem {

struct CheckpointFile {
  std::string path;
  std::int64_t step;
};

class CheckpointDirectory {
 public:
  explicit CheckpointDirectory(const std::string& out_dir) : dir_(out_dir + "/checkpoint") {}
  const std::string& path() const { return dir_; }
  // Writes a checkpoint of `sim`, which runs `script`, and removes all but the newest two.
  // Returns the new file's path; throws std::runtime_error when it cannot be written.
  std::string write(const Simulation& sim, const CaseScript& script) const;
  std::vector<CheckpointFile> list() const;  // newest (highest step) first
  // Moves every checkpoint aside, into OUT/checkpoint.earlier.N/ (the first N free), for a run
  // that starts over into this directory: they describe another run, so this one must not mix
  // with them, but no checkpoint is deleted that the user did not delete. Returns how many
  // moved and, in `moved_to`, where. Throws std::runtime_error when they cannot be moved.
  std::size_t set_aside(std::string& moved_to) const;

 private:
  std::string dir_;
};

// A checkpoint read back whole, not yet applied.
struct LoadedCheckpoint {
  std::string path;
  std::int64_t step = 0;
  std::string payload;
};

// The newest checkpoint that is whole; each damaged one is reported to `warn` and skipped.
// Throws StateError when there is none to use (the message lists what was tried).
LoadedCheckpoint load_newest_checkpoint(const CheckpointDirectory& dir, const std::function<void(const std::string&)>& warn);

// Checks that `script` is the checkpoint's case (throws StateError naming the first line that
// differs), then restores `sim` to it (Simulation::restore); go_on() then finishes the run.
void restore_from_checkpoint(Simulation& sim, CaseScript& script, const LoadedCheckpoint& checkpoint);
// restore_from_checkpoint, then Simulation::go_on: see Simulation::resume.
void resume_from_checkpoint(Simulation& sim, CaseScript& script, const LoadedCheckpoint& checkpoint, RunMonitor* monitor);

// The payload for `sim` running `script` (what write() seals), for tests.
std::string checkpoint_payload(const Simulation& sim, const CaseScript& script);

}  // namespace polydem
