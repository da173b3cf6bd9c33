#pragma once
// The stage kinds of one time step (ARCHITECTURE.md section 1). Each is a small interface with
// one coarse call per block of work: the loops over particles and pairs stay inside the plugin,
// where the compiler can inline the kernels; there is never a virtual call per pair.
//
// The per-record and per-body stages work on ranges ([begin, end) of the contact records or of
// the bodies, each item on its own), so that the engine can run two of them in one parallel pass:
// detection and force law block by block, then force sums and corrector body by body. Every pass
// wakes the threads once and waits for them once; on a virtual machine a wake-up costs tens of
// microseconds, a good part of a small system's whole step, so passes are what a step's
// parallel speedup is made of (bench/HISTORY.md, "engine/core/stages.hpp: two kernels in one
// pass").
#include <string>
#include <vector>

#include "contact_table.hpp"
#include "exported_system.hpp"
#include "shape_library.hpp"

namespace polydem {

struct World;
class TaskSystem;
class StateWriter;

// Items per block of the ranged passes. Contacts: ~128 polygon pairs (a few microseconds each)
// or disc pairs, enough to amortise handing out a block, few enough that two threads finish
// within a block of each other. Bodies: the per-body work is a few dozen flops, so 128 bodies
// take a few microseconds; larger body blocks left two threads less evenly loaded
// (bench/HISTORY.md, "engine/core/stages.hpp: blocks of 128 bodies").
inline constexpr std::size_t kContactGrain = 128;
inline constexpr std::size_t kBodyGrain = 128;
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

// Finds every pair (i < j) whose bounding boxes (world.corners.boxes(), current when it is
// called) overlap, at least one body mobile; sorted.
class Broadphase : public Stage {
 public:
  virtual void find_pairs(const World& world, TaskSystem& tasks, PairList& pairs) = 0;
  // What the engine's step calls: the pair set, without a copy where the broadphase keeps one.
  // `changed` false promises the very set the previous call gave (a sort that was skipped), so
  // the contact table need not compare it again. The default runs find_pairs into `scratch`.
  struct Found {
    const PairList* pairs;
    bool changed;
  };
  virtual Found current_pairs(const World& world, TaskSystem& tasks, PairList& scratch) {
    find_pairs(world, tasks, scratch);
    return {&scratch, true};
  }
  // Called by the engine's step on every range of bodies it has just posed, in the pass that
  // poses them (while their boxes are in cache), before this step's current_pairs: ranges in
  // any order, on any thread, at once. Default: nothing.
  virtual void boxes_posed(const World& /*world*/, std::size_t /*begin*/, std::size_t /*end*/) {}
};

// For every record in world.contacts: distance, normal, contact point, touching flag. (A polygon
// pair that touched may be passed on unmeasured to a law that confirms it, see ForceLaw.)
class Narrowphase : public Stage {
 public:
  // Records [begin, end) only, each independently of every other.
  virtual void detect_range(World& world, std::size_t begin, std::size_t end) = 0;
  // All records, in parallel (tests and tools; the engine fuses detect_range with the force law).
  void detect(World& world, TaskSystem& tasks);
};

// For every touching record: the force and torques, into the record (never into the bodies).
class ForceLaw : public Stage {
 public:
  // Records [begin, end) only, each independently of every other, after the narrowphase has
  // seen them: writes each one's load (world.contacts.loads(), the same index), zero where the
  // pair does not touch.
  virtual void compute_range(World& world, std::size_t begin, std::size_t end) = 0;
  // All records, in parallel (tests and tools).
  void compute(World& world, TaskSystem& tasks);
  // Largest time step this law integrates stably for the current bodies (s), or +inf.
  virtual double stable_timestep(const World& world) const = 0;
  // Energy stored in the contacts' springs (J per unit depth), for energy bookkeeping.
  virtual double stored_energy(const World& world) const = 0;
  // Whether the law models contacts between these two kinds of shape.
  virtual bool handles(ShapeKind /*a*/, ShapeKind /*b*/) const { return true; }
  // Whether the law measures the overlap of every touching polygon pair itself and clears
  // `touching` where it finds none. A narrowphase may then pass on, unmeasured, the polygon pairs
  // that touched at the last step (contact_detection.hpp): the law's verdict replaces its own.
  virtual bool confirms_polygon_overlap() const { return false; }
  // The law for `polydem export`, if other codes have its counterpart; throws std::runtime_error
  // (with the reason) when they have it but not as this case sets it.
  virtual std::optional<ExportedLaw> exported() const { return std::nullopt; }
};

// Advances the mobile bodies: predict before the forces, correct after them.
class Integrator : public Stage {
 public:
  // Called at the start of every run, once the forces of the current state are known.
  virtual void start(World& /*world*/) {}
  // Bodies [begin, end) only, each on its own; the engine runs it in the pass that poses the
  // bodies (corners and boxes) for the broadphase.
  virtual void predict_range(World& world, std::size_t begin, std::size_t end) = 0;
  // Bodies [begin, end) only, once their force and torque sums are in the store; the engine
  // runs it in the pass that makes the sums. Between two steps nothing else may run: the engine
  // then predicts the block's bodies for the next step in the same pass, right after correcting
  // them, so a body's correction and its next prediction must depend on that body alone.
  virtual void correct_range(World& world, std::size_t begin, std::size_t end) = 0;
  // All bodies, in parallel (tests and tools).
  void predict(World& world, TaskSystem& tasks);
  void correct(World& world, TaskSystem& tasks);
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
  // Whether it may make polygons, so that the case reader can refuse a force law that handles
  // only discs before the run, not at the first polygon pair.
  virtual bool makes_polygons() const { return false; }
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
// A probe's current result as named columns of equal length (the columns of the file it
// writes), for callers that read it without the file: the Python module.
struct ResultTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[k] is the column names[k]
};

class Observer : public Stage {
 public:
  virtual void observe(const World& world) = 0;
  // Whether observe() after step `step` will read the state. Where no observer will (nor a
  // checkpoint, nor the engine's own checks), the engine runs that step's last pass together
  // with the next step's first, and observe() then sees the bodies already predicted for the
  // next step. Only `true` is always safe, hence the default; an observer that acts every N
  // steps says so, and saves the threads one wake-up a step between its frames.
  virtual bool observes_at(long long /*step*/) const { return true; }
  virtual void finish(const World& world) = 0;
  // The files and directories it writes, relative to the output directory (numbered series by
  // their first name), so that the case reader refuses two lines that would write one file.
  virtual std::vector<std::string> files() const { return {}; }
  // The result as it stands now (a window's mean so far), or an empty table where there is none
  // to offer (series writers). Never changes the observer.
  virtual ResultTable results() const { return {}; }
};

// Measurements (pressures, stresses, energies) that accumulate over steps.
class Probe : public Observer {};

// Writers of state (CSV tables, VTK frames).
class Output : public Observer {};

}  // namespace polydem
