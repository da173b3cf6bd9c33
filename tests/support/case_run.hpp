#pragma once
// Helpers for tests that drive the engine through case text, as a user's case file would.
#include <memory>
#include <string>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "sched/thread_pool.hpp"
#include "sim/simulation.hpp"

namespace polydem::test {

// Everything a run needs, kept alive together (the simulation refers to the registry and tasks).
struct CaseRun {
  Registry registry;
  std::unique_ptr<TaskSystem> tasks;
  std::unique_ptr<Simulation> sim;
  CaseScript script;
  World& world() { return sim->world(); }
};

// Reads `text` as a case file named `name` and builds the engine on `tasks`, without executing
// anything. Observers write to `out_dir`.
inline std::unique_ptr<CaseRun> prepare_case_on(std::unique_ptr<TaskSystem> tasks, const std::string& text,
                                                const std::string& out_dir = ".", const Variables& vars = {},
                                                const std::string& name = "test.case") {
  auto run = std::make_unique<CaseRun>();
  register_builtin_plugins(run->registry);
  run->script = read_case_text(text, name, vars, run->registry);
  run->tasks = std::move(tasks);
  run->sim = std::make_unique<Simulation>(run->registry, *run->tasks);
  run->sim->warn = [](const std::string&) {};
  run->sim->inform = [](const std::string&) {};
  run->world().output_dir = out_dir;
  return run;
}

// The same with `threads` threads: the serial task system for 1, a thread pool for more.
inline std::unique_ptr<CaseRun> prepare_case(const std::string& text, unsigned threads = 1,
                                             const std::string& out_dir = ".", const Variables& vars = {},
                                             const std::string& name = "test.case") {
  std::unique_ptr<TaskSystem> tasks;
  if (threads == 1) tasks = std::make_unique<SerialTaskSystem>();
  else tasks = std::make_unique<ThreadPoolTaskSystem>(threads);
  return prepare_case_on(std::move(tasks), text, out_dir, vars, name);
}

// The same, then executes every command (so a text ending in `run N` has run).
inline std::unique_ptr<CaseRun> run_case(const std::string& text, unsigned threads = 1,
                                         const std::string& out_dir = ".", const Variables& vars = {},
                                         const std::string& name = "test.case") {
  auto run = prepare_case(text, threads, out_dir, vars, name);
  run->sim->execute(run->script, nullptr);
  return run;
}

// Adds one mobile disc and returns its store index.
inline std::size_t add_disc(World& w, double radius, Vec2 position, Vec2 velocity = {0, 0}, double omega = 0,
                            double density = 2500) {
  NewBody b;
  b.shape = w.shapes.add(make_disc(radius));
  b.position = position;
  b.velocity = velocity;
  b.omega = omega;
  b.density = density;
  return w.bodies.add(b, w.shapes, w.time);
}

// A fresh temporary directory for a test's output files.
std::string temp_dir(const std::string& tag);

}  // namespace polydem::test
