#include "thread_pool.hpp"

#include <algorithm>
#include <stdexcept>

namespace polydem {
namespace {

constexpr std::uint64_t kClosed = 0xffffffffu;  // a cursor index no segment reaches

constexpr std::uint64_t cursor(std::uint32_t generation, std::uint64_t block) {
  return (static_cast<std::uint64_t>(generation) << 32) | block;
}

}  // namespace

ThreadPoolTaskSystem::ThreadPoolTaskSystem(unsigned threads)
    : segments_(std::make_unique<Segment[]>(std::max(1u, threads))),
      busy_(std::make_unique<Busy[]>(std::max(1u, threads))) {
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

bool ThreadPoolTaskSystem::claim(std::uint32_t generation, unsigned segment, std::size_t& block) {
  Segment& s = segments_[segment];
  std::uint64_t c = s.cursor.load();
  for (;;) {
    if ((c >> 32) != generation) return false;  // the job is over; a newer one is not ours
    const std::uint64_t b = c & 0xffffffffu;
    // `end` may already be a newer job's, but then the caller has closed this cursor first
    // (seq_cst, before writing the end), so the CAS below fails.
    if (b >= s.end.load()) return false;
    if (s.cursor.compare_exchange_weak(c, c + 1)) {
      block = static_cast<std::size_t>(b);
      return true;
    }
  }
}

void ThreadPoolTaskSystem::finish_block() {
  if (unfinished_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
    boost::lock_guard<boost::mutex> lock(mutex_);  // so the caller cannot miss the notice
    done_.notify_one();
  }
}

void ThreadPoolTaskSystem::work_on(std::uint32_t generation, unsigned worker) {
  const unsigned workers = this->workers();
  // One clock read a block: each block's time runs from the end of the one before (the claim in
  // between is a few nanoseconds), and is added before the block is reported finished, so the
  // caller never reads a sum still growing.
  Clock::time_point start{};
  bool started = false;
  for (unsigned k = 0; k < workers; ++k) {
    const unsigned segment = (worker + k) % workers;  // own segment first, then the others'
    std::size_t block;
    while (claim(generation, segment, block)) {
      // A successful claim means the job is live until this block is finished: its
      // description cannot change under us.
      if (!failed_.load(std::memory_order_relaxed)) {
        const RangeFn& fn = *fn_.load(std::memory_order_relaxed);
        const std::size_t n = n_.load(std::memory_order_relaxed), grain = grain_.load(std::memory_order_relaxed);
        const std::size_t begin = block * grain;
        if (!started) {
          start = Clock::now();
          started = true;
        }
        try {
          fn(begin, std::min(n, begin + grain), worker);
        } catch (...) {
          boost::lock_guard<boost::mutex> lock(mutex_);
          if (!error_) error_ = std::current_exception();
          failed_.store(true, std::memory_order_relaxed);  // skip what is left
        }
        const auto now = Clock::now();
        busy_[worker].seconds += std::chrono::duration<double>(now - start).count();
        start = now;
      } else {
        started = false;  // the job failed: skipped blocks are not work
      }
      finish_block();
    }
  }
}

void ThreadPoolTaskSystem::helper_loop(unsigned worker) {
  std::uint32_t seen = 0;
  for (;;) {
    {
      boost::unique_lock<boost::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_.load() != seen; });
      if (stopping_) return;
      seen = generation_.load();
    }
    work_on(seen, worker);  // may find every block taken already: then straight back to sleep
  }
}

void ThreadPoolTaskSystem::parallel_for(std::size_t n, std::size_t grain, const RangeFn& fn) {
  if (grain == 0) grain = 1;
  const std::size_t blocks = block_count(n, grain);
  if (blocks == 0) return;
  const auto start = Clock::now();
  if (blocks == 1 || helpers_.empty() || alone_) {  // not worth waking anyone
    SerialTaskSystem().parallel_for(n, grain, fn);
    charge_serial_call(seconds_since(start));
    return;
  }
  if (blocks >= kClosed) throw std::length_error("parallel_for: more than 2^32 blocks");

  // Publish the job. Every block of the previous one is finished, but a late helper may still
  // be reading the old description: close each cursor first (under the new generation), then
  // write the job, then open the cursors; a claim sees either a closed cursor or the new job.
  const unsigned workers = this->workers();
  const std::uint32_t generation = generation_.load() + 1;
  for (unsigned s = 0; s < workers; ++s) segments_[s].cursor.store(cursor(generation, kClosed));
  fn_.store(&fn, std::memory_order_relaxed);
  n_.store(n, std::memory_order_relaxed);
  grain_.store(grain, std::memory_order_relaxed);
  failed_.store(false, std::memory_order_relaxed);
  unfinished_.store(blocks, std::memory_order_relaxed);
  for (unsigned w = 0; w < workers; ++w) busy_[w].seconds = 0;
  // Segment s: blocks [ceil(s B / W), ceil((s + 1) B / W)); the caller's is never the smaller.
  auto segment_start = [&](unsigned s) { return (s * blocks + workers - 1) / workers; };
  for (unsigned s = 0; s < workers; ++s) segments_[s].end.store(segment_start(s + 1));
  for (unsigned s = 0; s < workers; ++s) segments_[s].cursor.store(cursor(generation, segment_start(s)));
  {
    boost::lock_guard<boost::mutex> lock(mutex_);
    generation_.store(generation);
  }
  wake_.notify_all();

  work_on(generation, 0);
  {
    // Only blocks a helper has claimed and not finished can be left; a helper still asleep
    // or waking has claimed none, and is not waited for.
    boost::unique_lock<boost::mutex> lock(mutex_);
    done_.wait(lock, [&] { return unfinished_.load(std::memory_order_acquire) == 0; });
  }
  std::exception_ptr error;
  {
    boost::lock_guard<boost::mutex> lock(mutex_);
    std::swap(error, error_);
  }
  account_.wall += seconds_since(start);
  double busiest = 0;
  for (unsigned w = 0; w < workers; ++w) {
    account_.work += busy_[w].seconds;
    busiest = std::max(busiest, busy_[w].seconds);
  }
  account_.critical += busiest;
  ++account_.calls;
  if (error) std::rethrow_exception(error);
}

}  // namespace polydem
