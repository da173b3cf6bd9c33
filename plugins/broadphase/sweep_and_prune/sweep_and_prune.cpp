#include "sweep_and_prune.hpp"

#include <algorithm>

#include "core/world.hpp"
#include "sched/task_system.hpp"

namespace polydem {
namespace {

// Bound order: by value, a lower before an upper at equal values (touching boxes overlap, as in
// brute_force), then by body for a total order.
template <class B>
bool before(const B& a, const B& b) {
  if (a.value != b.value) return a.value < b.value;
  if (a.upper != b.upper) return !a.upper;
  return a.body < b.body;
}

double bound_value(const Box& box, int axis, bool upper) {
  return upper ? box.hi[axis] : box.lo[axis];
}

// Sorts pairs (i < j, i < bodies) into (i, j) order in O(pairs + bodies): a counting sort by i,
// then each body's few pairs by j. A re-sort of a settled packing touches a few pairs a body
// (every bound moves when the boxes are grown again), and std::sort and the merge after it were
// slower at that (bench/HISTORY.md, "plugins/broadphase/sweep_and_prune/sweep_and_prune.cpp:
// touched pairs sorted by a counting sort").
void sort_pairs(PairList& pairs, std::size_t bodies, std::vector<std::uint32_t>& ends, PairList& scratch) {
  ends.assign(bodies + 1, 0);
  for (const Pair& p : pairs) ++ends[p.i + 1];
  for (std::size_t b = 0; b < bodies; ++b) ends[b + 1] += ends[b];
  scratch.resize(pairs.size());
  for (const Pair& p : pairs) scratch[ends[p.i]++] = p;  // ends[b]: now the end of body b's pairs
  // A body's pairs are a handful (std::sort takes those by insertion), a wall's a row of them.
  const auto by_j = [](const Pair& a, const Pair& b) { return a.j < b.j; };
  std::size_t begin = 0;
  for (std::size_t b = 0; b < bodies; ++b) {
    std::sort(scratch.begin() + static_cast<std::ptrdiff_t>(begin), scratch.begin() + static_cast<std::ptrdiff_t>(ends[b]),
              by_j);
    begin = ends[b];
  }
  pairs.swap(scratch);
}

}  // namespace

void SweepAndPruneBroadphase::rebuild(const World& world) {
  const ParticleStore& b = world.bodies;
  bodies_ = b.size();
  candidates_.clear();
  for (int axis = 0; axis < 2; ++axis) {
    bounds_[axis].clear();
    for (std::uint32_t i = 0; i < bodies_; ++i) {
      bounds_[axis].push_back({boxes_[i].lo[axis], i, false});
      bounds_[axis].push_back({boxes_[i].hi[axis], i, true});
    }
    std::sort(bounds_[axis].begin(), bounds_[axis].end(), before<Bound>);
  }
  // One sweep along x with the set of open boxes; each new box meets every open one on x and
  // becomes a candidate where y overlaps too.
  std::vector<std::uint32_t> open;
  for (const Bound& bound : bounds_[0]) {
    if (bound.upper) {
      open.erase(std::find(open.begin(), open.end(), bound.body));
      continue;
    }
    for (std::uint32_t other : open) {
      if (b.fixed(other) && b.fixed(bound.body)) continue;
      if (overlap(boxes_[other], boxes_[bound.body]))
        candidates_.push_back({std::min(other, bound.body), std::max(other, bound.body)});
    }
    open.push_back(bound.body);
  }
  sort_pairs(candidates_, bodies_, pair_ends_, merged_);
}

void SweepAndPruneBroadphase::rename(const std::vector<std::uint32_t>& old_to_new) {
  constexpr std::uint32_t kGone = ParticleStore::kRemoved;
  std::size_t survivors = 0;
  for (std::uint32_t to : old_to_new) survivors += to != kGone;
  // Bounds keep their places along each axis: only ties of one kind at one value, which never
  // decide an overlap, may now be out of the body order, and the next sort puts them back.
  for (std::vector<Bound>& v : bounds_) {
    std::size_t out = 0;
    for (const Bound& bound : v)
      if (old_to_new[bound.body] != kGone) v[out++] = {bound.value, old_to_new[bound.body], bound.upper};
    v.resize(out);
  }
  std::vector<Box> boxes(survivors);
  for (std::size_t old = 0; old < old_to_new.size(); ++old)
    if (old_to_new[old] != kGone) boxes[old_to_new[old]] = boxes_[old];
  boxes_.swap(boxes);
  std::size_t out = 0;
  for (const Pair& p : candidates_) {
    const std::uint32_t i = old_to_new[p.i], j = old_to_new[p.j];
    if (i != kGone && j != kGone) candidates_[out++] = {std::min(i, j), std::max(i, j)};
  }
  candidates_.resize(out);
  bodies_ = survivors;
  sort_pairs(candidates_, bodies_, pair_ends_, merged_);
}

void SweepAndPruneBroadphase::append_new_bodies(const World& world) {
  // New bodies join at the right end of each axis; the next sort moves them into place, and
  // every pair whose order changes on the way is touched and checked.
  for (std::uint32_t i = static_cast<std::uint32_t>(bodies_); i < world.bodies.size(); ++i)
    for (int axis = 0; axis < 2; ++axis) {
      bounds_[axis].push_back({boxes_[i].lo[axis], i, false});
      bounds_[axis].push_back({boxes_[i].hi[axis], i, true});
    }
  bodies_ = world.bodies.size();
}

void SweepAndPruneBroadphase::sort_axis(int axis, const World& world, PairList& touched) {
  touched.clear();
  std::vector<Bound>& v = bounds_[axis];
  for (Bound& bound : v) bound.value = bound_value(boxes_[bound.body], axis, bound.upper);
  for (std::size_t k = 1; k < v.size(); ++k) {
    const Bound moving = v[k];
    std::size_t at = k;
    while (at > 0 && before(moving, v[at - 1])) {
      const Bound& passed = v[at - 1];
      // A lower passing an upper (boxes may start to overlap) or an upper passing a lower (they
      // may stop): the pair is touched. Two bounds of one kind never change an overlap.
      if (moving.upper != passed.upper && moving.body != passed.body &&
          !(world.bodies.fixed(moving.body) && world.bodies.fixed(passed.body)))
        touched.push_back({std::min(moving.body, passed.body), std::max(moving.body, passed.body)});
      v[at] = v[at - 1];
      --at;
    }
    v[at] = moving;
  }
}

void SweepAndPruneBroadphase::grow_boxes(const World& world) {
  const std::vector<Box>& tight = world.corners.boxes();
  boxes_.resize(tight.size());
  const Vec2 grow(skin_, skin_);
  for (std::size_t i = 0; i < tight.size(); ++i) boxes_[i] = {tight[i].lo - grow, tight[i].hi + grow};
}

bool SweepAndPruneBroadphase::boxes_inside(const World& world, std::size_t begin, std::size_t end) const {
  const std::vector<Box>& tight = world.corners.boxes();
  for (std::size_t i = begin; i < std::min(end, bodies_); ++i) {
    const Box& t = tight[i];
    const Box& g = boxes_[i];
    if (t.lo.x() < g.lo.x() || t.lo.y() < g.lo.y() || t.hi.x() > g.hi.x() || t.hi.y() > g.hi.y()) return false;
  }
  return true;
}

void SweepAndPruneBroadphase::find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) {
  pairs = *current_pairs(world, tasks, pairs).pairs;
}

void SweepAndPruneBroadphase::boxes_posed(const World& world, std::size_t begin, std::size_t end) {
  if (!boxes_inside(world, begin, end)) box_left_.store(true, std::memory_order_relaxed);
  checked_.fetch_add(end - begin, std::memory_order_relaxed);
}

Broadphase::Found SweepAndPruneBroadphase::current_pairs(const World& world, TaskSystem& tasks, PairList&) {
  // Whether boxes_posed saw every body since the last call (the engine's step), and what it saw.
  bool all_checked = checked_.exchange(0, std::memory_order_relaxed) == world.bodies.size();
  const bool box_left = box_left_.exchange(false, std::memory_order_relaxed);
  bool renamed = false;
  if (renumber_version_ != world.bodies.renumber_version() || world.bodies.size() < bodies_) {
    // One renumbering since the last call, of the bodies this table holds, can be followed;
    // anything else (the first call, a restored store, two renumberings) builds it again.
    const std::vector<std::uint32_t>& map = world.bodies.last_renumbering();
    const bool follow = renumber_version_ != ~0ull && world.bodies.renumber_version() == renumber_version_ + 1 &&
                        map.size() == bodies_ && boxes_.size() == bodies_;
    renumber_version_ = world.bodies.renumber_version();
    if (!follow) {
      grow_boxes(world);
      rebuild(world);
      return {&candidates_, true};
    }
    rename(map);
    // boxes_posed compared the new poses with the boxes under their old numbers.
    all_checked = false;
    renamed = true;
  }
  // Nothing came and nothing left its grown box: the pair set is what it was, renamed perhaps.
  // (With skin 0 this holds only when nothing moved, and the sort would find no swap either.)
  if (world.bodies.size() == bodies_ && (all_checked ? !box_left : boxes_inside(world, 0, bodies_)))
    return {&candidates_, renamed};
  grow_boxes(world);
  append_new_bodies(world);
  tasks.parallel_for(2, 1, [&](std::size_t begin, std::size_t end, unsigned) {
    for (std::size_t axis = begin; axis < end; ++axis) sort_axis(static_cast<int>(axis), world, touched_[axis]);
  });
  // Every touched pair is decided by its final boxes: in if they overlap, out if not.
  PairList& touched = touched_[0];
  touched.insert(touched.end(), touched_[1].begin(), touched_[1].end());
  sort_pairs(touched, bodies_, pair_ends_, merged_);
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  merged_.clear();
  std::size_t c = 0;
  for (const Pair& p : touched) {
    while (c < candidates_.size() && candidates_[c] < p) merged_.push_back(candidates_[c++]);
    if (c < candidates_.size() && candidates_[c] == p) ++c;  // re-decided below
    if (overlap(boxes_[p.i], boxes_[p.j])) merged_.push_back(p);
  }
  merged_.insert(merged_.end(), candidates_.begin() + static_cast<std::ptrdiff_t>(c), candidates_.end());
  candidates_.swap(merged_);
  return {&candidates_, true};
}

}  // namespace polydem
