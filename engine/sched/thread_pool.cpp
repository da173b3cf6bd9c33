#include "thread_pool.hpp"

#include <algorithm>

namespace polydem {

ThreadPoolTaskSystem::ThreadPoolTaskSystem(unsigned threads) : busy_(std::max(1u, threads), 0.0) {
  for (unsigned w = 1; w < std::max(1u, threads); ++w)
    helpers_.emplace_back([this, w] { helper_loop(w); });
}

ThreadPoolTaskSystem::~ThreadPoolTaskSystem() {
  {
    boost::lock_guard<boost::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : helpers_) t.join();
}

void ThreadPoolTaskSystem::run_blocks(unsigned worker) {
  for (;;) {
    const std::size_t b = next_block_.fetch_add(1, std::memory_order_relaxed);
    if (b >= blocks_) return;
    const std::size_t begin = b * grain_;
    try {
      (*fn_)(begin, std::min(n_, begin + grain_), worker);
    } catch (...) {
      boost::lock_guard<boost::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_block_.store(blocks_, std::memory_order_relaxed);  // stop handing out work
    }
  }
}

void ThreadPoolTaskSystem::helper_loop(unsigned worker) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      boost::unique_lock<boost::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    const auto start = Clock::now();
    run_blocks(worker);
    busy_[worker] = seconds_since(start);
    {
      boost::lock_guard<boost::mutex> lock(mutex_);
      if (--busy_helpers_ == 0) done_.notify_one();
    }
  }
}

void ThreadPoolTaskSystem::parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) {
  if (grain == 0) grain = 1;
  const std::size_t blocks = block_count(n, grain);
  if (blocks == 0) return;
  const auto start = Clock::now();
  if (blocks == 1 || helpers_.empty()) {  // not worth waking anyone
    SerialTaskSystem().parallel_for(n, grain, fn);
    charge_serial_call(seconds_since(start));
    return;
  }
  {
    boost::lock_guard<boost::mutex> lock(mutex_);
    fn_ = &fn;
    n_ = n;
    grain_ = grain;
    blocks_ = blocks;
    next_block_.store(0, std::memory_order_relaxed);
    error_ = nullptr;
    busy_helpers_ = static_cast<unsigned>(helpers_.size());
    ++generation_;
  }
  wake_.notify_all();
  const auto own_start = Clock::now();
  run_blocks(0);
  busy_[0] = seconds_since(own_start);
  std::exception_ptr error;
  {
    boost::unique_lock<boost::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_helpers_ == 0; });
    error = error_;
    fn_ = nullptr;
  }
  // The helpers wrote their busy time before counting themselves done, under the mutex.
  account_.wall += seconds_since(start);
  for (double b : busy_) account_.work += b;
  account_.critical += *std::max_element(busy_.begin(), busy_.end());
  ++account_.calls;
  if (error) std::rethrow_exception(error);
}

}  // namespace polydem
