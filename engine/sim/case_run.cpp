#include "case_run.hpp"

#include <cstdio>
#include <stdexcept>

#include "../core/state_stream.hpp"
#include "../io/atomic_file.hpp"
#include "run_report.hpp"
#include "../sched/thread_pool.hpp"

namespace polydem {

std::string default_out_dir(const std::string& case_path) {
  std::string stem = case_path.substr(case_path.find_last_of('/') + 1);
  if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".case") stem.resize(stem.size() - 5);
  return "out/" + stem;
}

CaseRun::CaseRun(const Registry& registry, CaseScript script, const CaseRunOptions& options,
                 const std::function<void(const std::string&)>& warn)
    : options_(options), script_(std::move(script)), checkpoints_(options.out_dir), warn_(warn) {
  make_directories(options_.out_dir);
  lock_ = std::make_unique<OutputLock>(options_.out_dir);
  tasks_ = std::make_unique<ThreadPoolTaskSystem>(options_.threads);
  sim_ = std::make_unique<Simulation>(registry, *tasks_);
  sim_->adaptive_sharing = options_.adaptive_sharing;
  sim_->world().output_dir = options_.out_dir;
  sim_->checkpoint_every = options_.checkpoint_every >= 0 ? options_.checkpoint_every : script_.checkpoint_every;
  // Checkpoints describe the script's course; steps of the caller's own would make one that no
  // resume of the script reproduces (extra_steps() says so once).
  sim_->checkpoint = [this](const Simulation& s) {
    if (off_script_) return;
    last_checkpoint_ = checkpoints_.write(s, script_);
    last_checkpoint_step_ = s.world().step;
  };
  if (options_.resume) {
    LoadedCheckpoint loaded;
    try {
      loaded = load_newest_checkpoint(checkpoints_, warn_);
    } catch (const StateError& e) {
      throw NoCheckpoint(e.what());
    }
    restore_from_checkpoint(*sim_, script_, loaded);
    resumed_from_step_ = loaded.step;
    resumed_from_ = loaded.path;
    next_ = sim_->position().command + 1;
    pending_ = true;
  } else {
    // They describe the run whose outputs this one overwrites: resuming from them would mix two
    // runs. They are moved aside, not deleted: they may be all a long run leaves.
    stale_removed_ = checkpoints_.set_aside(stale_moved_to_);
  }
}

CaseRun::~CaseRun() = default;

bool CaseRun::script_done() const { return !pending_ && next_ >= script_.commands.size(); }

void CaseRun::run_setup(RunMonitor* monitor) {
  if (pending_) return;
  std::size_t first_run = next_;
  while (first_run < script_.commands.size() && script_.commands[first_run].type != CommandType::Run) ++first_run;
  sim_->execute_commands(script_, next_, first_run, monitor);
  next_ = first_run;
}

void CaseRun::run_script(RunMonitor* monitor) {
  if (pending_) sim_->go_on(script_, monitor);
  else sim_->execute_commands(script_, next_, script_.commands.size(), monitor);
  pending_ = sim_->interrupted();
  next_ = pending_ ? sim_->position().command + 1 : script_.commands.size();
  // The end of every run leaves a checkpoint, so that a finished run can go on with new commands
  // (read_checkpoint). Only of the script's own course, after a step, and when the case ends
  // with its 'run' line: a checkpoint is taken in a run command, and --resume requires one.
  const bool ends_in_a_run = !script_.commands.empty() && script_.commands.back().type == CommandType::Run;
  // (The last step's may be written already, by checkpoint_every.)
  if (!pending_ && !off_script_ && ends_in_a_run && sim_->steps_run() > 0 &&
      last_checkpoint_step_ != sim_->world().step) {
    try {
      last_checkpoint_ = checkpoints_.write(*sim_, script_);
      last_checkpoint_step_ = sim_->world().step;
    } catch (const std::exception& e) {
      if (warn_) warn_(std::string("the end-of-run checkpoint could not be written: ") + e.what());
    }
  }
}

std::string CaseRun::pending_run() const {
  if (!pending_) return {};
  const Command& c = script_.commands[sim_->position().command];
  return "the case's 'run' on line " + std::to_string(c.where.line) + " was stopped after " +
         std::to_string(sim_->position().steps_done) + " of its " + std::to_string(c.steps) +
         " steps: finish it with run_script() first, then run steps of your own";
}

bool CaseRun::extra_steps(long long steps, RunMonitor* monitor, const Simulation::SettleRule* settle) {
  if (pending_) throw std::logic_error(pending_run());
  went_off_script();
  return sim_->run(steps, steps, monitor, settle);
}

void CaseRun::extra_command(Command& command) {
  went_off_script();
  sim_->execute(command, 0, nullptr);
}

void CaseRun::went_off_script() {
  if (!off_script_ && sim_->checkpoint_every > 0 && warn_)
    warn_("no more checkpoints: steps, commands or changes outside the case's own lines take a course no resume "
          "of the case can reproduce");
  off_script_ = true;
}

void CaseRun::finish_observers() {
  if (observers_finished_) return;
  observers_finished_ = true;
  sim_->finish();
}

void CaseRun::write_results(double wall_seconds, const std::string& error) {
  // A failed run's particles are evidence, not a result: they go under a name that says so.
  const std::string state = error.empty() ? "/final.csv" : "/failed_state.csv";
  const std::string other = error.empty() ? "/failed_state.csv" : "/final.csv";
  write_final_csv(options_.out_dir + state, sim_->world().bodies);
  std::remove((options_.out_dir + other).c_str());  // an earlier run's, which would contradict this one
  write_summary_json(options_.out_dir + "/summary.json", *sim_, script_,
                     {script_.path, options_.threads, wall_seconds, resumed_from_step_, error});
}

}  // namespace polydem
