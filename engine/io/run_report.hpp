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
#include "../sim/simulation.hpp"

namespace polydem {

// Store indices of the mobile particles, sorted by id: the order every table is written in.
std::vector<std::size_t> mobile_in_id_order(const ParticleStore& bodies);

// FNV-1a over the exact bytes of x, y, angle, vx, vy, omega of every mobile particle, taken in
// id order: independent of how particles are stored, equal only for bit-identical states.
std::uint64_t state_hash(const ParticleStore& bodies);
std::string hash_text(std::uint64_t hash);  // "0x" and 16 hex digits

void write_final_csv(const std::string& path, const ParticleStore& bodies);

// The world-frame corners of body i, from its position and angle (none for a disc).
std::vector<Vec2> outline(const World& world, std::size_t i);

// outlines.csv: id,k,x,y, the world-frame corners of every polygon among `order` (discs have
// none), as particles_csv writes it and `source file ... outlines` reads it back.
void write_outlines_csv(std::ostream& out, const World& world, const std::vector<std::size_t>& order);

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
