#include "simulation.hpp"

#include "../core/default_stages.hpp"
#include "../core/spatial_order.hpp"
#include "../core/state_stream.hpp"
#include "../core/world_state.hpp"
#include "fused_pass.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace polydem {
namespace {

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

}  // namespace

Simulation::Simulation(const Registry& registry, TaskSystem& tasks) : registry_(registry), tasks_(tasks) {
  timers_.attach(&tasks_);
  warn = [](const std::string& message) { std::cerr << "polydem: warning: " << message << "\n"; };
  inform = [](const std::string& message) { std::cerr << "polydem: " << message << "\n"; };
  print = [](const std::string& text) { std::cout << text << std::endl; };
}

Simulation::~Simulation() = default;

void Simulation::add_stage(const PluginInfo& info, std::unique_ptr<Stage> stage, bool act, const CaseLocation* where) {
  // One slot per kind for the four core stages (a later line replaces the stage in place).
  auto single = [&](Stage* s) {
    for (StageSlot& slot : slots_)
      if (slot.kind == to_string(info.kind)) {
        slot = {slot.kind, info.name, s};
        return;
      }
    slots_.push_back({to_string(info.kind), info.name, s});
  };
  switch (info.kind) {
    case StageKind::Broadphase:
      broadphase_ = stage_cast<Broadphase>(std::move(stage), info);
      single(broadphase_.get());
      broadphase_where_ = where ? std::optional<CaseLocation>(*where) : std::nullopt;
      break;
    case StageKind::Narrowphase: narrowphase_ = stage_cast<Narrowphase>(std::move(stage), info); single(narrowphase_.get()); break;
    case StageKind::Force: force_ = stage_cast<ForceLaw>(std::move(stage), info); single(force_.get()); break;
    case StageKind::Integrator: integrator_ = stage_cast<Integrator>(std::move(stage), info); single(integrator_.get()); break;
    case StageKind::Source:
      sources_.push_back(stage_cast<Source>(std::move(stage), info));
      source_where_.push_back(where ? std::optional<CaseLocation>(*where) : std::nullopt);
      slots_.push_back({"source", info.name, sources_.back().get()});
      // Sources act as soon as they are declared (as LAMMPS's create_atoms does), so that the
      // particles they place exist, with forces, before the first step; later calls come once
      // per step, for sources that pour over time.
      if (act) sources_.back()->insert(world_);
      break;
    case StageKind::Boundary:
      boundaries_.push_back(stage_cast<Boundary>(std::move(stage), info));
      slots_.push_back({"boundary", info.name, boundaries_.back().get()});
      if (act) boundaries_.back()->create(world_);
      break;
    case StageKind::Probe:
    case StageKind::Output:
      observers_.push_back(stage_cast<Observer>(std::move(stage), info));
      observer_where_.push_back(where ? std::optional<CaseLocation>(*where) : std::nullopt);
      slots_.push_back({to_string(info.kind), info.name, observers_.back().get()});
      break;
  }
}

void Simulation::ensure_core_stages() {
  for (const auto& [kind, name] : kDefaultStages) {
    const bool missing = (kind == StageKind::Broadphase && !broadphase_) ||
                         (kind == StageKind::Narrowphase && !narrowphase_) ||
                         (kind == StageKind::Force && !force_) ||
                         (kind == StageKind::Integrator && !integrator_);
    if (!missing) continue;
    const PluginInfo& info = registry_.get(kind, name);
    add_stage(info, info.create(ParamSet::parse(info.params, {})));
  }
  world_.force_law = force_.get();
}

void Simulation::execute(CaseScript& script, RunMonitor* monitor) {
  execute_commands(script, 0, script.commands.size(), monitor);
}

void Simulation::execute_commands(CaseScript& script, std::size_t first, std::size_t end, RunMonitor* monitor) {
  const long long total = script.total_steps();
  interrupted_ = false;
  for (std::size_t k = first; k < std::min(end, script.commands.size()); ++k) {
    if (interrupted_) return;
    position_.command = k;
    execute(script.commands[k], total, monitor);
  }
}

void Simulation::execute(Command& c, long long total_steps, RunMonitor* monitor) {
  switch (c.type) {
    case CommandType::Timestep:
      world_.dt = c.timestep;
      checked_bodies_ = 0;
      break;
    case CommandType::Gravity: world_.gravity = c.gravity; break;
    case CommandType::Sort: sort_every_ = c.sort_every; break;
    case CommandType::Stage:
      try {
        add_stage(*c.plugin, std::move(c.stage), true, &c.where);
      } catch (const CaseError&) {
        throw;
      } catch (const std::exception& e) {
        throw CaseError(c.where, std::string(describe(c.plugin->kind)) + " '" + c.plugin->name + "': " + e.what());
      }
      break;
    case CommandType::Print: print(c.message); break;
    case CommandType::ReadCheckpoint: {
      // The world only: the loop's counters and the stages' states were the other case's; this
      // case's stages start afresh on it (a broadphase finds the pairs again, and the contact
      // table carries their history over to them).
      StateReader in(c.payload, c.message);
      in.block("case");
      in.block("position");
      load_world(in, world_);
      checked_bodies_ = 0;
      staged_keys_ = ~0ull;
      break;
    }
    case CommandType::Run: {
      SettleRule rule{c.settle_tolerance, c.settle_hold};
      run(c.steps, total_steps, monitor, c.until_settled ? &rule : nullptr);
      break;
    }
  }
}

void Simulation::check_timestep() {
  if (checked_bodies_ == world_.bodies.size()) return;
  checked_bodies_ = world_.bodies.size();
  const double stable = force_->stable_timestep(world_);
  if (world_.dt > stable && !warned_timestep_) {
    warned_timestep_ = true;
    warn("timestep " + fmt(world_.dt) + " s is above the force law's " + stable_estimate() + " (step " +
         std::to_string(world_.step) + "); the run may blow up: lower 'timestep' or the contact stiffness");
  }
}

std::string Simulation::stable_estimate() const {
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < world_.bodies.size(); ++i) mobile += !world_.bodies.fixed(i);
  return "stable estimate " + fmt(force_ ? force_->stable_timestep(world_) : 0.0) + " s for the lightest of the " +
         std::to_string(mobile) + " particles present";
}

bool Simulation::run(long long steps, long long total_steps, RunMonitor* monitor, const SettleRule* settle) {
  if (!(world_.dt > 0)) throw SimulationError("no time step set: add 'timestep DT' before 'run'");
  // Only an exception out of a step (a monitor's, say) leaves the next step's prediction done;
  // the bodies are then between two steps and cannot be run on.
  if (head_done_) throw std::logic_error("run: the last run was abandoned half-way into a step");
  ensure_core_stages();
  check_timestep();
  // Forces of the current state, without touching contact history, so that the first
  // half-step of the integrator sees them (LAMMPS's setup does the same).
  timers_.start();
  world_.setup_pass = true;
  world_.corners.update(world_, tasks_);
  compute_forces();
  sum_forces(false);
  world_.setup_pass = false;
  integrator_->start(world_);
  if (!observed_start_) {
    observed_start_ = true;
    observe_all();
  }
  timers_.lap(StagePart::Observe);
  if (settle) {
    settle_requested_ = true;
    settled_time_.reset();
  }
  position_.steps_done = 0;
  position_.settled = false;
  calm_since_.reset();
  return advance(steps, total_steps, monitor, settle);
}

bool Simulation::advance(long long steps, long long total_steps, RunMonitor* monitor, const SettleRule* settle) {
  const bool adaptive = adaptive_sharing && tasks_.workers() > 1;
  struct Shared {  // whatever ends the loop, the task system shares again afterwards
    TaskSystem& tasks;
    bool& alone;
    ~Shared() {
      tasks.set_alone(false);
      alone = false;
    }
  } shared_after{tasks_, alone_};
  while (position_.steps_done < steps && !position_.settled) {
    const bool fuse = fuse_steps && position_.steps_done + 1 < steps && quiet_after(world_.step + 1, monitor);
    if (adaptive) {
      alone_ = sharing_.alone();
      tasks_.set_alone(alone_);
      const auto start = std::chrono::steady_clock::now();
      step(fuse);
      sharing_.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    } else {
      step(fuse);
    }
    ++steps_run_;
    ++position_.steps_done;
    if (monitor) monitor->step_done(world_, steps_run_, total_steps);
    if (head_done_) continue;  // nothing below falls due after this step: quiet_after said so
    if (settle && world_.step % 100 == 0) {
      bool pouring = false;
      for (const auto& s : sources_) pouring = pouring || !s->done();
      if (pouring || heap_agitation() > settle->tolerance) {
        calm_since_.reset();
      } else {
        if (!calm_since_) calm_since_ = world_.time;
        if (world_.time - *calm_since_ >= settle->hold) {
          position_.settled = true;
          settled_time_ = world_.time;
          inform("settled at step " + std::to_string(world_.step) + " (t = " + fmt(world_.time) + " s)");
        }
      }
    }
    // The checkpoint comes after the settle rule has seen the step, so that it holds the
    // rule's progress for exactly that step; a stop request gets one as well.
    const bool stop = monitor && monitor->stop_requested();
    if (checkpoint && (stop || (checkpoint_every > 0 && world_.step % checkpoint_every == 0))) checkpoint(*this);
    if (stop) {
      interrupted_ = true;
      break;
    }
  }
  if (head_done_) throw std::logic_error("advance: a run ended half-way into a step");
  const bool settled = position_.settled;
  if (settle && !settled && !interrupted_)
    warn("not settled after " + std::to_string(steps) + " steps (t = " + fmt(world_.time) +
         " s): raise the step count, or the damping, or loosen 'tolerance'");
  check_state();
  return settled;
}

bool Simulation::quiet_after(long long step, RunMonitor* monitor) const {
  if (step % 100 == 0) return false;  // the state check, and the settle test of `until settled`
  if (checkpoint && checkpoint_every > 0 && step % checkpoint_every == 0) return false;
  if (monitor && monitor->stop_requested()) return false;  // stop after the coming step, whole
  for (const auto& o : observers_)
    if (o->observes_at(step)) return false;
  return true;
}

double Simulation::heap_agitation() const {
  const ParticleStore& b = world_.bodies;
  std::vector<char> in_heap(b.size(), 0);
  for (const Contact& c : world_.contacts.records())
    if (c.touching && !b.fixed(c.i) && !b.fixed(c.j)) in_heap[c.i] = in_heap[c.j] = 1;
  double energy = 0, mass = 0, diameter = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!in_heap[i]) continue;
    energy += 0.5 * b.mass[i] * b.velocity[i].squaredNorm() + 0.5 * b.inertia[i] * b.omega[i] * b.omega[i];
    mass += b.mass[i];
    diameter += 2 * b.radius[i];
    ++n;
  }
  const double g = world_.gravity.norm();
  if (n == 0 || !(g > 0)) return std::numeric_limits<double>::infinity();
  return (energy / n) / ((mass / n) * g * (diameter / n));
}

void Simulation::compute_forces() { contact_pass(find_contacts()); }

bool Simulation::find_contacts() {
  // A pair set the broadphase did not change, which the table was staged with last (nothing
  // renumbered or restored it since), needs no compare: on a large system the serial copy and
  // compare of an unchanged set is a visible part of the step (bench/HISTORY.md, "engine/sim:
  // an unchanged pair set is not compared").
  Broadphase::Found found;
  at_line(broadphase_where_, broadphase_.get(), [&] { found = broadphase_->current_pairs(world_, tasks_, pairs_); });
  ContactTable& table = world_.contacts;
  const bool changed = (found.changed || table.key_version() != staged_keys_) && table.stage(*found.pairs);
  staged_keys_ = table.key_version();
  timers_.lap(StagePart::Broadphase);
  return changed;
}

void Simulation::contact_pass(bool changed) {
  // Block by block: the contact table carries each record's history over to the new pair set,
  // the narrowphase detects, the force law loads, all while the block is in one core's cache,
  // and the threads synchronise once for the three.
  const auto carry = [&](std::size_t begin, std::size_t end) {
    if (changed) world_.contacts.carry_over(begin, end);
  };
  // The per-body index of the new pair set, for the sums of the next pass, beside the blocks.
  const auto index = [&](std::size_t, std::size_t) { world_.contacts.index_bodies(world_.bodies.size()); };
  const PassKernel side = kernel(StagePart::Sum, index);
  fused_pass(tasks_, timers_, clocks_, world_.contacts.size(), kContactGrain,
             {kernel(StagePart::Broadphase, carry), method_kernel<&Simulation::detect_range>(StagePart::Narrowphase, *this),
              method_kernel<&Simulation::load_range>(StagePart::Force, *this)},
             &side);
}

void Simulation::whole_step_pass(bool and_next_head) {
  // The pair set is the last step's: no history to carry, and the per-body index stands.
  check_sum_inputs();
  const unsigned segments = alone_ ? 1 : tasks_.workers();
  const std::initializer_list<PassKernel> contacts{method_kernel<&Simulation::detect_range>(StagePart::Narrowphase, *this),
                                                   method_kernel<&Simulation::load_range>(StagePart::Force, *this)};
  const PassKernel sum = method_kernel<&Simulation::sum_range>(StagePart::Sum, *this);
  const PassKernel correct = method_kernel<&Simulation::correct_range>(StagePart::Correct, *this);
  if (and_next_head)
    ordered_.run(tasks_, segments, world_.contacts, world_.bodies.size(), contacts,
                 {sum, correct, method_kernel<&Simulation::predict_range>(StagePart::Predict, *this),
                  method_kernel<&Simulation::pose_range>(StagePart::Broadphase, *this)},
                 timers_);
  else
    ordered_.run(tasks_, segments, world_.contacts, world_.bodies.size(), contacts, {sum, correct}, timers_);
}

void Simulation::detect_range(std::size_t begin, std::size_t end) { narrowphase_->detect_range(world_, begin, end); }

void Simulation::load_range(std::size_t begin, std::size_t end) { force_->compute_range(world_, begin, end); }

void Simulation::correct_range(std::size_t begin, std::size_t end) { integrator_->correct_range(world_, begin, end); }

void Simulation::predict_range(std::size_t begin, std::size_t end) {
  integrator_->predict_range(world_, begin, end);
}

void Simulation::pose_range(std::size_t begin, std::size_t end) {
  world_.corners.update_range(world_, begin, end);
  broadphase_->boxes_posed(world_, begin, end);
}

void Simulation::sort_bodies() {
  // Serial and rare (every 1000 steps by default): a pass over every array of the store and the
  // table, and the broadphase starts afresh (the renumbering tells it). The poses are made again
  // below, as after a pour.
  sort_spatially(world_);
  ++sorts_;
  timers_.lap(StagePart::Broadphase);
}

void Simulation::step(bool fuse_next) {
  timers_.start();
  // Predictor and poses (corners, boxes) in one pass: each body is moved and posed by the
  // same worker while it is in cache. Usually the last step's final pass did this already.
  if (!head_done_) {
    posed_layout_ = world_.corners.prepare(world_);
    fused_pass(tasks_, timers_, clocks_, world_.bodies.size(), kBodyGrain,
               {method_kernel<&Simulation::predict_range>(StagePart::Predict, *this),
                method_kernel<&Simulation::pose_range>(StagePart::Broadphase, *this)});
  }
  head_done_ = false;
  if (sort_every_ > 0 && world_.step % sort_every_ == 0) sort_bodies();
  for (auto& b : boundaries_) b->update(world_);
  for (std::size_t k = 0; k < sources_.size(); ++k)
    at_line(source_where_[k], sources_[k].get(), [&] { sources_[k]->insert(world_); });
  check_timestep();
  // Bodies came or went (a source poured, a drain removed): pose the new layout again. Rare:
  // a pour adds one particle every hundred steps or so.
  if (world_.bodies.layout_version() != posed_layout_) world_.corners.update(world_, tasks_);
  timers_.lap(StagePart::Sources);
  const bool changed = find_contacts();
  if (fuse_next) posed_layout_ = world_.corners.prepare(world_);  // sizes only: nothing came or went since
  if (!changed && one_pass_per_step) {
    whole_step_pass(fuse_next);
    ++one_pass_steps_;
  } else {
    contact_pass(changed);
    sum_forces(true, fuse_next);
  }
  head_done_ = fuse_next;
  fused_steps_ += fuse_next;
  world_.time += world_.dt;
  ++world_.step;
  if (world_.step % 100 == 0) check_state();
  observe_all();
  timers_.lap(StagePart::Observe);
}

void Simulation::sum_forces(bool and_correct, bool and_next_head) {
  const ParticleStore& b = world_.bodies;
  check_sum_inputs();
  timers_.lap(StagePart::Sum);
  const PassKernel sum = method_kernel<&Simulation::sum_range>(StagePart::Sum, *this);
  const PassKernel correct = method_kernel<&Simulation::correct_range>(StagePart::Correct, *this);
  if (!and_correct) {
    fused_pass(tasks_, timers_, clocks_, b.size(), kBodyGrain, {sum});
  } else if (!and_next_head) {
    fused_pass(tasks_, timers_, clocks_, b.size(), kBodyGrain, {sum, correct});
  } else {
    // Each body of the block is summed, corrected and, the step being over for it, predicted
    // and posed for the next one. Nothing of another body is read on the way: the sums read the
    // contact loads, which the contact pass finished, and the kernels after them the body itself.
    fused_pass(tasks_, timers_, clocks_, b.size(), kBodyGrain,
               {sum, correct, method_kernel<&Simulation::predict_range>(StagePart::Predict, *this),
                method_kernel<&Simulation::pose_range>(StagePart::Broadphase, *this)});
  }
}

void Simulation::check_sum_inputs() {
  ContactTable& table = world_.contacts;
  table.index_bodies(world_.bodies.size());  // built beside the contact pass already: a check here
  if (table.loads().size() != table.size())
    throw std::logic_error("sum_forces: contact loads not sized with the records");
}

void Simulation::sum_range(std::size_t begin, std::size_t end) {
  ParticleStore& b = world_.bodies;
  const ContactTable& table = world_.contacts;
  const std::vector<ContactLoad>& loads = table.loads();
  const Vec2 g = world_.gravity;
  // Each body's sum in its contacts' canonical order, whichever thread makes it: the records it
  // is j in (with bodies before it), then those it is i in, which follow them in the table. The
  // corrector then moves the block's bodies while their sums are in cache, in the same pass.
  // Contacts apart add a load of +0, which leaves every sum's bits as skipping them would (a sum
  // that starts at +0 is never -0).
  for (std::size_t i = begin; i < end; ++i) {
    Vec2 f(0, 0);
    double t = 0;
    for (const std::uint32_t* k = table.as_j_begin(i); k != table.as_j_end(i); ++k) {
      const ContactLoad& c = loads[*k];
      f += c.force;
      t += c.torque_j;
    }
    for (std::size_t k = table.records_from(i), last = table.records_from(i + 1); k < last; ++k) {
      const ContactLoad& c = loads[k];
      f -= c.force;
      t += c.torque_i;
    }
    if (!b.fixed(i)) f += b.mass[i] * g;
    b.force[i] = f;
    b.torque[i] = t;
  }
}

void Simulation::check_state() const {
  const ParticleStore& b = world_.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    const char* what = nullptr;
    if (!b.position[i].allFinite()) what = "position";
    else if (!b.velocity[i].allFinite()) what = "velocity";
    else if (!std::isfinite(b.angle[i])) what = "angle";
    else if (!std::isfinite(b.omega[i])) what = "angular velocity";
    if (!what) continue;
    throw SimulationError("the run blew up: at step " + std::to_string(world_.step) + " (t = " + fmt(world_.time) +
                          " s) particle " + std::to_string(b.id[i]) + " has a non-finite " + what +
                          ". Usually the time step is too large for the contact stiffness (" + stable_estimate() +
                          ") or particles were created deeply overlapping; lower 'timestep'.",
                          world_.step, b.id[i]);
  }
  check_overlaps();
  check_domain();
}

void Simulation::check_domain() const {
  // A particle far outside everything the walls enclose has left the system: shot out by a
  // blow-up, or falling for ever past a floor's end. The run would go on, silently wrong (and
  // ever slower, as boxes grow), so it stops. "Far": ten times the walls' extent beyond them.
  const ParticleStore& b = world_.bodies;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!b.fixed(i)) continue;
    lo = lo.cwiseMin(b.position[i] - Vec2(b.radius[i], b.radius[i]));
    hi = hi.cwiseMax(b.position[i] + Vec2(b.radius[i], b.radius[i]));
  }
  if (!(hi.x() >= lo.x())) return;  // no walls: no domain to leave
  const double margin = 10 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    const Vec2& x = b.position[i];
    if (x.x() > lo.x() - margin && x.x() < hi.x() + margin && x.y() > lo.y() - margin && x.y() < hi.y() + margin)
      continue;
    throw SimulationError("particle " + std::to_string(b.id[i]) + " left the domain: at step " +
                          std::to_string(world_.step) + " (t = " + fmt(world_.time) + " s) it is at (" +
                          fmt(x.x()) + ", " + fmt(x.y()) + "), more than ten times the walls' extent away from them. "
                          "If it fell past a floor's end, add 'boundary drain below Y'; if it was shot out, the "
                          "time step is too large for the contacts (" + stable_estimate() + ").",
                          world_.step, b.id[i]);
  }
}

void Simulation::check_overlaps() const {
  // A contact law holds for overlaps small against the particles; far beyond, the run is no
  // longer the physics it claims (particles tunnel, pass through walls). The smaller particle's
  // whole radius in depth (disc contacts), or half its area (polygon pairs, whose overlap the
  // area laws measure), is past any load a contact law models: stop and say so. (Half a radius
  // still occurs in deliberately soft test gases, so the line is drawn further out.)
  const ParticleStore& b = world_.bodies;
  for (const Contact& c : world_.contacts.records()) {
    if (!c.touching) continue;
    const bool i_mobile = !b.fixed(c.i), j_mobile = !b.fixed(c.j);
    const std::uint32_t small = !i_mobile ? c.j : !j_mobile ? c.i : (b.radius[c.i] < b.radius[c.j] ? c.i : c.j);
    const double radius = b.radius[small], area = world_.shapes[b.shape[small]].area;
    const double depth = -c.distance;
    std::string what;
    if (depth > radius) what = "overlap by " + fmt(depth) + " m, " + fmt(100 * depth / radius) + "% of the smaller radius";
    else if (c.old_area > 0.5 * area) what = "overlap by " + fmt(100 * c.old_area / area) + "% of the smaller one's area";
    if (what.empty()) continue;
    auto name = [&](std::uint32_t k) { return (b.fixed(k) ? "wall " : "particle ") + std::to_string(b.id[k]); };
    throw SimulationError("the run blew up: at step " + std::to_string(world_.step) + " (t = " + fmt(world_.time) +
                          " s) " + name(c.i) + " and " + name(c.j) + " " + what +
                          ". The contacts are far too soft for the load, or the time step too large for them "
                          "(" + stable_estimate() + "): raise the stiffness or lower 'timestep'.",
                          world_.step, b.id[small]);
  }
}

template <class F>
void Simulation::at_line(const std::optional<CaseLocation>& where, const Stage* stage, F&& f) {
  if (!where) return f();
  try {
    f();
  } catch (const CaseError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (const StageSlot& slot : slots_)
      if (slot.stage == stage && what.rfind(slot.kind + " " + slot.name, 0) != 0)  // unless it names itself
        what = slot.kind + " '" + slot.name + "': " + what;
    throw CaseError(*where, what);
  }
}

void Simulation::observe_all() {
  for (std::size_t k = 0; k < observers_.size(); ++k)
    at_line(observer_where_[k], observers_[k].get(), [&] { observers_[k]->observe(world_); });
}

void Simulation::finish() {
  for (std::size_t k = 0; k < observers_.size(); ++k)
    at_line(observer_where_[k], observers_[k].get(), [&] { observers_[k]->finish(world_); });
}

std::vector<std::pair<std::string, const Observer*>> Simulation::observers() const {
  std::vector<std::pair<std::string, const Observer*>> list;
  for (const StageSlot& slot : slots_)
    if (const auto* o = dynamic_cast<const Observer*>(slot.stage)) list.emplace_back(slot.name, o);
  return list;
}

std::vector<std::pair<std::string, std::string>> Simulation::pipeline() const {
  std::vector<std::pair<std::string, std::string>> names;
  for (const StageSlot& slot : slots_) names.emplace_back(slot.kind, slot.name);
  return names;
}

}  // namespace polydem
