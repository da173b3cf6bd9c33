#pragma once
// The step loop: executes a case script's commands in order, and on `run N` advances the
// pipeline of ARCHITECTURE.md section 1 N times, one timer per stage:
//
//   predict -> sources/walls -> broadphase -> narrowphase -> force law -> sum -> correct -> observe
//
// "sum" turns the per-contact forces into per-body totals, each body summing its own contacts in
// canonical order: no locks, and the same bits for any number of threads.
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "../case/case_script.hpp"
#include "../core/world.hpp"
#include "../sched/sharing_policy.hpp"
#include "../sched/task_system.hpp"
#include "ordered_pass.hpp"
#include "stage_timers.hpp"

namespace polydem {

// A run that cannot go on (non-finite state, a missing stage). The message says where and why;
// `step` and `particle` (the particle's id) say it as data where there is one (-1 where not).
struct SimulationError : std::runtime_error {
  explicit SimulationError(const std::string& what, long long step = -1, long long particle = -1)
      : std::runtime_error(what), step(step), particle(particle) {}
  long long step, particle;
};

// Told about progress after every step; may ask the run to stop early.
class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  // The step counter and the time are the finished step's; the bodies may already be predicted
  // for the next step (Simulation::fuse_steps), so a monitor reads counts, not the state.
  virtual void step_done(const World& world, long long done, long long total) = 0;
  // Asked after every step: true ends the run there (after a finished step) and skips the
  // rest of the case, as on Ctrl-C.
  virtual bool stop_requested() const { return false; }
};

class StateWriter;
class StateReader;

class Simulation {
 public:
  Simulation(const Registry& registry, TaskSystem& tasks);
  ~Simulation();

  World& world() { return world_; }
  const World& world() const { return world_; }
  TaskSystem& tasks() { return tasks_; }

  // Executes every command of the script; `monitor` may be null.
  void execute(CaseScript& script, RunMonitor* monitor);
  // Executes commands [first, end) of the script, in order, until a monitor stops a run. A
  // script may be executed in parts this way (its setup first, its runs later): the result is
  // the same as execute()'s. Clears interrupted() first.
  void execute_commands(CaseScript& script, std::size_t first, std::size_t end, RunMonitor* monitor);
  // Executes one command (Stage commands hand their stage over).
  void execute(Command& command, long long total_steps, RunMonitor* monitor);
  // Advances `steps` steps (stages missing by then get their defaults); with a settle rule,
  // stops early once the heap is at rest. Returns whether it settled (false without a rule).
  struct SettleRule {
    double tolerance = 1e-5;  // mean kinetic energy per heap particle over m g d
    double hold = 0.1;        // s
  };
  bool run(long long steps, long long total_steps, RunMonitor* monitor, const SettleRule* settle = nullptr);
  // Mean kinetic energy (translation and rotation) of the particles touching another particle,
  // over their mean m |g| d; +inf when there are none. The measure `until settled` uses.
  double heap_agitation() const;
  // When the last `run ... until settled` settled (s), if it did.
  std::optional<double> settled_time() const { return settled_time_; }
  bool settle_requested() const { return settle_requested_; }
  // Whether a monitor stopped the run before the case was done.
  bool interrupted() const { return interrupted_; }
  // Lets probes and outputs write their files; call once, at the end.
  void finish();

  const StageTimers& timers() const { return timers_; }
  long long steps_run() const { return steps_run_; }
  // The stages, for `polydem export` (which sets a case up without running it).
  const std::vector<std::unique_ptr<Source>>& sources() const { return sources_; }
  const std::vector<std::unique_ptr<Boundary>>& boundaries() const { return boundaries_; }
  const ForceLaw* force() const { return force_.get(); }
  // The probes and outputs in case order, each with its plugin's name.
  std::vector<std::pair<std::string, const Observer*>> observers() const;
  // Names of the plugins in use, by kind, for the summary.
  std::vector<std::pair<std::string, std::string>> pipeline() const;

  // Checkpoints (engine/sim/checkpoint_directory.hpp writes the files). `checkpoint` is called
  // after every finished step whose number is a multiple of `checkpoint_every` (0: never), and
  // after the step a stop request ended the run on.
  std::function<void(const Simulation&)> checkpoint;
  long long checkpoint_every = 0;
  // Where the script stands: the command being executed (a run), how many of its steps are
  // done, and whether it settled (then it is over whatever its step count).
  struct ScriptPosition {
    std::uint64_t command = 0;
    long long steps_done = 0;
    bool settled = false;
  };
  const ScriptPosition& position() const { return position_; }
  // Everything needed to go on from here: the script position, the world, this loop's own
  // counters (the settle rule's progress among them) and every stage's state, in stage order.
  void save_state(StateWriter& out) const;
  // Goes on with `script` from state that save_state wrote for the same script: rebuilds the
  // stages of the commands already done without letting them act (no source inserts again, no
  // wall is created again), restores the state, finishes the run command the checkpoint was
  // taken in without a new setup pass (it would change the forces the next step starts from)
  // and executes the rest. Throws StateError when the state does not fit the script.
  void resume(CaseScript& script, StateReader& state, RunMonitor* monitor);
  // resume's two halves: restore leaves the simulation exactly as save_state found it (a
  // second save_state writes the same bytes); go_on finishes the run command position() is in
  // (restored, or stopped by a monitor) and executes the rest. go_on clears interrupted() first.
  void restore(CaseScript& script, StateReader& state);
  void go_on(CaseScript& script, RunMonitor* monitor);

  // Where warnings and notes go (stderr by default), and the case's `print` lines (stdout).
  std::function<void(const std::string&)> warn, inform, print;

  // With more than one worker: run each step shared or on one thread, whichever has been
  // faster (SharingPolicy; `polydem run --share-passes auto`). Off by default, so that tests
  // exercise the threads on their small systems. Never changes a result.
  bool adaptive_sharing = false;
  const SharingPolicy& sharing() const { return sharing_; }

  // Run a step's sums and corrector in one pass with the next step's predictor and poses
  // whenever nothing looks at the bodies between the two steps: no observer acts (
  // Observer::observes_at), no checkpoint, state check or settle test falls due, the run goes
  // on and no stop was asked for. The threads are then woken twice a step instead of three
  // times (once with one_pass_per_step, below), and the bodies are read once for both. Never
  // changes a result (the kernels are the same, per body, in the same order); off only to test
  // that.
  bool fuse_steps = true;
  // How many steps ended in a pass fused with the next step's first.
  long long fused_steps() const { return fused_steps_; }
  // Run a step whose pair set did not change (no box left its skin, nothing came or went) in one
  // pass instead of two: each block of bodies is measured, loaded, summed and corrected (and
  // predicted and posed for the next step) while in cache, and the threads are woken and
  // awaited once a step (sim/ordered_pass.hpp). Never changes a result; off only to test that.
  bool one_pass_per_step = true;
  // How many times the bodies were put in spatial order (`sort every N`, core/spatial_order.hpp).
  long long sorts() const { return sorts_; }
  // How many steps ran in one pass.
  long long one_pass_steps() const { return one_pass_steps_; }
  const OrderedPass& ordered_pass() const { return ordered_; }

 private:
  // `act`: let a source insert and a boundary create its walls now (not when resuming).
  // `where`: the case line that made the stage (none for a default stage); an error the stage
  // throws as the run goes (observing, finishing, finding pairs) is reported at that line.
  void add_stage(const PluginInfo& info, std::unique_ptr<Stage> stage, bool act = true,
                 const CaseLocation* where = nullptr);
  // The steps of the current run command from position_.steps_done on; see run().
  bool advance(long long steps, long long total_steps, RunMonitor* monitor, const SettleRule* settle);
  void load_loop_state(StateReader& in);
  void load_stage_states(StateReader& in);
  void ensure_core_stages();
  void compute_forces();  // broadphase, then the contact pass
  // The broadphase's pair set, staged in the contact table; whether it changed.
  bool find_contacts();
  // History carried over (if `changed`), detection and force law, in one pass over the records.
  void contact_pass(bool changed);
  // A step's contact pass and sum pass as one (one_pass_per_step), for an unchanged pair set.
  void whole_step_pass(bool and_next_head);
  // What every per-body sum reads: the per-body index of the current pair set (rebuilt if it
  // is not), and one load per record; throws if the loads are not sized with the records.
  void check_sum_inputs();
  // Each body's force and torque: its contacts' loads in canonical order, and gravity.
  void sum_range(std::size_t begin, std::size_t end);
  // The stages' ranged kernels, as the passes call them.
  void detect_range(std::size_t begin, std::size_t end);
  void load_range(std::size_t begin, std::size_t end);
  void correct_range(std::size_t begin, std::size_t end);
  // One step; with `fuse_next`, its last pass also predicts and poses for the next one.
  void step(bool fuse_next);
  // Whether nothing looks at the bodies after step `step` (see fuse_steps).
  bool quiet_after(long long step, RunMonitor* monitor) const;
  // The force and torque sums of every body, with `and_correct` the corrector, and with
  // `and_next_head` the next step's predictor and poses, in one pass.
  void sum_forces(bool and_correct, bool and_next_head = false);
  // A step's first kernels, on bodies [begin, end): the predictor, then the poses (corners and
  // boxes) the broadphase is told of.
  void predict_range(std::size_t begin, std::size_t end);
  void pose_range(std::size_t begin, std::size_t end);
  // Puts the bodies in spatial order, at the start of every sort_every_-th step.
  void sort_bodies();
  void check_state() const;
  void check_overlaps() const;
  void check_domain() const;
  void check_timestep();
  // "stable estimate T s for the lightest of the N particles present": the force law's estimate
  // for the particles present now, so that a warning and a later error (after more were poured)
  // say why their numbers differ.
  std::string stable_estimate() const;

  const Registry& registry_;
  TaskSystem& tasks_;
  World world_;
  StageTimers timers_;
  std::vector<PassClock> clocks_;  // scratch of the fused passes' timers
  SharingPolicy sharing_;
  long long steps_run_ = 0;
  long long fused_steps_ = 0;
  long long one_pass_steps_ = 0;
  // `sort every N`: like LAMMPS's atom sorting, on by default, every 1000 steps: a large system
  // stored in random order runs far slower than sorted (bench/HISTORY.md, "engine/sim:
  // sort every 1000 by default").
  long long sort_every_ = 1000;
  long long sorts_ = 0;
  OrderedPass ordered_;
  bool alone_ = false;  // this step runs on the caller alone (adaptive sharing)

  std::unique_ptr<Broadphase> broadphase_;
  std::unique_ptr<Narrowphase> narrowphase_;
  std::unique_ptr<ForceLaw> force_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<std::unique_ptr<Source>> sources_;
  std::vector<std::unique_ptr<Boundary>> boundaries_;
  std::vector<std::unique_ptr<Observer>> observers_;
  std::vector<std::optional<CaseLocation>> observer_where_;  // per observer: its case line
  std::vector<std::optional<CaseLocation>> source_where_;    // per source: its case line
  std::optional<CaseLocation> broadphase_where_;
  // Calls f() and reports a std::exception out of it (not a CaseError) at `where`, naming the stage.
  template <class F>
  void at_line(const std::optional<CaseLocation>& where, const Stage* stage, F&& f);
  void observe_all();
  // Every stage in use, in the order the case declared them (a replaced one keeps its place):
  // the summary's pipeline and the order of the stages' checkpoint blocks.
  struct StageSlot {
    std::string kind, name;
    Stage* stage;
  };
  std::vector<StageSlot> slots_;
  PairList pairs_;                  // the broadphase's scratch, if it keeps no set of its own
  std::uint64_t staged_keys_ = ~0ull;  // the contact table's key_version after the last stage
  std::size_t checked_bodies_ = 0;  // body count when the time step was last checked
  bool warned_timestep_ = false;
  bool observed_start_ = false;
  bool head_done_ = false;           // the last step's pass predicted and posed this one
  std::uint64_t posed_layout_ = 0;   // the store's layout version the poses were made for
  std::optional<double> settled_time_;
  bool settle_requested_ = false;
  bool interrupted_ = false;
  ScriptPosition position_;
  std::optional<double> calm_since_;  // when the heap last became calm, in the current run
};

}  // namespace polydem
