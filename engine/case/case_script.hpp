#pragma once
// A case file read and checked in full, ready to execute. Reading builds every stage (so a bad
// parameter on line 40 is reported before the run on line 10 starts), loads plugin libraries and
// substitutes variables; executing the commands in order is the Simulation's job.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../core/registry.hpp"
#include "../core/types.hpp"
#include "case_error.hpp"

namespace polydem {

enum class CommandType { Timestep, Gravity, Sort, Stage, Run, Print, ReadCheckpoint };

struct Command {
  CommandType type = CommandType::Run;
  CaseLocation where;
  std::string text;            // the line's words after substitution, one blank apart
  std::string message;         // Print: the words after 'print'; ReadCheckpoint: the file's path
  std::string payload;         // ReadCheckpoint: the checkpoint's payload, read and checked with the case
  double timestep = 0;         // Timestep
  Vec2 gravity{0, 0};          // Gravity
  long long sort_every = 0;    // Sort: reorder the bodies in space every this many steps
  long long steps = 0;         // Run
  // Run ... until settled: stop early once the heap's mean kinetic energy per particle has
  // stayed below tolerance * m g d (its mass, gravity, diameter) for `hold` seconds.
  bool until_settled = false;
  double settle_tolerance = 1e-5;
  double settle_hold = 0.1;
  const PluginInfo* plugin = nullptr;  // Stage
  std::unique_ptr<Stage> stage;        // Stage: built when read, handed over when executed
};

struct CaseScript {
  std::string path;
  std::vector<Command> commands;
  std::map<std::string, std::string> variables;  // final values, for the run's summary
  // `checkpoint every N` (the last such line; 0: none). A setting of the whole run, not a
  // command in the sequence: it changes no physics, so a checkpoint's case check ignores it.
  long long checkpoint_every = 0;
  // Set when the case reads but cannot run: polygons with a force law for discs only. `polydem
  // run` (and --check) refuses it; `polydem export` may still write it for the peers, whose
  // discs stand in for the polygons.
  std::optional<CaseError> not_runnable;
  // What is surely a typo but not an error (a -var no line uses, a case without a run): the
  // program prints each as a warning.
  std::vector<std::string> warnings;
  long long total_steps() const {
    long long n = 0;
    for (const auto& c : commands)
      if (c.type == CommandType::Run) n += c.steps;
    return n;
  }
};

}  // namespace polydem
