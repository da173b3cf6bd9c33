#include "contact_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace polydem {

namespace {

// Reserve with headroom: the pair count of a packing wanders up and down by a few, and an exact
// reserve would reallocate (and page-fault ~1 MB of fresh memory) at every new maximum.
template <class T>
void reserve_with_headroom(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) v.reserve(n + n / 4 + 64);
}

}  // namespace

void ContactTable::structure_changed() {
  keys_.resize(records_.size());
  for (std::size_t k = 0; k < records_.size(); ++k) keys_[k] = {records_[k].i, records_[k].j};
  loads_.resize(records_.size());
  indexed_bodies_ = static_cast<std::size_t>(-1);
  ++key_version_;
}

void ContactTable::replace(std::vector<Contact> records, std::vector<ContactLoad> loads) {
  if (loads.size() != records.size()) throw std::invalid_argument("ContactTable::replace: one load per record");
  records_ = std::move(records);
  loads_ = std::move(loads);
  structure_changed();
}

bool ContactTable::stage(const PairList& pairs) {
  if (pairs == keys_) return false;  // same pairs in the same order: every record stays as it is
  old_keys_.swap(keys_);
  reserve_with_headroom(keys_, pairs.size());
  keys_ = pairs;
  // The old records go to spare_; records_ takes the buffer before them, whose objects are
  // overwritten by carry_over (resize constructs only what that buffer lacks: no serial pass
  // over a megabyte of records).
  records_.swap(spare_);
  reserve_with_headroom(records_, pairs.size());
  records_.resize(pairs.size());
  reserve_with_headroom(loads_, pairs.size());
  loads_.resize(pairs.size());
  indexed_bodies_ = static_cast<std::size_t>(-1);
  ++key_version_;
  return true;
}

void ContactTable::carry_over(std::size_t begin, std::size_t end) {
  if (begin >= end) return;
  // Both key lists are sorted: find where the range starts among the old keys, then walk.
  std::size_t old = static_cast<std::size_t>(
      std::lower_bound(old_keys_.begin(), old_keys_.end(), keys_[begin]) - old_keys_.begin());
  for (std::size_t k = begin; k < end; ++k) {
    const Pair& p = keys_[k];
    while (old < old_keys_.size() && old_keys_[old] < p) ++old;
    if (old < old_keys_.size() && old_keys_[old] == p) {
      records_[k] = spare_[old++];
    } else {
      records_[k] = Contact{};
      records_[k].i = p.i;
      records_[k].j = p.j;
    }
  }
}

void ContactTable::update(const PairList& pairs) {
  if (stage(pairs)) carry_over(0, pairs.size());
}

namespace {

// The same contact seen from the other body: i and j swap, so do their features and torques;
// the normal (i to j) and the force on j turn round. The spring (j's slip relative to i, along
// perp(normal)) keeps its value: the slip and the tangent both turn round. The crossing edges
// name which polygon is which: they are dropped, only speed depends on them.
void turn_round(Contact& c, ContactLoad* load) {
  std::swap(c.i, c.j);
  std::swap(c.feature_i, c.feature_j);
  c.crossing = CrossingEdges{};
  c.normal = -c.normal;
  if (load) {
    load->force = -load->force;
    std::swap(load->torque_i, load->torque_j);
  }
}

}  // namespace

void ContactTable::remap(const std::vector<std::uint32_t>& old_to_new) {
  std::size_t out = 0;
  const bool with_loads = loads_.size() == records_.size();
  bool sorted = true;
  for (std::size_t k = 0; k < records_.size(); ++k) {
    const std::uint32_t i = old_to_new[records_[k].i], j = old_to_new[records_[k].j];
    if (i == ~0u || j == ~0u) continue;
    records_[out] = records_[k];
    records_[out].i = i;
    records_[out].j = j;
    if (with_loads) loads_[out] = loads_[k];
    if (i > j) turn_round(records_[out], with_loads ? &loads_[out] : nullptr);
    if (out > 0 && Pair{records_[out].i, records_[out].j} < Pair{records_[out - 1].i, records_[out - 1].j})
      sorted = false;
    ++out;
  }
  records_.resize(out);
  if (with_loads) loads_.resize(out);
  if (!sorted) {
    // Pairs are unique, so the key order is total and the result the same for any sort.
    std::vector<std::uint32_t> by_key(out);
    for (std::uint32_t k = 0; k < out; ++k) by_key[k] = k;
    std::sort(by_key.begin(), by_key.end(), [&](std::uint32_t a, std::uint32_t b) {
      return Pair{records_[a].i, records_[a].j} < Pair{records_[b].i, records_[b].j};
    });
    spare_.resize(out);
    for (std::size_t k = 0; k < out; ++k) spare_[k] = records_[by_key[k]];
    records_.swap(spare_);
    if (with_loads) {
      std::vector<ContactLoad> loads(out);
      for (std::size_t k = 0; k < out; ++k) loads[k] = loads_[by_key[k]];
      loads_.swap(loads);
    }
  }
  structure_changed();
}

void ContactTable::index_bodies(std::size_t body_count) {
  if (indexed_bodies_ == body_count) return;  // no pair came or went since the last index
  indexed_bodies_ = body_count;
  // From the keys, not the records: the engine builds the index while the records are being
  // carried over (the same pass, another worker).
  as_j_offsets_.assign(body_count + 1, 0);
  owned_.assign(body_count + 1, 0);
  for (const Pair& p : keys_) {
    ++as_j_offsets_[p.j + 1];
    ++owned_[p.i + 1];
  }
  for (std::size_t b = 0; b < body_count; ++b) {
    as_j_offsets_[b + 1] += as_j_offsets_[b];
    owned_[b + 1] += owned_[b];
  }
  as_j_.resize(as_j_offsets_[body_count]);
  // Filling in record order keeps each body's list in canonical order.
  std::vector<std::uint32_t>& fill = fill_;
  fill.assign(as_j_offsets_.begin(), as_j_offsets_.end() - 1);
  for (std::uint32_t k = 0; k < keys_.size(); ++k) as_j_[fill[keys_[k].j]++] = k;
}

}  // namespace polydem
