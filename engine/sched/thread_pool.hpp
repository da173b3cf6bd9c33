#pragma once
// A pool of Boost.Thread workers behind the TaskSystem interface. The calling thread works too,
// so `threads N` means N threads busy in a parallel_for.
//
// Built for a 2-vCPU virtual machine, where waking a sleeping thread takes tens of microseconds
// (an interrupt through the hypervisor; bench/HISTORY.md, "engine/sched/thread_pool.hpp: a
// caller that never waits for a wake-up") and nothing may spin:
//
//   * Idle workers sleep on a condition variable; nobody spins.
//   * set_alone(true) runs every pass on the caller until it is cleared: the engine does so
//     for small systems, whose steps sharing made slower (sched/sharing_policy.hpp).
//   * The caller never waits for a worker that has not started: it waits for unfinished
//     *blocks*, not for workers. A helper that wakes after the caller has done every block
//     finds nothing left and goes back to sleep; the caller has long returned. So a pass too
//     small to share costs the caller one notify, not a wake-up round trip.
//   * Each worker owns a segment of the blocks (worker w: the w-th of W equal parts) and takes
//     its own blocks first, front to back, then helps the others with theirs. The same worker
//     thus meets the same contacts and bodies step after step, and they stay in its core's
//     cache (dynamic hand-out from one counter mixes them between cores every pass, and the
//     cache misses cost time: bench/HISTORY.md, "engine/sched/thread_pool.hpp: a segment of
//     the blocks per worker"). Uneven blocks still balance.
//
// Which worker runs a block never changes what the block computes (task_system.hpp), so none
// of this touches results.
//
// Claims are made by compare-and-swap on cursors that carry the job's generation: a worker
// that read an old job's description can never claim a block of a newer one.
#include <atomic>
#include <boost/thread/condition_variable.hpp>
#include <boost/thread/mutex.hpp>
#include <boost/thread/thread.hpp>
#include <exception>
#include <memory>
#include <vector>

#include "task_system.hpp"

namespace polydem {

class ThreadPoolTaskSystem final : public TaskSystem {
 public:
  explicit ThreadPoolTaskSystem(unsigned threads);
  ~ThreadPoolTaskSystem() override;
  ThreadPoolTaskSystem(const ThreadPoolTaskSystem&) = delete;
  ThreadPoolTaskSystem& operator=(const ThreadPoolTaskSystem&) = delete;

  unsigned workers() const override { return static_cast<unsigned>(helpers_.size()) + 1; }
  void parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) override;
  void set_alone(bool alone) override { alone_ = alone; }

 private:
  // One worker's segment of the current job: the next block to hand out, packed with the
  // job's generation (high 32 bits) so that a claim by CAS fails once the job is replaced.
  struct alignas(64) Segment {
    std::atomic<std::uint64_t> cursor{0};
    std::atomic<std::size_t> end{0};
  };
  // Per-worker seconds inside blocks of the current job; each worker writes only its own.
  struct alignas(64) Busy {
    double seconds = 0;
  };

  void helper_loop(unsigned worker);
  // Claims and runs blocks of job `generation` (own segment first) until none are left.
  void work_on(std::uint32_t generation, unsigned worker);
  bool claim(std::uint32_t generation, unsigned segment, std::size_t& block);
  void finish_block();

  std::vector<boost::thread> helpers_;
  std::unique_ptr<Segment[]> segments_;
  std::unique_ptr<Busy[]> busy_;

  // The job. Atomics because a late worker may read them while the next job is being written;
  // what it read is only used if its claim (a CAS on a cursor of the same generation) succeeds.
  std::atomic<const RangeFn*> fn_{nullptr};
  std::atomic<std::size_t> n_{0}, grain_{1};
  std::atomic<std::uint32_t> generation_{0};
  std::atomic<std::size_t> unfinished_{0};  // blocks of the job not yet done
  std::atomic<bool> failed_{false};         // a block threw: the remaining blocks are skipped

  boost::mutex mutex_;
  boost::condition_variable wake_, done_;
  bool alone_ = false;        // read and written by the calling thread only
  bool stopping_ = false;     // under mutex_
  std::exception_ptr error_;  // under mutex_
};

}  // namespace polydem
