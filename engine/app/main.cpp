// polydem: the command-line program. `polydem --help` says what it does.
#include <boost/thread/thread.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "bench.hpp"
#include "export_command.hpp"
#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "core/state_stream.hpp"
#include "io/atomic_file.hpp"
#include "sim/checkpoint_directory.hpp"
#include "io/run_log.hpp"
#include "sim/run_report.hpp"
#include "plugin_listing.hpp"
#include "progress.hpp"
#include "share_passes_option.hpp"
#include "sim/case_run.hpp"
#include "sim/stage_table.hpp"

#define POLYDEM_VERSION_TEXT "0.1.0 (vector instructions: " POLYDEM_SIMD_NAME ")"

namespace polydem {
namespace {

const char* const kRunUsage = R"(usage:
  polydem run CASE [--threads N] [--out DIR] [-var NAME VALUE]... [--check] [--quiet]
              [--checkpoint-every N] [--resume] [--share-passes auto|always]

Executes the case file CASE (LAMMPS style: one command per line, '#' comments, ${name}
variables, 'run N' advances N steps; docs/case_files.md lists the commands).

  --threads N, -t N
                  worker threads (default: all cores); results are bit-identical for any N
  --share-passes auto|always
                  auto (default): steps run on one thread while that has been faster than
                  sharing them (small systems, where waking a thread costs more than it
                  saves; both ways are timed again 256 and 512 steps after a choice
                  is made or changed, then every 4096 steps); always: every step is
                  shared. Results are the same either way
  --out DIR, -o DIR
                  output directory (default: out/<case name>); created if missing; one run
                  at a time may write in it (DIR/.polydem.lock)
  -var NAME VALUE, -v NAME VALUE
                  sets ${NAME}; wins over the case file's 'variable' lines (repeatable)
  --check         reads and checks the whole case, runs nothing
  --quiet, -q     no progress bar or log lines
  --checkpoint-every N
                  writes the complete state to DIR/checkpoint/ every N steps (the newest two
                  are kept); wins over the case's 'checkpoint every N'; 0: never
  --resume        goes on from the newest whole checkpoint in DIR/checkpoint/ (a damaged one
                  is skipped, saying so) and ends exactly as a run never stopped would: same
                  state_hash, same final.csv, same series. Give the same case, -var values and
                  --out; the thread count may differ. Refused if the case's commands changed;
                  exit 1 if there is no checkpoint. A run without --resume moves the old ones
                  aside, to DIR/checkpoint.earlier.K/; never deletes them.

Every run writes into its output directory:
  final.csv      id,x,y,angle,vx,vy,omega per particle in id order, round-trip exact
  summary.json   particles, steps, threads, wall_seconds, particle_steps_per_second,
                 stage_seconds, state_hash, status (finished, stopped or failed), ...
  log.polydem    the command, the input echoed with variables substituted, thermo lines,
                 warnings and the stage table
and whatever the case's probes and outputs write.

exit status: 0 done, 1 the case or the run failed (the message says where), 2 bad usage,
3 stopped by SIGINT/SIGTERM (Ctrl-C) after a finished step, with every output written
and a checkpoint to go on from with --resume (the message gives the command)
)";

const char* const kUsage = R"(polydem - a discrete-element engine for 2D convex polygons and discs

usage:
  polydem run CASE [--threads N] [--out DIR] [-var NAME VALUE]... [--check] [--quiet]
              [--checkpoint-every N] [--resume] [--share-passes auto|always]
  polydem plugins [KIND]
  polydem export --to json|lammps|liggghts|yade CASE DIR [-var NAME VALUE]... [--processes P]
  polydem bench [--shape heptagon|disc|N-gon] [--particles N] [--threads T] [--steps S]
                [--warmup W] [--repeat R] [--save DIR | --from DIR] [--share-passes auto|always]
                [--sort N] [--quiet]
  polydem --help | --version

run        executes the case file CASE ('polydem run --help' lists its options and outputs)
plugins    lists every plugin of every kind (or of KIND: broadphase, narrowphase, force,
           integrator, source, boundary, probe, output) with parameters, units and defaults
export     writes the case as a model every DEM code can run (DIR/model.json) and, with a
           peer's name, that code's deck: the same particles, walls, contact law, time step
           (see 'polydem export --help' and validation/README.md)
bench      times the full pipeline on a dense packing (default 4500 heptagons, 1000 steps after
           10000 of warm-up in which the packing settles, 3 repetitions) and prints JSON:
           particle_steps_per_second (median), the best, every repetition, the stage breakdown,
           the machine's cores; --save DIR (discs) also writes the settled packing and a case
           that times it (DIR/packing.csv, DIR/packing.case), which bench/vs_peers exports

exit status: 0 done, 1 failed (the message says where), 2 bad usage, 3 stopped by a signal
)";

struct RunOptions {
  std::string case_path, out_dir;
  unsigned threads = 0;
  Variables vars;
  bool check = false, quiet = false, resume = false;
  long long checkpoint_every = -1;  // -1: as the case says
  bool adaptive = true;  // --share-passes auto
};

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "polydem: " << message << "\n(see 'polydem --help')\n";
  std::exit(2);
}

RunOptions parse_run(int argc, char** argv) {
  RunOptions o;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* what) -> std::string {
      if (k + 1 >= argc) usage_error(a + " needs " + what);
      return argv[++k];
    };
    if (a == "--threads" || a == "-t") {
      const std::string v = value("a thread count");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (*end != '\0' || n < 1 || n > 1024) usage_error("--threads expects a whole number from 1 to 1024, got '" + v + "'");
      o.threads = static_cast<unsigned>(n);
    } else if (a == "--out" || a == "-o") {
      o.out_dir = value("a directory");
    } else if (a == "-var" || a == "--var" || a == "-v") {
      const std::string name = value("NAME VALUE");
      o.vars[name] = value("a VALUE after NAME");
    } else if (a == "--checkpoint-every") {
      const std::string v = value("a step count");
      char* end = nullptr;
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 0) usage_error("--checkpoint-every expects a whole number of steps (0: never), got '" + v + "'");
      o.checkpoint_every = n;
    } else if (a == "--share-passes") {
      const std::string v = value("auto or always");
      const std::optional<bool> adaptive = parse_share_passes(v);
      if (!adaptive) usage_error(std::string(share_passes_expected()) + ", got '" + v + "'");
      o.adaptive = *adaptive;
    } else if (a == "--resume") {
      o.resume = true;
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << kRunUsage;
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      usage_error("unknown option '" + a + "'");
    } else if (o.case_path.empty()) {
      o.case_path = a;
    } else {
      usage_error("more than one case file given ('" + o.case_path + "' and '" + a + "')");
    }
  }
  if (o.case_path.empty()) usage_error("'run' needs a case file");
  if (o.threads == 0) o.threads = std::max(1u, boost::thread::hardware_concurrency());
  if (o.out_dir.empty()) o.out_dir = default_out_dir(o.case_path);
  return o;
}

// The command line as one line of text, quoted where a shell would need it.
std::string command_line(int argc, char** argv) {
  std::string line;
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=,:+@") == std::string::npos;
    std::string quoted = "'";
    for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (k ? " " : "") + (plain ? a : quoted + "'");
  }
  return line;
}

// The command line that goes on from the last checkpoint: this one with --resume.
std::string resume_command(int argc, char** argv) {
  for (int k = 0; k < argc; ++k)
    if (argv[k] == std::string("--resume")) return command_line(argc, argv);
  return command_line(argc, argv) + " --resume";
}

std::string local_time_now() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  return text;
}

int run_command(int argc, char** argv) {
  const RunOptions o = parse_run(argc, argv);
  Registry registry;
  register_builtin_plugins(registry);
  CaseScript script;
  try {
    script = read_case_file(o.case_path, o.vars, registry);
  } catch (const CaseError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::vector<std::string> warnings = registry.take_warnings();
  warnings.insert(warnings.end(), script.warnings.begin(), script.warnings.end());
  for (const auto& w : warnings) std::cerr << "polydem: warning: " << w << "\n";
  if (script.not_runnable) {
    std::cerr << script.not_runnable->what() << "\n";
    return 1;
  }
  if (o.check) {
    std::cout << o.case_path << ": ok, " << script.commands.size() << " commands, " << script.total_steps()
              << " steps\n";
    return 0;
  }
  std::unique_ptr<CaseRun> run;
  try {
    run = std::make_unique<CaseRun>(registry, std::move(script),
                                    CaseRunOptions{o.threads, o.out_dir, o.resume, o.checkpoint_every, o.adaptive},
                                    [](const std::string& m) { std::cerr << "polydem: warning: " << m << "\n"; });
  } catch (const NoCheckpoint& e) {
    std::cerr << "polydem: " << e.what() << "; run without --resume to start from the beginning\n";
    return 1;
  } catch (const StateError& e) {
    // Nothing ran: the outputs of the run being resumed stay as they are.
    std::cerr << "polydem: cannot resume: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "polydem: " << e.what() << "\n";
    return 1;
  }
  Simulation& sim = run->sim();
  // From here on every message goes to log.polydem as well; `quiet` keeps notes off the screen.
  RunLog log(o.out_dir, o.resume);
  ProgressMonitor progress(o.quiet);
  auto note = [&](const std::string& m) {
    log.line(m);
    if (!o.quiet) std::cerr << m << "\n";
  };
  auto alarm = [&](const std::string& m) {  // warnings and errors: on the screen even when quiet
    progress.end();
    log.line(m);
    std::cerr << m << "\n";
  };
  log.line("polydem " + std::string(POLYDEM_VERSION_TEXT) + ", " + local_time_now() + ": " + command_line(argc, argv));
  for (const auto& w : warnings) log.line("polydem: warning: " + w);
  sim.warn = [&](const std::string& m) { alarm("polydem: warning: " + m); };
  sim.inform = [&](const std::string& m) { note("polydem: " + m); };
  sim.print = [&](const std::string& text) {  // the case's `print` lines: asked for, so shown even when quiet
    progress.end();
    log.line(text);
    std::cout << text << std::endl;
  };
  sim.world().log = [&](const std::string& line, bool screen) {
    log.line(line);
    if (screen) {
      progress.end();
      std::cout << line << std::endl;
    }
  };
  if (const std::size_t stale = run->stale_checkpoints_moved(); stale > 0)
    note("polydem: moved " + std::to_string(stale) + " checkpoint" + (stale > 1 ? "s" : "") + " of an earlier run from " +
         run->checkpoints().path() + "/ to " + run->stale_checkpoints_moved_to() + "/ (this run starts over)");
  note("polydem: " + o.case_path + ", " + std::to_string(run->script().total_steps()) + " steps on " +
       std::to_string(o.threads) + " thread" + (o.threads > 1 ? "s" : "") + ", output in " + o.out_dir + "/");
  if (sim.checkpoint_every > 0)
    note("polydem: a checkpoint every " + std::to_string(sim.checkpoint_every) + " steps in " + run->checkpoints().path() + "/");
  if (o.resume)
    note("polydem: resuming from " + run->resumed_from() + " (step " + std::to_string(run->resumed_from_step()) + ")");
  // The input as executed: every command with its variables substituted (LAMMPS echoes it).
  for (const auto& [name, value] : run->script().variables) log.line("variable " + name + " " + value);
  for (const Command& c : run->script().commands) log.line(std::to_string(c.where.line) + ": " + c.text);
  watch_stop_signals();
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  std::string error;
  try {
    run->run_script(&progress);
    run->finish_observers();
  } catch (const CaseError& e) {  // a command that failed as it ran: it names its line itself
    error = e.what();
    alarm(error);
    status = 1;
  } catch (const std::exception& e) {
    error = e.what();
    alarm("polydem: error: " + error);
    status = 1;
  }
  progress.end();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    run->write_results(wall, error);
  } catch (const std::exception& e) {
    alarm(std::string("polydem: error: ") + e.what());
    return 1;
  }
  if (sim.steps_run() > 0) {  // a run that never stepped has no stage times to show
    std::ostringstream table;
    print_stage_table(table, sim.timers(), o.threads, wall);
    print_sharing(table, sim.sharing());
    log.text(table.str());
    if (!o.quiet) std::cerr << table.str();
  }
  if (sim.interrupted()) {
    std::ostringstream m;
    m << "polydem: stopped by signal " << stop_signal() << " after step " << sim.world().step << " (t = "
      << sim.world().time << " s); all outputs in " << o.out_dir << "/ are complete for that step.";
    alarm(m.str());
    if (!run->last_checkpoint().empty())
      alarm("polydem: checkpoint " + run->last_checkpoint() + " written; to go on:\n  " + resume_command(argc, argv));
    return kExitInterrupted;
  }
  if (status == 0) {
    std::ostringstream m;
    m << "polydem: done: " << sim.world().bodies.mobile_count() << " particles, " << sim.steps_run() << " steps"
      << (o.resume ? " (" + std::to_string(sim.world().step - run->resumed_from_step()) +
                         " of them after resuming at step " + std::to_string(run->resumed_from_step()) + ")"
                   : std::string())
      << " in " << std::setprecision(3) << wall << " s; state hash " << hash_text(state_hash(sim.world().bodies));
    note(m.str());
  }
  return status;
}

int plugins_command(int argc, char** argv) {
  if (argc == 3 && (argv[2] == std::string("--help") || argv[2] == std::string("-h"))) {
    std::cout << kUsage;
    return 0;
  }
  Registry registry;
  register_builtin_plugins(registry);
  if (argc > 3) usage_error("'plugins' takes at most one KIND");
  if (argc == 3) {
    for (StageKind kind : kAllStageKinds)
      if (argv[2] == std::string(to_string(kind))) {
        print_plugins(std::cout, registry, &kind);
        return 0;
      }
    usage_error(std::string("unknown plugin kind '") + argv[2] +
                "'; kinds are broadphase, narrowphase, force, integrator, source, boundary, probe, output");
  }
  print_plugins(std::cout, registry, nullptr);
  return 0;
}

}  // namespace
}  // namespace polydem

int main(int argc, char** argv) {
  using namespace polydem;
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "polydem " POLYDEM_VERSION_TEXT "\n";
    return 0;
  }
  if (command == "run") return run_command(argc, argv);
  if (command == "plugins") return plugins_command(argc, argv);
  if (command == "bench") {
    try {
      return bench_command(argc, argv);
    } catch (const std::exception& e) {  // a packing that cannot be built, a run that blew up
      std::cerr << "polydem bench: " << e.what() << "\n";
      return 1;
    }
  }
  if (command == "export") return export_command(argc, argv);
  usage_error("unknown command '" + command + "'");
}
