// Simulation::save_state and resume: a run's checkpoint and how a resumed run picks up from it.
//
//   case script:  timestep  gravity  box  source ...  force ...  run 1000  probe ...  run 5000
//   checkpoint:                                                   done      (k of 5000 done)
//   resume:       -- set again, stages rebuilt but not acting --  skipped   advance from k, then the rest
#include <cstring>

#include "core/state_stream.hpp"
#include "core/world_state.hpp"
#include "simulation.hpp"

namespace polydem {
namespace {

void put_optional(StateWriter& out, const std::optional<double>& v) {
  out.put(v.has_value());
  out.put(v.value_or(0.0));
}

std::optional<double> get_optional(StateReader& in) {
  const bool has = in.get<bool>();
  const double v = in.get<double>();
  return has ? std::optional<double>(v) : std::nullopt;
}

}  // namespace

void Simulation::save_state(StateWriter& out) const {
  std::size_t h = out.begin_block("position");
  out.put(position_.command);
  out.put(position_.steps_done);
  out.put(position_.settled);
  out.end_block(h);

  save_world(world_, out);

  h = out.begin_block("loop");
  out.put(steps_run_);
  out.put(observed_start_);
  out.put(settle_requested_);
  put_optional(out, settled_time_);
  put_optional(out, calm_since_);
  out.put(warned_timestep_);
  out.put<std::uint64_t>(checked_bodies_);
  // Stage seconds, so that a resumed run's summary adds up the whole run (not bit-exact: wall time).
  for (std::size_t k = 0; k < kStageParts; ++k) out.put(timers_.seconds(k));
  out.end_block(h);

  h = out.begin_block("stages");
  out.put<std::uint64_t>(slots_.size());
  for (const StageSlot& slot : slots_) {
    const std::size_t s = out.begin_block(slot.kind + " " + slot.name);
    slot.stage->save_state(out);
    out.end_block(s);
  }
  out.end_block(h);
}

void Simulation::load_loop_state(StateReader& outer) {
  StateReader in = outer.block("loop");
  in.get(steps_run_);
  in.get(observed_start_);
  in.get(settle_requested_);
  settled_time_ = get_optional(in);
  calm_since_ = get_optional(in);
  in.get(warned_timestep_);
  checked_bodies_ = in.get<std::uint64_t>();
  for (std::size_t k = 0; k < kStageParts; ++k) timers_.add(k, in.get<double>());
  in.expect_end();
}

void Simulation::load_stage_states(StateReader& outer) {
  StateReader in = outer.block("stages");
  const auto count = in.get<std::uint64_t>();
  if (count != slots_.size())
    throw StateError(in.what() + ": the checkpoint has " + std::to_string(count) + " stages, the case " +
                     std::to_string(slots_.size()) + " up to that point");
  for (const StageSlot& slot : slots_) {
    std::string name;
    StateReader block = in.any_block(name);
    if (name != slot.kind + " " + slot.name)
      throw StateError(in.what() + ": the checkpoint has stage '" + name + "' where the case has '" + slot.kind +
                       " " + slot.name + "'");
    try {
      slot.stage->load_state(block, world_);
    } catch (const StateError&) {
      throw;
    } catch (const std::exception& e) {
      throw StateError(block.what() + ": " + e.what());
    }
    block.expect_end();
  }
  in.expect_end();
}

void Simulation::resume(CaseScript& script, StateReader& in, RunMonitor* monitor) {
  restore(script, in);
  go_on(script, monitor);
}

void Simulation::restore(CaseScript& script, StateReader& in) {
  StateReader p = in.block("position");
  ScriptPosition at;
  p.get(at.command);
  p.get(at.steps_done);
  p.get(at.settled);
  p.expect_end();
  if (at.command >= script.commands.size() || script.commands[at.command].type != CommandType::Run)
    throw StateError(in.what() + ": command " + std::to_string(at.command + 1) + " of the case is not a 'run'");
  // The commands already executed, without their effects on the world: those are in the state.
  for (std::size_t k = 0; k <= at.command; ++k) {
    Command& c = script.commands[k];
    switch (c.type) {
      case CommandType::Timestep: world_.dt = c.timestep; break;
      case CommandType::Gravity: world_.gravity = c.gravity; break;
      case CommandType::Sort: sort_every_ = c.sort_every; break;
      case CommandType::Stage: add_stage(*c.plugin, std::move(c.stage), /*act=*/false, &c.where); break;
      case CommandType::Print: break;           // printed before the checkpoint was taken
      case CommandType::ReadCheckpoint: break;  // the world is the checkpoint's own, below
      case CommandType::Run: ensure_core_stages(); break;  // as run() did when it started
    }
  }
  load_world(in, world_);
  load_loop_state(in);
  load_stage_states(in);
  in.expect_end();
  position_ = at;
}

void Simulation::go_on(CaseScript& script, RunMonitor* monitor) {
  const ScriptPosition at = position_;
  interrupted_ = false;
  const Command& current = script.commands[at.command];
  const SettleRule rule{current.settle_tolerance, current.settle_hold};
  advance(current.steps, script.total_steps(), monitor, current.until_settled ? &rule : nullptr);
  if (interrupted_) return;
  execute_commands(script, at.command + 1, script.commands.size(), monitor);
}

}  // namespace polydem
