#pragma once
// The stage kinds of one time step (ARCHITECTURE.md section 1). Each is a small interface with
// one coarse call per step: the loops over particles and pairs stay inside the plugin, where the
// compiler can inline the kernels; there is never a virtual call per pair.
#include <string>

#include "contact_table.hpp"
#include "exported_system.hpp"
#include "shape_library.hpp"

namespace polydem {

struct World;
class TaskSystem;
class StateWriter;
class StateReader;

enum class StageKind { Broadphase, Narrowphase, Force, Integrator, Source, Boundary, Probe, Output };
inline constexpr StageKind kAllStageKinds[] = {StageKind::Broadphase, StageKind::Narrowphase,
                                               StageKind::Force,      StageKind::Integrator,
                                               StageKind::Source,     StageKind::Boundary,
                                               StageKind::Probe,      StageKind::Output};

// The case-file command word of each kind ("broadphase", "force", ...).
const char* to_string(StageKind kind);
// What one plugin of the kind is called in messages ("force law", ...).
const char* describe(StageKind kind);

class Stage {
 public:
  virtual ~Stage() = default;
  // Checkpoints (engine/core/state_stream.hpp). A stage that keeps anything between steps that
  // changes what it does next (a random stream, counters, a sample window, a file it appends
  // to) writes all of it here and reads it back into a stage freshly built from the same case
  // line. `world` is already restored when load_state is called. Default: nothing to keep.
  // A stage that keeps such state and does not write it makes resumed runs differ.
  virtual void save_state(StateWriter& /*out*/) const {}
  virtual void load_state(StateReader& /*in*/, const World& /*world*/) {}
};

// Finds every pair (i < j) whose bounding boxes overlap, at least one body mobile; sorted.
class Broadphase : public Stage {
 public:
  virtual void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) = 0;
};

// For every record in world.contacts: distance, normal, contact point, touching flag.
class Narrowphase : public Stage {
 public:
  virtual void detect(World& world, TaskSystem& tasks) = 0;
};

// For every touching record: the force and torques, into the record (never into the bodies).
class ForceLaw : public Stage {
 public:
  virtual void compute(World& world, TaskSystem& tasks) = 0;
  // Largest time step this law integrates stably for the current bodies (s), or +inf.
  virtual double stable_timestep(const World& world) const = 0;
  // Energy stored in the contacts' springs (J per unit depth), for energy bookkeeping.
  virtual double stored_energy(const World& world) const = 0;
  // Whether the law models contacts between these two kinds of shape.
  virtual bool handles(ShapeKind /*a*/, ShapeKind /*b*/) const { return true; }
  // The law for `polydem export`, if other codes have its counterpart.
  virtual std::optional<ExportedLaw> exported() const { return std::nullopt; }
};

// Advances the mobile bodies: predict before the forces, correct after them.
class Integrator : public Stage {
 public:
  // Called at the start of every run, once the forces of the current state are known.
  virtual void start(World& /*world*/) {}
  virtual void predict(World& world, TaskSystem& tasks) = 0;
  virtual void correct(World& world, TaskSystem& tasks) = 0;
};

// Inserts particles; called every step, after predict and before the broadphase.
class Source : public Stage {
 public:
  virtual void insert(World& world) = 0;
  // Whether the source has nothing more to insert (a heap is not settled while it pours).
  virtual bool done() const { return true; }
  // How many particles it will insert in all (0 if it cannot say), for the memory check
  // made when the case is read.
  virtual long long expected_particles() const { return 0; }
  // For `polydem export`: appends what insert() would add in the steps from world.step up to
  // `last_step` (exclusive) if no spot were ever busy, without changing the source. Returns
  // false if the source cannot say in advance; a source that is done() has nothing to plan.
  virtual bool plan(const World& /*world*/, long long /*last_step*/, std::vector<PlannedInsertion>& /*out*/) const {
    return done();
  }
};

// Walls and floors: creates its fixed bodies once, may move them every step.
class Boundary : public Stage {
 public:
  virtual void create(World& world) = 0;
  virtual void update(World& /*world*/) {}
  // For `polydem export`: appends the walls as half-planes and the removal limits. Returns
  // false if the boundary has no such description (then the case cannot be exported).
  virtual bool describe(std::vector<WallPlane>& /*walls*/, DomainLimits& /*limits*/) const { return false; }
};

// Called after every step; decides itself when to act, and writes its files in finish.
class Observer : public Stage {
 public:
  virtual void observe(const World& world) = 0;
  virtual void finish(const World& world) = 0;
};

// Measurements (pressures, stresses, energies) that accumulate over steps.
class Probe : public Observer {};

// Writers of state (CSV tables, VTK frames).
class Output : public Observer {};

}  // namespace polydem
