#pragma once
// A pool of Boost.Thread workers behind the TaskSystem interface. The calling thread works too,
// so `threads N` means N threads busy in a parallel_for. Idle workers sleep on a condition
// variable (no spinning: on a 2-vCPU virtual machine a spinning worker steals the other
// thread's core). Blocks are handed out by an atomic counter, so uneven blocks balance.
#include <atomic>
#include <boost/thread/condition_variable.hpp>
#include <boost/thread/mutex.hpp>
#include <boost/thread/thread.hpp>
#include <exception>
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

 private:
  void helper_loop(unsigned worker);
  void run_blocks(unsigned worker);

  std::vector<boost::thread> helpers_;
  boost::mutex mutex_;
  boost::condition_variable wake_, done_;
  // The job being run; written under the mutex before `generation_` advances.
  const RangeFn* fn_ = nullptr;
  std::size_t n_ = 0, grain_ = 1, blocks_ = 0;
  std::atomic<std::size_t> next_block_{0};
  std::uint64_t generation_ = 0;
  unsigned busy_helpers_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<double> busy_;  // per worker, seconds in the current call; each writes its own slot
};

}  // namespace polydem
