#pragma once
// The files every run leaves in its output directory, the contract later tools rely on:
//   final.csv     id,x,y,angle,vx,vy,omega per particle, in id order, every digit (round-trip exact)
//   summary.json  status ("finished", "stopped" or "failed", with the error and the step it
//                 failed at), particles, steps, threads, steps_alone, wall_seconds,
//                 particle_steps_per_second, stage_seconds{...}, state_hash, and the case's
//                 pipeline and variables
// A failed run writes its particles to failed_state.csv, not final.csv: no file of a failed run
// may be taken for a result.
#include <cstdint>
#include <string>

#include "../case/case_script.hpp"
#include "../io/particle_tables.hpp"
#include "simulation.hpp"

namespace polydem {

struct RunFacts {
  std::string case_path;
  unsigned threads = 1;
  double wall_seconds = 0;
  std::int64_t resumed_from_step = -1;  // the checkpoint's step when resumed; -1 otherwise
  std::string error;                    // why the run failed; empty for a run that did not
};

// "failed" (facts.error set), "stopped" (by a signal) or "finished".
const char* run_status(const Simulation& sim, const RunFacts& facts);
void write_summary_json(const std::string& path, const Simulation& sim, const CaseScript& script,
                        const RunFacts& facts);

}  // namespace polydem
