#include "ordered_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "../core/stages.hpp"

namespace polydem {

namespace {
constexpr std::size_t kWaitSlot = PassClock::kParts - 1;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
}  // namespace

struct OrderedPass::Job {
  const ContactTable& table;
  const PassKernel* contact;
  std::size_t contact_count;
  const PassKernel* body;
  std::size_t body_count;
  std::uint64_t begun;  // when the pass was handed out
};

void OrderedPass::run(TaskSystem& tasks, unsigned segments, const ContactTable& table, std::size_t bodies,
                      std::initializer_list<PassKernel> contact_kernels, std::initializer_list<PassKernel> body_kernels,
                      StageTimers& timers) {
  const std::size_t kernels = contact_kernels.size() + body_kernels.size();
  if (kernels > kWaitSlot) throw std::logic_error("OrderedPass: too many kernels");
  segments = std::max(1u, std::min(segments, tasks.workers()));
  // One cut for passes on one thread, one for shared passes: steps that alternate between the
  // two (--share-passes auto timing both) find the shared cut and tails as they left them.
  cut_ = segments == 1 ? &alone_cut_ : &shared_cut_;
  std::vector<std::size_t>& split = cut_->split;
  std::vector<std::size_t>& needed = cut_->needed;
  // A new body count or segment count starts from equal shares of the bodies.
  if (split.size() != segments + 1u || split.back() != bodies) {
    split.resize(segments + 1);
    for (unsigned k = 0; k <= segments; ++k) split[k] = bodies * k / segments;
  }
  if (progress_size_ < segments) {
    progress_ = std::make_unique<Progress[]>(segments);
    progress_size_ = segments;
  }
  if (set_aside_.size() < segments) set_aside_.resize(segments);
  record_split_.resize(segments + 1);
  for (unsigned k = 0; k <= segments; ++k) record_split_[k] = table.records_from(split[k]);
  // Each segment's tail: its last blocks, from the one holding the earliest record (past its first
  // block) that the next segment's bodies needed in the last pass. It is measured first, so
  // that the next segment's first bodies need not wait for this one to reach its end.
  if (needed.size() != segments) needed.assign(segments, kNone);
  tail_body_.resize(segments);
  tail_record_.resize(segments);
  for (unsigned k = 0; k < segments; ++k) {
    std::size_t tail = split[k + 1];
    const std::size_t r = needed[k];
    if (r < table.size()) {
      const std::size_t body = table.records()[r].i;
      if (body >= split[k] && body < split[k + 1]) tail = split[k] + (body - split[k]) / kBodyGrain * kBodyGrain;
    }
    tail_body_[k] = tail;
    tail_record_[k] = table.records_from(tail);
    needed[k] = kNone;
    progress_[k].records.store(record_split_[k]);
    progress_[k].tail_done.store(tail == split[k + 1]);
  }
  clocks_.assign(segments, PassClock{});
  finish_.assign(segments, 0.0);
  aborted_.store(false);
  const Job job{table, contact_kernels.begin(), contact_kernels.size(), body_kernels.begin(), body_kernels.size(),
                PassClock::now()};
  tasks.parallel_for(segments, 1, [&](std::size_t first, std::size_t last, unsigned) {
    for (std::size_t k = first; k < last; ++k) run_segment(job, k);
  });

  for (unsigned k = 0; k < segments; ++k) deferred_total_ += set_aside_[k].size();
  waits_total_ += waits_.exchange(0);
  std::array<StagePart, PassClock::kParts> parts{};
  std::size_t count = 0;
  for (const PassKernel& k : contact_kernels) parts[count++] = k.part;
  for (const PassKernel& k : body_kernels) parts[count++] = k.part;
  charge_pass(timers, clocks_, parts.data(), count);
  rebalance(bodies);
}

void OrderedPass::run_segment(const Job& job, std::size_t k) {
  PassClock& clock = clocks_[k];
  std::vector<std::pair<std::size_t, std::size_t>>& aside = set_aside_[k];
  aside.clear();
  const std::size_t first = cut_->split[k], last = cut_->split[k + 1];
  std::uint64_t start = PassClock::now();
  auto timed = [&](const PassKernel* kernels, std::size_t count, std::size_t slot, std::size_t begin, std::size_t end) {
    for (std::size_t n = 0; n < count; ++n) {
      kernels[n](begin, end);
      const std::uint64_t now = PassClock::now();
      clock.ticks[slot + n] += static_cast<double>(now - start);
      start = now;
    }
  };
  try {
    if (tail_body_[k] < last) {
      timed(job.contact, job.contact_count, 0, tail_record_[k], record_split_[k + 1]);
      progress_[k].tail_done.store(true);
      published();
    }
    for (std::size_t b0 = first; b0 < last; b0 += kBodyGrain) {
      const std::size_t b1 = std::min(last, b0 + kBodyGrain);
      const std::size_t r1 = job.table.records_from(b1);
      if (b0 < tail_body_[k]) timed(job.contact, job.contact_count, 0, job.table.records_from(b0), r1);
      progress_[k].records.store(r1);
      published();
      if (ready(job.table, k, b0, b1))
        timed(job.body, job.body_count, job.contact_count, b0, b1);
      else
        aside.emplace_back(b0, b1);
    }
    for (const auto& [b0, b1] : aside) {
      if (!ready(job.table, k, b0, b1)) {
        waiters_.fetch_add(1);
        {
          std::unique_lock<std::mutex> lock(mutex_);
          advanced_.wait(lock, [&] { return aborted_.load() || ready(job.table, k, b0, b1); });
        }
        waiters_.fetch_sub(1);
        const std::uint64_t now = PassClock::now();
        clock.ticks[kWaitSlot] += static_cast<double>(now - start);
        ++waits_;
        start = now;
        if (aborted_.load()) return;  // another segment failed; the pass rethrows its error
      }
      timed(job.body, job.body_count, job.contact_count, b0, b1);
    }
    finish_[k] = static_cast<double>(PassClock::now() - job.begun);
  } catch (...) {
    aborted_.store(true);
    published();
    throw;
  }
}

bool OrderedPass::ready(const ContactTable& table, std::size_t k, std::size_t b0, std::size_t b1) {
  if (k == 0) return true;
  // A body's records with bodies before it are listed in record order, so those in earlier
  // segments come first.
  const std::size_t own = record_split_[k];
  // The previous segment's records past its first block: what its tail should hold next time.
  const std::size_t past_first = table.records_from(std::min(cut_->split[k - 1] + kBodyGrain, cut_->split[k]));
  bool all = true;
  for (std::size_t b = b0; b < b1; ++b)
    for (const std::uint32_t* rec = table.as_j_begin(b); rec != table.as_j_end(b) && *rec < own; ++rec) {
      const std::size_t r = *rec;
      std::size_t e = k - 1;
      while (r < record_split_[e]) --e;
      if (e == k - 1 && r >= past_first) cut_->needed[e] = std::min(cut_->needed[e], r);
      const bool done = r < progress_[e].records.load() || (r >= tail_record_[e] && progress_[e].tail_done.load());
      all = all && done;
    }
  return all;
}

void OrderedPass::published() {
  // Sequentially consistent with the waiter's count and its check: either it sees the new
  // progress, or this sees it counted and wakes it (under the mutex, so not before it sleeps).
  if (waiters_.load() == 0) return;
  { std::lock_guard<std::mutex> lock(mutex_); }
  advanced_.notify_all();
}

void OrderedPass::rebalance(std::size_t bodies) {
  std::vector<std::size_t>& split = cut_->split;
  const std::size_t segments = split.size() - 1;
  if (segments < 2) return;
  // What to even out is when the segments finish, not their work: a helper starts a wake-up
  // later than the caller (tens of microseconds on a virtual machine), and the caller, which
  // cannot take blocks from a late helper here, then takes more bodies instead.
  std::vector<double>& cost = finish_;
  double total = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    cost[k] -= clocks_[k].ticks[kWaitSlot];  // waiting for another segment's records is not its own time
    if (!(cost[k] > 0) || split[k + 1] == split[k]) return;  // nothing measured to go by
    total += cost[k];
  }
  // Each segment's time spread evenly over its bodies; the cut where the running sum reaches
  // its share, approached a quarter of the way per step (one step's clocks are noisy).
  std::size_t j = 0;
  double before = 0;
  std::vector<std::size_t>& next = next_split_;
  next = split;
  for (std::size_t k = 1; k < segments; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(segments);
    while (j + 1 < segments && before + cost[j] < target) before += cost[j++];
    const double width = static_cast<double>(split[j + 1] - split[j]);
    const double at = static_cast<double>(split[j]) + width * std::clamp((target - before) / cost[j], 0.0, 1.0);
    const double moved = static_cast<double>(split[k]) + 0.25 * (at - static_cast<double>(split[k]));
    next[k] = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(moved)), next[k - 1], bodies);
  }
  split.swap(next);
}

}  // namespace polydem
