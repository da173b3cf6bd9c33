#include "run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

#include "../core/fnv1a.hpp"
#include "../io/atomic_file.hpp"
#include "../io/json_text.hpp"
#include "stage_table.hpp"

namespace polydem {
const char* run_status(const Simulation& sim, const RunFacts& facts) {
  if (!facts.error.empty()) return "failed";
  return sim.interrupted() ? "stopped" : "finished";
}

void write_summary_json(const std::string& path, const Simulation& sim, const CaseScript& script,
                        const RunFacts& facts) {
  const World& w = sim.world();
  const std::size_t particles = w.bodies.mobile_count();
  const long long steps = sim.steps_run();
  std::size_t touching = 0;
  for (const Contact& c : w.contacts.records()) touching += c.touching;
  // After --resume the wall clock is this call's: so is the rate's step count.
  const long long now = facts.resumed_from_step >= 0 ? w.step - facts.resumed_from_step : steps;
  const double rate = facts.wall_seconds > 0 ? static_cast<double>(particles) * now / facts.wall_seconds : 0.0;
  write_file_atomically(path, [&](std::ostream& out) {
    out << "{\n";
    out << "  \"status\": " << json_string(run_status(sim, facts)) << ",\n";
    if (!facts.error.empty()) {
      // The step the failure happened in: the clock has counted it, the run's tally not.
      out << "  \"error\": " << json_string(facts.error) << ",\n";
      out << "  \"failed_at_step\": " << w.step << ",\n";
    }
    out << "  \"case\": " << json_string(facts.case_path) << ",\n";
    out << "  \"particles\": " << particles << ",\n";
    out << "  \"fixed_bodies\": " << w.bodies.size() - particles << ",\n";
    out << "  \"steps\": " << steps << ",\n";
    out << "  \"time\": " << json_number(w.time) << ",\n";
    out << "  \"timestep\": " << json_number(w.dt) << ",\n";
    out << "  \"threads\": " << facts.threads << ",\n";
    // Steps the sharing policy ran on one thread (--share-passes auto); 0 with always.
    out << "  \"steps_alone\": " << sim.sharing().alone_steps() << ",\n";
    out << "  \"wall_seconds\": " << json_number(facts.wall_seconds) << ",\n";
    out << "  \"particle_steps_per_second\": " << json_number(rate) << ",\n";
    out << "  \"contacts\": " << touching << ",\n";
    out << "  \"candidate_pairs\": " << w.contacts.size() << ",\n";
    out << "  \"removed_particles\": " << w.removed_particles << ",\n";
    if (facts.resumed_from_step >= 0)
      out << "  \"resumed_from_step\": " << facts.resumed_from_step << ",\n  \"steps_since_resume\": " << now << ",\n";
    out << "  \"interrupted\": " << (sim.interrupted() ? "true" : "false") << ",\n";
    if (sim.settle_requested()) {
      out << "  \"settled\": " << (sim.settled_time() ? "true" : "false") << ",\n";
      out << "  \"settled_time\": " << (sim.settled_time() ? json_number(*sim.settled_time()) : "null") << ",\n";
    }
    out << "  \"stage_seconds\": {";
    for (std::size_t k = 0; k < kStageParts; ++k)
      out << (k ? ", " : "") << json_string(kStagePartNames[k]) << ": " << json_number(sim.timers().seconds(k));
    out << "},\n";
    // Per stage: seconds outside parallel loops, inside them, the loops' work summed over
    // workers and the busiest worker's share (see sim/stage_table.hpp), and the prediction.
    out << "  \"stage_parallel\": {";
    for (std::size_t k = 0; k < kStageParts; ++k) {
      const ParallelAccount& p = sim.timers().parallel(k);
      out << (k ? ", " : "") << json_string(kStagePartNames[k]) << ": {\"serial\": " << json_number(sim.timers().serial(k))
          << ", \"in_loops\": " << json_number(p.wall) << ", \"work\": " << json_number(p.work)
          << ", \"critical\": " << json_number(p.critical) << ", \"loops\": " << p.calls << "}";
    }
    const AmdahlEstimate amdahl = amdahl_estimate(sim.timers());
    out << "},\n  \"amdahl_speedup_2_threads\": " << json_number(amdahl.amdahl_speedup(2)) << ",\n";
    out << "  \"pipeline\": [";
    bool first = true;
    for (const auto& [kind, name] : sim.pipeline()) {
      out << (first ? "" : ", ") << "{\"kind\": " << json_string(kind) << ", \"plugin\": " << json_string(name) << "}";
      first = false;
    }
    out << "],\n";
    out << "  \"variables\": {";
    first = true;
    for (const auto& [name, value] : script.variables) {
      out << (first ? "" : ", ") << json_string(name) << ": " << json_string(value);
      first = false;
    }
    out << "},\n";
    out << "  \"state_hash\": " << json_string(hash_text(state_hash(w.bodies))) << "\n";
    out << "}\n";
  });
}

}  // namespace polydem
