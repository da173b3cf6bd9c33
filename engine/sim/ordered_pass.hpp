#pragma once
// A whole step in one parallel pass: detection, force law, sums, corrector and the next
// step's predictor and poses, block by block, with one wake-up and one wait a step instead of two.
//
// Why it is allowed. The records are sorted by (i, j), i < j, so the records of body block
// [b0, b1) are those whose i lies in it, and every contact of a body b has i <= b. Walking the
// blocks in order, once the records of blocks up to B are done, every contact of B's bodies is
// done: their sums can be made, and their correction and poses cannot change a pair still to
// be measured (that pair would involve a body of B with i beyond B, impossible).
//
// With several threads the bodies are cut into one segment per thread, each walked in order by
// its own item. A block whose bodies have contacts with a body of an earlier segment (a row of
// the packing above the cut, or a wall, whose records come first) needs that segment's records
// up to the latest such contact: the segment publishes how far its records are done after each
// block, and a block whose needs are not met yet is set aside and done at the segment's end,
// waiting (asleep, never spinning) only if the other segment is still short of it. Walls are
// the first bodies, so their records are done first and hold nobody back.
//
// Results are those of the two passes: every kernel still runs on each item on its own, and
// each body sums its contacts in canonical order. Where the segments are cut changes no bit;
// the cut follows when each segment finished, so that the threads finish together (no block
// is handed from one thread to another here).
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "../core/contact_table.hpp"
#include "../sched/task_system.hpp"
#include "fused_pass.hpp"
#include "stage_timers.hpp"

namespace polydem {

class OrderedPass {
 public:
  // Runs `contact_kernels` on the records and then `body_kernels` on the bodies of every body
  // block, in `segments` items (at most the task system's workers; 1 walks all on the caller).
  // The table's per-body index must be current for `bodies` bodies. Charges the pass to the
  // kernels' parts in proportion to what they measured.
  void run(TaskSystem& tasks, unsigned segments, const ContactTable& table, std::size_t bodies,
           std::initializer_list<PassKernel> contact_kernels, std::initializer_list<PassKernel> body_kernels,
           StageTimers& timers);
  // Where the segments were cut in the last pass (segments + 1 body indices).
  const std::vector<std::size_t>& split() const { return cut_->split; }
  // Body blocks so far whose kernels waited for another segment's records (set aside, or asleep).
  std::uint64_t deferred_blocks() const { return deferred_total_; }
  // Of those, how many found the other segment short of them and slept.
  std::uint64_t waits() const { return waits_total_; }

 private:
  struct alignas(64) Progress {
    std::atomic<std::size_t> records{0};  // the segment's records [record_split_[k], records) are done
    std::atomic<bool> tail_done{false};   // and its tail's, [tail_record_[k], record_split_[k + 1])
  };
  struct Job;
  void run_segment(const Job& job, std::size_t k);
  // Whether every record that a contact of bodies [b0, b1) has in an earlier segment is done.
  // Notes the earliest record past the previous segment's first block that it needs.
  bool ready(const ContactTable& table, std::size_t k, std::size_t b0, std::size_t b1);
  void published();  // wakes a waiting segment, if there is one
  // Moves the cuts a part of the way towards equal measured time per segment.
  void rebalance(std::size_t bodies);

  struct Cut {
    std::vector<std::size_t> split;   // segments + 1 body indices
    std::vector<std::size_t> needed;  // per segment: the earliest record its successor needed
  };
  Cut alone_cut_, shared_cut_;
  std::vector<std::size_t> next_split_;  // rebalance's scratch
  Cut* cut_ = &alone_cut_;
  std::vector<std::size_t> record_split_;             // the records' cut: records_from(split)
  std::vector<std::size_t> tail_body_, tail_record_;  // where each segment's tail starts
  std::unique_ptr<Progress[]> progress_;
  std::size_t progress_size_ = 0;
  std::vector<PassClock> clocks_;  // one per segment; ticks[kWaitSlot]: time asleep
  std::vector<double> finish_;     // per segment: ticks from handing the pass out to its end
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> set_aside_;
  std::uint64_t deferred_total_ = 0, waits_total_ = 0;
  std::atomic<std::uint64_t> waits_{0};
  std::mutex mutex_;
  std::condition_variable advanced_;
  std::atomic<int> waiters_{0};
  std::atomic<bool> aborted_{false};  // a kernel threw: nobody waits any longer
};

}  // namespace polydem
