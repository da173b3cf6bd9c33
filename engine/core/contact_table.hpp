#pragma once
// The persistent table of candidate pairs and their contacts. One record per pair (i < j, store
// indices) whose bounding boxes overlap, kept from step to step so that a contact's history
// (tangential spring, last overlap area, closest features) survives. Records are kept sorted by
// (i, j): that order is canonical, so every sum over contacts is the same for any thread count,
// and carrying history over is one linear merge of two sorted lists per step.
#include <cstddef>
#include <vector>

#include "types.hpp"

namespace polydem {

struct Pair {
  std::uint32_t i, j;  // i < j
  friend bool operator<(const Pair& a, const Pair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }
  friend bool operator==(const Pair& a, const Pair& b) { return a.i == b.i && a.j == b.j; }
};

using PairList = std::vector<Pair>;

// A candidate pair's geometry and history. What the force law makes of it, the load, is kept
// apart (ContactLoad, below): the record is the contact pass's biggest stream, read and written
// every step, and at 80 bytes instead of the 128 it took with the load inside, a large packing
// moves 40% less of it through memory. The small fields share the first 16 bytes, ahead of the
// vectors (which Eigen aligns to 16).
struct Contact {
  std::uint32_t i = 0, j = 0;
  // Who writes what, in the step's order: the narrowphase measures the pair (features, touching,
  // normal, point, distance); then the force law may refine the geometry it acts on. overlap_area
  // does, for every touching pair: it sets normal and point to its overlap's (the area's
  // centroid and the crossings' normal, not the closest points'), and clears touching when the
  // overlap has no area. hooke keeps the narrowphase's. Outputs and probes read the records after
  // the force law, so they see the geometry the force acted on.
  // The narrowphase's: the closest corners (the distance's warm start; a corner index fits a
  // byte, kMaxPolygonCorners), and whether the pair touches (the force law may clear it).
  std::int8_t feature_i = -1, feature_j = -1;
  bool touching = false;
  // overlap_area's, for polygon pairs: where the boundaries crossed (a = body i), the warm start
  // of the next step's overlap. Only speed depends on it, never the result.
  CrossingEdges crossing;
  // The narrowphase's, then the force law's where it refines them (above).
  Vec2 normal{0, 0};    // unit, pointing from body i to body j
  Vec2 point{0, 0};     // where the contact force acts
  // The force law's history, kept while the pair stays a candidate: the tangential spring's
  // stretch along the tangent perp(normal) (force/common/tangential_spring.hpp).
  double tangential_spring = 0;
  // The narrowphase's.
  double distance = 0;  // surface gap; negative when the bodies overlap (separated polygon
                        // pairs: closest_feature may hold a lower bound, see contact_detection.hpp)
  // overlap_area's history: the last step's overlap area, for its damping's dA/dt.
  double old_area = 0;
};
static_assert(sizeof(Contact) == 80, "the contact record is a stream: keep it packed");

// Written by the force law for every record, in the records' order: the force body i exerts on
// body j (j exerts the opposite on i) and the torque each body receives, all zero unless the pair
// touches. The per-body sum adds them; outputs and probes read them beside the records.
struct ContactLoad {
  Vec2 force{0, 0};
  double torque_i = 0, torque_j = 0;
};

class ContactTable {
 public:
  // Replaces the pair set by `sorted_pairs`: records of pairs that stay keep their history,
  // new pairs start fresh, pairs that left are dropped. O(old + new). A step whose pair set
  // did not change only compares the keys, 8 bytes a pair.
  void update(const PairList& sorted_pairs);
  // update() in two halves, so that the records can be carried over in parallel: stage()
  // takes the new pair set and returns whether it differs; if so, records [0, size()) are
  // undefined until carry_over has run on every part of that range (any split, any order).
  bool stage(const PairList& sorted_pairs);
  void carry_over(std::size_t begin, std::size_t end);

  // Replaces every record and its load (a checkpoint being restored); they must be in canonical
  // order, one load per record.
  void replace(std::vector<Contact> records, std::vector<ContactLoad> loads);

  // After bodies were removed or reordered: drops the records of removed bodies (mapped to ~0u)
  // and renumbers the rest with the store's old -> new map. A record whose bodies changed order
  // is turned round (its i and j, features, normal and load swap or change sign), and the
  // records are sorted into canonical order again; a monotone map (removal) needs neither.
  void remap(const std::vector<std::uint32_t>& old_to_new);

  // Counts the changes of the pair set (stage, update, replace, remap), so that a caller can
  // tell the table still holds the set it staged last.
  std::uint64_t key_version() const { return key_version_; }

  std::vector<Contact>& records() { return records_; }
  const std::vector<Contact>& records() const { return records_; }
  std::size_t size() const { return records_.size(); }

  // One load per record, in the records' order; sized with them (after update, stage, replace or
  // remap), written by the force law. A new pair's load is zero until then.
  std::vector<ContactLoad>& loads() { return loads_; }
  const std::vector<ContactLoad>& loads() const { return loads_; }

  // Each body's contacts, in canonical order, come in two runs: first the records in which it
  // is j (with bodies before it), listed by the index below, then those in which it is i (with
  // bodies after it), the records [records_from(b), records_from(b + 1)) themselves, which need
  // no list. A sum over them needs no locks. Half the entries a list of both would hold, and a
  // quarter of their bytes (4 against 2 x 8 a record): the sums read them every step.
  // Rebuilt by index_bodies after the pair set changed; needs only the pair set, so it may run
  // while carry_over fills the records.
  void index_bodies(std::size_t body_count);
  // Pointer arithmetic on data(), not &v[k]: the last body's end is one past the last element,
  // and with no contacts at all the vector is empty, where v[k] is undefined (UBSan found both).
  const std::uint32_t* as_j_begin(std::size_t body) const { return as_j_.data() + as_j_offsets_[body]; }
  const std::uint32_t* as_j_end(std::size_t body) const { return as_j_.data() + as_j_offsets_[body + 1]; }
  // The first record whose i is `body` or more (records are sorted by i): the records [from(b),
  // from(b + 1)) are those body b has with bodies after it. Indexed with the bodies, for any
  // body up to and including body_count.
  std::size_t records_from(std::size_t body) const { return owned_[body]; }

 private:
  void structure_changed();

  std::vector<Contact> records_, spare_;
  std::vector<ContactLoad> loads_;
  PairList keys_;  // (i, j) of records_, in the same order: the cheap "did anything change?"
  PairList old_keys_;  // keys of spare_ while a staged update is carried over
  std::vector<std::uint32_t> as_j_offsets_, fill_, owned_;
  std::vector<std::uint32_t> as_j_;  // per body, the records it is j in, in record order
  // The per-body index matches records_ for this many bodies; SIZE_MAX when it must be rebuilt.
  std::size_t indexed_bodies_ = static_cast<std::size_t>(-1);
  std::uint64_t key_version_ = 0;
};

}  // namespace polydem
