#pragma once
// The end-of-run breakdown (like LAMMPS's): per stage its seconds, the part outside parallel
// loops (serial), the parallel loops' wall time and work, the load imbalance between workers,
// and from these the speedup Amdahl's law predicts. On a 2-vCPU virtual machine measured
// two-thread times vary between runs; the prediction from the timers is the steadier figure.
#include <ostream>

#include "../sched/sharing_policy.hpp"
#include "stage_timers.hpp"

namespace polydem {

struct AmdahlEstimate {
  double serial = 0;     // s outside parallel loops
  double work = 0;       // s of loop work, all workers together (one thread's time for it)
  double critical = 0;   // s of the busiest worker, summed over loops
  double loop_wall = 0;  // s inside loops
  // One thread's time for the whole step loop, predicted: serial + work.
  double one_thread() const { return serial + work; }
  // Amdahl's bound for `threads` threads with perfect balance and free synchronisation.
  double amdahl_speedup(unsigned threads) const { return one_thread() / (serial + work / threads); }
  // What this run's balance allowed: serial + critical path, without the wake-up costs.
  double balanced_speedup() const { return one_thread() / (serial + critical); }
};

AmdahlEstimate amdahl_estimate(const StageTimers& timers);
void print_stage_table(std::ostream& out, const StageTimers& timers, unsigned threads, double wall);
// How many steps ran on one thread and why (sched/sharing_policy.hpp); nothing when the policy
// timed no step (one thread, or --share-passes always).
void print_sharing(std::ostream& out, const SharingPolicy& policy);

}  // namespace polydem
