// The thread pool's contract (sched/task_system.hpp): every index once, block boundaries that
// depend only on n and grain, worker indices in range, exceptions carried back to the caller,
// and a pool that stays usable; set_alone keeps every block on the caller. The serial task
// system must cut the same blocks.
#include "sched/thread_pool.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

namespace polydem {
namespace {

using Blocks = std::vector<std::pair<std::size_t, std::size_t>>;

// The blocks parallel_for must cut: [k*grain, min(n, (k+1)*grain)).
Blocks expected_blocks(std::size_t n, std::size_t grain) {
  if (grain == 0) grain = 1;
  Blocks out;
  for (std::size_t b = 0; b < n; b += grain) out.push_back({b, std::min(n, b + grain)});
  return out;
}

struct Observed {
  Blocks blocks;  // sorted by begin
  std::vector<int> visits;
  bool worker_in_range = true;
};

Observed observe(TaskSystem& tasks, std::size_t n, std::size_t grain) {
  std::vector<std::atomic<int>> visits(n);
  std::mutex mutex;
  Observed out;
  const unsigned workers = tasks.workers();
  tasks.parallel_for(n, grain, [&](std::size_t begin, std::size_t end, unsigned worker) {
    for (std::size_t i = begin; i < end; ++i) visits[i].fetch_add(1, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(mutex);
    out.blocks.push_back({begin, end});
    if (worker >= workers) out.worker_in_range = false;
  });
  std::sort(out.blocks.begin(), out.blocks.end());
  for (auto& v : visits) out.visits.push_back(v.load());
  return out;
}

struct Range {
  std::size_t n, grain;
};
const Range kRanges[] = {{0, 1},  {0, 16}, {1, 1},    {1, 64},   {5, 16},   {16, 16}, {17, 16},
                         {100, 7}, {100, 1}, {1000, 64}, {1023, 256}, {4096, 512}, {7, 0},  {3, 0}};

class ThreadPoolTest : public ::testing::TestWithParam<unsigned> {};

TEST_P(ThreadPoolTest, WorkerCount) {
  ThreadPoolTaskSystem pool(GetParam());
  EXPECT_EQ(pool.workers(), GetParam());
}

TEST_P(ThreadPoolTest, EveryIndexOnceInFixedBlocks) {
  ThreadPoolTaskSystem pool(GetParam());
  for (const Range& s : kRanges) {
    const Observed o = observe(pool, s.n, s.grain);
    SCOPED_TRACE("threads " + std::to_string(GetParam()) + " n " + std::to_string(s.n) + " grain " +
                 std::to_string(s.grain));
    EXPECT_EQ(o.visits, std::vector<int>(s.n, 1));
    EXPECT_EQ(o.blocks, expected_blocks(s.n, s.grain));
    EXPECT_TRUE(o.worker_in_range);
  }
}

TEST_P(ThreadPoolTest, ExceptionIsRethrownAndPoolStaysUsable) {
  ThreadPoolTaskSystem pool(GetParam());
  for (int attempt = 0; attempt < 3; ++attempt) {
    std::atomic<int> ran{0};
    try {
      pool.parallel_for(1000, 10, [&](std::size_t begin, std::size_t end, unsigned) {
        ++ran;
        if (begin <= 537 && 537 < end) throw std::runtime_error("block with 537");
      });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "block with 537");
    }
    EXPECT_GE(ran.load(), 1);
    EXPECT_LE(ran.load(), 100);
    // The next call runs every block, with no leftover error.
    const Observed o = observe(pool, 333, 10);
    EXPECT_EQ(o.visits, std::vector<int>(333, 1));
    EXPECT_EQ(o.blocks, expected_blocks(333, 10));
  }
}

TEST_P(ThreadPoolTest, ExceptionFromEveryBlockGivesOne) {
  ThreadPoolTaskSystem pool(GetParam());
  EXPECT_THROW(pool.parallel_for(64, 1, [](std::size_t, std::size_t, unsigned) { throw std::logic_error("all"); }),
               std::logic_error);
  EXPECT_EQ(observe(pool, 64, 1).visits, std::vector<int>(64, 1));
}

TEST_P(ThreadPoolTest, ExceptionInTheOnlyBlock) {
  // One block takes the serial path; the exception must come out the same way.
  ThreadPoolTaskSystem pool(GetParam());
  EXPECT_THROW(pool.parallel_for(5, 100, [](std::size_t, std::size_t, unsigned) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(observe(pool, 5, 100).visits, std::vector<int>(5, 1));
}

TEST_P(ThreadPoolTest, ManySmallCallsComplete) {
  // A lost wake-up or a miscounted busy helper shows up as a hang or a wrong sum here.
  ThreadPoolTaskSystem pool(GetParam());
  std::atomic<long long> total{0};
  for (int call = 0; call < 1000; ++call) {
    const std::size_t n = 1 + call % 9;
    pool.parallel_for(n, 1 + call % 3, [&](std::size_t begin, std::size_t end, unsigned) {
      for (std::size_t i = begin; i < end; ++i) total += static_cast<long long>(i) + 1;
    });
  }
  long long expected = 0;
  for (int call = 0; call < 1000; ++call) {
    const long long n = 1 + call % 9;
    expected += n * (n + 1) / 2;
  }
  EXPECT_EQ(total.load(), expected);
}

TEST_P(ThreadPoolTest, PerBlockPartialSumsIndependentOfThreads) {
  // The pattern stages use for deterministic reductions: same bits for any thread count.
  const std::size_t n = 10000, grain = 128;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = 1.0 / (1.0 + static_cast<double>(i) * 0.37);
  auto reduce = [&](TaskSystem& tasks) {
    std::vector<double> partial(TaskSystem::block_count(n, grain), 0.0);
    tasks.parallel_for(n, grain, [&](std::size_t begin, std::size_t end, unsigned) {
      double s = 0;
      for (std::size_t i = begin; i < end; ++i) s += values[i];
      partial[begin / grain] = s;
    });
    double total = 0;
    for (double p : partial) total += p;
    return total;
  };
  SerialTaskSystem serial;
  ThreadPoolTaskSystem pool(GetParam());
  EXPECT_EQ(reduce(pool), reduce(serial));
}

INSTANTIATE_TEST_SUITE_P(Threads, ThreadPoolTest, ::testing::Values(1u, 2u, 4u),
                         [](const ::testing::TestParamInfo<unsigned>& i) { return std::to_string(i.param); });

TEST(ThreadPool, ZeroThreadsMeansOne) {
  ThreadPoolTaskSystem pool(0);
  EXPECT_EQ(pool.workers(), 1u);
  EXPECT_EQ(observe(pool, 10, 3).visits, std::vector<int>(10, 1));
}

// Two blocks that each wait (up to 5 s, so a failure cannot hang) for the other to start: true
// only if the pool really ran them at the same time.
bool ran_concurrently(TaskSystem& pool) {
  std::atomic<int> started{0};
  std::atomic<bool> both{true};
  pool.parallel_for(2, 1, [&](std::size_t, std::size_t, unsigned) {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (started.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    if (started.load() < 2) both = false;
  });
  return both.load();
}

TEST(ThreadPool, BlocksRunConcurrently) {
  ThreadPoolTaskSystem pool(2);
  EXPECT_TRUE(ran_concurrently(pool));
}

TEST(ThreadPool, AloneRunsEveryBlockOnTheCallerInOrderUntilCleared) {
  ThreadPoolTaskSystem pool(2);
  pool.set_alone(true);
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<std::thread::id> threads;
    std::vector<unsigned> workers;
    Blocks blocks;
    pool.parallel_for(100, 7, [&](std::size_t begin, std::size_t end, unsigned worker) {
      threads.push_back(std::this_thread::get_id());  // unguarded: a second thread here is a race TSan reports
      workers.push_back(worker);
      blocks.push_back({begin, end});
    });
    EXPECT_EQ(blocks, expected_blocks(100, 7)) << "pass " << pass;  // every block, in order
    EXPECT_EQ(threads, std::vector<std::thread::id>(blocks.size(), std::this_thread::get_id()));
    EXPECT_EQ(workers, std::vector<unsigned>(blocks.size(), 0u));
  }
  pool.set_alone(false);
  EXPECT_TRUE(ran_concurrently(pool));
}

TEST(ThreadPool, DistinctWorkersSeenConcurrently) {
  // Blocks running at the same time never share a worker index (scratch space relies on it).
  ThreadPoolTaskSystem pool(4);
  std::vector<std::atomic<int>> in_use(4);
  std::atomic<bool> clash{false};
  for (int rep = 0; rep < 20; ++rep)
    pool.parallel_for(64, 1, [&](std::size_t, std::size_t, unsigned w) {
      if (w >= in_use.size()) {
        clash = true;
        return;
      }
      if (in_use[w].fetch_add(1) != 0) clash = true;
      std::this_thread::yield();
      in_use[w].fetch_sub(1);
    });
  EXPECT_FALSE(clash.load());
}

TEST(ThreadPool, ConstructAndDestroyWithoutWork) {
  for (int k = 0; k < 20; ++k) ThreadPoolTaskSystem pool(4);  // must not hang in the destructor
  SUCCEED();
}

TEST(SerialTaskSystem, SameBlockBoundaries) {
  SerialTaskSystem serial;
  EXPECT_EQ(serial.workers(), 1u);
  for (const Range& s : kRanges) {
    SCOPED_TRACE("n " + std::to_string(s.n) + " grain " + std::to_string(s.grain));
    const Observed o = observe(serial, s.n, s.grain);
    EXPECT_EQ(o.blocks, expected_blocks(s.n, s.grain));
    EXPECT_EQ(o.visits, std::vector<int>(s.n, 1));
    ThreadPoolTaskSystem pool(3);
    EXPECT_EQ(observe(pool, s.n, s.grain).blocks, o.blocks);
  }
}

TEST(SerialTaskSystem, RunsBlocksInOrder) {
  SerialTaskSystem serial;
  std::vector<std::size_t> begins;
  serial.parallel_for(50, 8, [&](std::size_t b, std::size_t, unsigned w) {
    EXPECT_EQ(w, 0u);
    begins.push_back(b);
  });
  EXPECT_EQ(begins, (std::vector<std::size_t>{0, 8, 16, 24, 32, 40, 48}));
}

TEST(TaskSystem, BlockCount) {
  EXPECT_EQ(TaskSystem::block_count(0, 4), 0u);
  EXPECT_EQ(TaskSystem::block_count(1, 4), 1u);
  EXPECT_EQ(TaskSystem::block_count(4, 4), 1u);
  EXPECT_EQ(TaskSystem::block_count(5, 4), 2u);
  EXPECT_EQ(TaskSystem::block_count(5, 0), 0u);
}

}  // namespace
}  // namespace polydem
