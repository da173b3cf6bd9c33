#pragma once
// All bodies of a simulation as a structure of arrays. The hot arrays (kinematics, forces,
// mass properties) are what the per-step kernels stream over; ids and pour times are cold.
// Walls and floors are bodies too, flagged fixed: they take part in contacts like any other
// polygon, their integrator skips them, and the force they receive is what a base-pressure
// probe measures (the paper's code does the same).
#include <array>
#include <vector>

#include "types.hpp"

namespace polydem {

enum BodyFlags : std::uint8_t {
  kFixed = 1,  // infinite mass: never moved by forces
};

struct NewBody {
  std::uint32_t shape = 0;
  Vec2 position{0, 0};
  double angle = 0;
  Vec2 velocity{0, 0};
  double omega = 0;
  double density = 1;  // kg/m^2: in 2D a body's mass is per unit depth
  bool fixed = false;
  std::uint8_t size_class = 0;  // which of its source's radii it was drawn with
};

class ShapeLibrary;

class ParticleStore {
 public:
  // Index of the new body. Mobile particles get ids 0, 1, 2, ... in insertion order; fixed
  // bodies get ids -1, -2, ... so that particle ids are what a user counts.
  std::size_t add(const NewBody& body, const ShapeLibrary& shapes, double time_now);

  // Removes the bodies marked in `doomed` (one flag per body), keeping the others in order.
  // Returns the old index -> new index map (kRemoved for removed bodies). Ids stay as they were.
  static constexpr std::uint32_t kRemoved = ~0u;
  std::vector<std::uint32_t> remove(const std::vector<char>& doomed);
  // Puts the bodies in a new order: new body k is old body order[k] (a permutation of every
  // index). Returns the old index -> new index map. Ids, and so every output, stay as they were.
  std::vector<std::uint32_t> permute(const std::vector<std::uint32_t>& order);

  std::size_t size() const { return position.size(); }
  std::size_t mobile_count() const { return mobile_count_; }
  bool fixed(std::size_t i) const { return flags[i] & kFixed; }
  // Changes whenever bodies are added or removed, so caches laid out per body know to rebuild.
  std::uint64_t layout_version() const { return layout_version_; }
  // Changes when bodies are removed or reordered (indices shift); additions only append.
  std::uint64_t renumber_version() const { return renumber_version_; }
  // The old -> new index map of the last renumbering (remove() or permute(); kRemoved for a
  // removed body), which made renumber_version() what it is: a stage that keeps state per body
  // can renumber it instead of building it again. Empty before any renumbering, and in a store
  // restored from a checkpoint.
  const std::vector<std::uint32_t>& last_renumbering() const { return last_renumbering_; }

  // The counters that are not per body, for checkpoints: a restored store must hand out the
  // same next ids and report the same versions as the one that was saved.
  struct Counters {
    std::uint64_t mobile_count = 0;
    std::int64_t next_mobile_id = 0, next_fixed_id = -1;
    std::uint64_t layout_version = 0, renumber_version = 0;
  };
  Counters counters() const {
    return {mobile_count_, next_mobile_id_, next_fixed_id_, layout_version_, renumber_version_};
  }
  void restore_counters(const Counters& c) {
    last_renumbering_.clear();  // whatever it was, it did not lead to the restored version
    mobile_count_ = c.mobile_count;
    next_mobile_id_ = c.next_mobile_id;
    next_fixed_id_ = c.next_fixed_id;
    layout_version_ = c.layout_version;
    renumber_version_ = c.renumber_version;
  }

  // Hot state.
  std::vector<Vec2> position, velocity, force;
  std::vector<double> angle, omega, torque;
  std::vector<double> inv_mass, inv_inertia;  // zero for fixed bodies
  std::vector<double> mass, inertia;          // kg/m and kg m (per unit depth); +inf when fixed
  std::vector<double> radius;                 // bounding radius, copied from the shape
  std::vector<std::uint32_t> shape;
  std::vector<std::uint8_t> flags;
  // Higher time derivatives (2nd to 5th) of position and angle, for predictor-correctors; kept
  // unscaled so that a new time step between runs needs no rescaling. Zero for new bodies.
  std::vector<std::array<Vec2, 4>> position_derivatives;
  std::vector<std::array<double, 4>> angle_derivatives;
  // Cold bookkeeping.
  std::vector<std::int64_t> id;
  std::vector<double> pour_time;
  std::vector<std::uint8_t> size_class;

  // Applies f to every per-body array, in this fixed order, so that removing, reordering,
  // saving and loading cannot miss one (the checkpoint's body block is written in this order).
  template <class F>
  void for_each_array(F&& f) {
    f(position), f(velocity), f(force), f(angle), f(omega), f(torque), f(inv_mass), f(inv_inertia), f(mass),
        f(inertia), f(radius), f(shape), f(flags), f(position_derivatives), f(angle_derivatives), f(id),
        f(pour_time), f(size_class);
  }
  template <class F>
  void for_each_array(F&& f) const {
    const_cast<ParticleStore*>(this)->for_each_array([&](const auto& v) { f(v); });
  }

 private:

  std::size_t mobile_count_ = 0;
  std::int64_t next_mobile_id_ = 0;  // never reused, also after removals
  std::uint64_t layout_version_ = 0;
  std::uint64_t renumber_version_ = 0;
  std::vector<std::uint32_t> last_renumbering_;
  std::int64_t next_fixed_id_ = -1;
};

}  // namespace polydem
