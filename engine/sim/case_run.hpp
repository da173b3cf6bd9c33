#pragma once
// One case run in one output directory: what `polydem run` does and what the Python module's
// Simulation does, written once so that the two cannot differ.
//
//   CaseRun run(registry, std::move(script), options);  // locks OUT, clears or loads checkpoints
//   run.run_script(monitor);                           // the case's commands not yet executed
//   run.finish_observers();                            // the probes' and outputs' files
//   run.write_results(wall, error);                    // final.csv, summary.json
//
// The script is a cursor: its commands execute once each, in order, whether in one call or in
// parts (run_setup() first, then run_script(); a stopped run goes on where it stopped). Steps
// run outside the script (Simulation::run through extra_steps()) are the caller's; after them
// no checkpoint is written, since no resume of the script could reproduce them.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "../case/case_script.hpp"
#include "checkpoint_directory.hpp"
#include "../io/output_lock.hpp"
#include "../sched/task_system.hpp"
#include "simulation.hpp"

namespace polydem {

// --resume found no checkpoint to go on from (none, or every one damaged): the message lists
// what was tried.
struct NoCheckpoint : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// out/<case name without .case>: where a run writes when no --out (or out=) is given.
std::string default_out_dir(const std::string& case_path);

struct CaseRunOptions {
  unsigned threads = 1;
  std::string out_dir;
  bool resume = false;            // go on from the newest whole checkpoint in OUT/checkpoint/
  long long checkpoint_every = -1;  // -1: as the case says
  bool adaptive_sharing = true;   // --share-passes auto
};

class CaseRun {
 public:
  // Creates and locks OUT (throws std::runtime_error naming it, or the run holding it); with
  // `resume`, loads the newest checkpoint (NoCheckpoint) and restores it (StateError when it
  // does not fit the case; nothing is changed then), else removes an earlier run's checkpoints. `warn` hears about damaged checkpoints skipped.
  CaseRun(const Registry& registry, CaseScript script, const CaseRunOptions& options,
          const std::function<void(const std::string&)>& warn);
  ~CaseRun();

  Simulation& sim() { return *sim_; }
  const Simulation& sim() const { return *sim_; }
  CaseScript& script() { return script_; }
  const CaseScript& script() const { return script_; }
  const CaseRunOptions& options() const { return options_; }

  // Executes the commands before the first `run` line (the setup), if not yet executed.
  void run_setup(RunMonitor* monitor);
  // Executes every command not yet executed, finishing first the run command a checkpoint or a
  // stop left half done. Returns when the script is done or a monitor stopped it (interrupted()).
  void run_script(RunMonitor* monitor);
  // Whether every command has executed.
  bool script_done() const;
  // Whether a run command of the script is half done (a stop or a restored checkpoint left it).
  bool run_pending() const { return pending_; }
  // What is pending, as a message refusing steps of one's own ("" when nothing is).
  std::string pending_run() const;
  // Steps outside the script: Simulation::run(steps) with this run's bookkeeping. Refused
  // (std::logic_error) while a run command of the script is half done.
  bool extra_steps(long long steps, RunMonitor* monitor, const Simulation::SettleRule* settle);
  // A command of the caller's own (a stage line replacing the force law, say), executed now.
  // Like extra_steps, it takes the run off the script's course: no checkpoint after it.
  void extra_command(Command& command);
  // The caller changed the state (moved particles): off the script's course as well.
  void went_off_script();
  bool ran_off_script() const { return off_script_; }

  // Lets probes and outputs write their files; once (later calls do nothing).
  void finish_observers();
  bool observers_finished() const { return observers_finished_; }
  // Writes final.csv (failed_state.csv when `error` is set: a failed run's particles are not a
  // result) and summary.json. Throws std::runtime_error when a file cannot be written.
  void write_results(double wall_seconds, const std::string& error);

  std::int64_t resumed_from_step() const { return resumed_from_step_; }  // -1 unless resumed
  const std::string& resumed_from() const { return resumed_from_; }      // the checkpoint's path
  // Checkpoints of an earlier run found in OUT/checkpoint/ and moved aside, and where to.
  std::size_t stale_checkpoints_moved() const { return stale_removed_; }
  const std::string& stale_checkpoints_moved_to() const { return stale_moved_to_; }
  const std::string& last_checkpoint() const { return last_checkpoint_; }
  const CheckpointDirectory& checkpoints() const { return checkpoints_; }

 private:
  CaseRunOptions options_;
  CaseScript script_;
  std::unique_ptr<OutputLock> lock_;  // held until the run's last file is written
  std::unique_ptr<TaskSystem> tasks_;
  std::unique_ptr<Simulation> sim_;
  CheckpointDirectory checkpoints_;
  std::size_t next_ = 0;       // the first command not yet started
  bool pending_ = false;       // the command before next_ is a run not yet done
  bool off_script_ = false;
  bool observers_finished_ = false;
  std::int64_t resumed_from_step_ = -1;
  std::string resumed_from_, last_checkpoint_, stale_moved_to_;
  std::int64_t last_checkpoint_step_ = -1;  // the step last_checkpoint_ holds
  std::size_t stale_removed_ = 0;
  std::function<void(const std::string&)> warn_;
};

}  // namespace polydem
