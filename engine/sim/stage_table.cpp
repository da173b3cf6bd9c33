#include "stage_table.hpp"

#include <iomanip>

namespace polydem {

AmdahlEstimate amdahl_estimate(const StageTimers& t) {
  AmdahlEstimate e;
  for (std::size_t k = 0; k < kStageParts; ++k) {
    e.serial += t.serial(k);
    e.work += t.parallel(k).work;
    e.critical += t.parallel(k).critical;
    e.loop_wall += t.parallel(k).wall;
  }
  return e;
}

void print_stage_table(std::ostream& out, const StageTimers& t, unsigned threads, double wall) {
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << "stage        seconds  share   serial  in loops     work  imbalance\n" << std::fixed;
  for (std::size_t k = 0; k < kStageParts; ++k) {
    const ParallelAccount& p = t.parallel(k);
    // Imbalance: the busiest worker's time over the mean worker's, 1.00 when perfectly even.
    const double mean = p.work / threads;
    out << "  " << std::left << std::setw(11) << kStagePartNames[k] << std::right << std::setprecision(3)
        << std::setw(8) << t.seconds(k) << std::setprecision(1) << std::setw(6)
        << (t.total() > 0 ? 100 * t.seconds(k) / t.total() : 0.0) << "%" << std::setprecision(3) << std::setw(9)
        << t.serial(k) << std::setw(10) << p.wall << std::setw(9) << p.work;
    if (threads > 1 && mean > 0) out << std::setprecision(2) << std::setw(11) << p.critical / mean;
    out << "\n";
  }
  const AmdahlEstimate e = amdahl_estimate(t);
  out << std::setprecision(3) << "  " << std::left << std::setw(11) << "total" << std::right << std::setw(8)
      << t.total() << "        " << std::setw(9) << e.serial << std::setw(10) << e.loop_wall << std::setw(9) << e.work
      << "\n  wall " << wall << " s on " << threads << " thread" << (threads > 1 ? "s" : "") << "\n";
  out << std::setprecision(2) << "  Amdahl: serial " << 100 * e.serial / e.one_thread() << "% of one thread's "
      << std::setprecision(3) << e.one_thread() << " s; predicted speedup on 2 threads " << std::setprecision(2)
      << e.amdahl_speedup(2);
  if (threads > 1)
    out << ", with this run's imbalance " << e.balanced_speedup() << ", measured over one thread's predicted time "
        << e.one_thread() / t.total() << " (wake-ups and waits: " << std::setprecision(3)
        << e.loop_wall - e.critical << " s)";
  out << "\n";
  out.flags(flags);
  out.precision(precision);
}

void print_sharing(std::ostream& out, const SharingPolicy& policy) {
  if (policy.steps() == 0) return;
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << "  sharing: " << policy.alone_steps() << " of " << policy.steps()
      << " steps ran on one thread (where that was faster, and to time it)" << std::setprecision(3);
  if (policy.step_time(true) >= 0 && policy.step_time(false) >= 0)
    out << "; last timing: mean step " << 1e3 * policy.step_time(true) << " ms alone, " << 1e3 * policy.step_time(false)
        << " ms shared, so now " << (policy.prefers_alone() ? "alone" : "shared");
  out << "; --share-passes always shares every step\n";
  out.flags(flags);
  out.precision(precision);
}

}  // namespace polydem
