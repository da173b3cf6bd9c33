// OrderedPass, on its own: one pass runs the contact kernels on every record and the body kernels
// on every body exactly once, and a body's kernels never run before every record it is in has
// been done (the rule that lets the whole step be one pass; ordered_pass.hpp says why it holds).
// The reference is that rule, checked by the test's kernels on every call: a record is stamped
// when its kernel has run, and a body kernel finding one of its records unstamped is a
// violation. The pair sets are built so that the rule binds across the threads' segments: a
// "wall" (body 0) touching bodies all along, and pairs reaching from one end of the bodies to
// the other. What it does not check: the timing split between the kernels' parts (StageTimers'
// tests) or the cut's balance, only that a moving cut keeps the rule.
#include "sim/ordered_pass.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

#include "core/contact_table.hpp"
#include "sched/task_system.hpp"
#include "sched/thread_pool.hpp"
#include "sim/stage_timers.hpp"

namespace polydem {
namespace {

// Random pairs (i < j) among `bodies`: each body's near neighbours, the wall's contacts with one
// body in every 7, and `far` pairs between the first and the last tenth of the bodies.
ContactTable random_table(std::size_t bodies, std::size_t far, unsigned seed) {
  std::mt19937 rng(seed);
  std::set<Pair> pairs;
  std::uniform_int_distribution<std::uint32_t> near(1, 6);
  for (std::uint32_t b = 1; b + 1 < bodies; ++b) {
    const std::uint32_t j = std::min<std::uint32_t>(static_cast<std::uint32_t>(bodies) - 1, b + near(rng));
    pairs.insert({b, j});
    if (b % 7 == 0) pairs.insert({0, b});
  }
  std::uniform_int_distribution<std::uint32_t> low(1, static_cast<std::uint32_t>(bodies / 10));
  for (std::size_t k = 0; k < far; ++k)
    pairs.insert({low(rng), static_cast<std::uint32_t>(bodies - 1 - low(rng) + 1)});
  ContactTable table;
  table.update(PairList(pairs.begin(), pairs.end()));
  table.index_bodies(bodies);
  return table;
}

struct Checker {
  const ContactTable& table;
  std::unique_ptr<std::atomic<int>[]> record_runs, body_runs;
  std::atomic<int> violations{0};
  std::atomic<bool> throw_at_body{false};
  std::size_t throwing_body = 0;

  Checker(const ContactTable& t, std::size_t bodies)
      : table(t), record_runs(new std::atomic<int>[t.size()]), body_runs(new std::atomic<int>[bodies]) {
    reset(bodies);
  }
  void reset(std::size_t bodies) {
    for (std::size_t r = 0; r < table.size(); ++r) record_runs[r].store(0);
    for (std::size_t b = 0; b < bodies; ++b) body_runs[b].store(0);
    violations.store(0);
  }
  void contacts(std::size_t begin, std::size_t end) const {
    for (std::size_t r = begin; r < end; ++r) record_runs[r].fetch_add(1, std::memory_order_release);
  }
  void bodies(std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      if (throw_at_body.load() && b == throwing_body) throw std::runtime_error("a kernel failed");
      auto done = [&](std::size_t r) { return record_runs[r].load(std::memory_order_acquire) == 1; };
      for (std::size_t r = table.records_from(b); r < table.records_from(b + 1); ++r)
        if (!done(r)) violations.fetch_add(1);
      for (const std::uint32_t* r = table.as_j_begin(b); r != table.as_j_end(b); ++r)
        if (!done(*r)) violations.fetch_add(1);
      body_runs[b].fetch_add(1);
    }
  }
};

void check_passes(TaskSystem& tasks, unsigned segments, std::size_t bodies, std::size_t far, unsigned seed,
                  int passes) {
  const ContactTable table = random_table(bodies, far, seed);
  Checker check(table, bodies);
  OrderedPass pass;
  StageTimers timers;
  const auto contacts = [&](std::size_t b, std::size_t e) { check.contacts(b, e); };
  const auto body = [&](std::size_t b, std::size_t e) { check.bodies(b, e); };
  for (int n = 0; n < passes; ++n) {
    check.reset(bodies);
    pass.run(tasks, segments, table, bodies, {kernel(StagePart::Force, contacts)}, {kernel(StagePart::Correct, body)},
             timers);
    for (std::size_t r = 0; r < table.size(); ++r) ASSERT_EQ(check.record_runs[r].load(), 1) << "record " << r;
    for (std::size_t b = 0; b < bodies; ++b) ASSERT_EQ(check.body_runs[b].load(), 1) << "body " << b;
    ASSERT_EQ(check.violations.load(), 0) << "pass " << n << ": a body's kernel ran before its records'";
    const std::vector<std::size_t>& split = pass.split();
    ASSERT_EQ(split.size(), std::min(segments, tasks.workers()) + 1u);
    EXPECT_EQ(split.front(), 0u);
    EXPECT_EQ(split.back(), bodies);
    for (std::size_t k = 1; k < split.size(); ++k) EXPECT_LE(split[k - 1], split[k]);
  }
}

TEST(OrderedPass, OneSegmentRunsEveryRecordAndBodyOnceInOrder) {
  SerialTaskSystem serial;
  check_passes(serial, 1, 1000, 50, 1, 3);
  check_passes(serial, 4, 1000, 50, 2, 1);  // more segments than workers: one
}

TEST(OrderedPass, NoContactsAtAll) {
  SerialTaskSystem serial;
  ContactTable table;
  table.update({});
  table.index_bodies(300);
  OrderedPass pass;
  StageTimers timers;
  std::atomic<int> bodies{0};
  const auto body = [&](std::size_t b, std::size_t e) { bodies += static_cast<int>(e - b); };
  const auto none = [](std::size_t, std::size_t) {};
  pass.run(serial, 1, table, 300, {kernel(StagePart::Force, none)}, {kernel(StagePart::Correct, body)}, timers);
  EXPECT_EQ(bodies.load(), 300);
}

TEST(OrderedPass, TwoSegmentsOnAThreadPoolKeepTheRuleAsTheCutMoves) {
  ThreadPoolTaskSystem pool(2);
  // Pairs from the first tenth to the last: the second segment's bodies need records of the
  // first's, so blocks are set aside and, if the first is behind, waited for.
  check_passes(pool, 2, 5000, 400, 3, 40);
  check_passes(pool, 2, 5000, 0, 4, 10);  // only near pairs and the wall's
  check_passes(pool, 2, 200, 20, 5, 10);  // fewer bodies than two blocks a segment
}

TEST(OrderedPass, AKernelsErrorOnAThreadPoolReachesTheCallerAndNobodyWaitsForEver) {
  ThreadPoolTaskSystem pool(2);
  const std::size_t bodies = 3000;
  const ContactTable table = random_table(bodies, 300, 6);
  OrderedPass pass;
  StageTimers timers;
  for (std::size_t at : {std::size_t{10}, bodies / 2 - 1, bodies - 5}) {
    Checker check(table, bodies);
    check.throwing_body = at;
    check.throw_at_body.store(true);
    const auto contacts = [&](std::size_t b, std::size_t e) { check.contacts(b, e); };
    const auto body = [&](std::size_t b, std::size_t e) { check.bodies(b, e); };
    EXPECT_THROW(pass.run(pool, 2, table, bodies, {kernel(StagePart::Force, contacts)},
                          {kernel(StagePart::Correct, body)}, timers),
                 std::runtime_error)
        << "failing at body " << at;
  }
  // And the pass is usable again afterwards.
  check_passes(pool, 2, bodies, 300, 6, 2);
}

}  // namespace
}  // namespace polydem
