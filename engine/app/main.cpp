// polydem: the command-line program. `polydem --help` says what it does.
#include <boost/thread/thread.hpp>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>

#include "bench.hpp"
#include "export_command.hpp"
#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "io/atomic_file.hpp"
#include "io/run_report.hpp"
#include "plugin_listing.hpp"
#include "progress.hpp"
#include "sched/thread_pool.hpp"
#include "sim/stage_table.hpp"

namespace polydem {
namespace {

const char* const kUsage = R"(polydem - a discrete-element engine for 2D convex polygons and discs

usage:
  polydem run CASE [--threads N] [--out DIR] [-var NAME VALUE]... [--check] [--quiet]
  polydem plugins [KIND]
  polydem export --to json|lammps|liggghts|yade CASE DIR [-var NAME VALUE]... [--processes P]
  polydem bench [--shape heptagon|disc|N-gon] [--particles N] [--threads T] [--steps S]
                [--warmup W] [--repeat R] [--save DIR]
  polydem --help | --version

run        executes the case file CASE (LAMMPS style: one command per line, '#' comments,
           ${name} variables, 'run N' advances N steps)
  --threads N     worker threads (default: all cores); results are bit-identical for any N
  --out DIR       output directory (default: out/<case name>); created if missing
  -var NAME VALUE sets ${NAME}; wins over the case file's 'variable' lines (repeatable)
  --check         reads and checks the whole case, runs nothing
  --quiet         no progress bar or log lines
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

Every run writes into its output directory:
  final.csv      id,x,y,angle,vx,vy,omega per particle in id order, round-trip exact
  summary.json   particles, steps, threads, wall_seconds, particle_steps_per_second,
                 stage_seconds, state_hash, ...
and whatever the case's probes and outputs write.

exit status: 0 done, 1 the case or the run failed (the message says where), 2 bad usage,
3 stopped by SIGINT/SIGTERM (Ctrl-C) after a finished step, with every output written
)";

struct RunOptions {
  std::string case_path, out_dir;
  unsigned threads = 0;
  Variables vars;
  bool check = false, quiet = false;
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
    } else if (a == "-var" || a == "--var") {
      const std::string name = value("NAME VALUE");
      o.vars[name] = value("a VALUE after NAME");
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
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
  if (o.out_dir.empty()) {
    std::string stem = o.case_path.substr(o.case_path.find_last_of('/') + 1);
    if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".case") stem.resize(stem.size() - 5);
    o.out_dir = "out/" + stem;
  }
  return o;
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
  for (const auto& w : registry.take_warnings()) std::cerr << "polydem: warning: " << w << "\n";
  if (o.check) {
    std::cout << o.case_path << ": ok, " << script.commands.size() << " commands, " << script.total_steps()
              << " steps\n";
    return 0;
  }
  try {
    make_directories(o.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "polydem: " << e.what() << "\n";
    return 1;
  }
  ThreadPoolTaskSystem tasks(o.threads);
  Simulation sim(registry, tasks);
  sim.world().output_dir = o.out_dir;
  ProgressMonitor progress(o.quiet);
  if (!o.quiet)
    std::cerr << "polydem: " << o.case_path << ", " << script.total_steps() << " steps on " << o.threads
              << " thread" << (o.threads > 1 ? "s" : "") << ", output in " << o.out_dir << "/\n";
  watch_stop_signals();
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  try {
    sim.execute(script, &progress);
    sim.finish();
  } catch (const std::exception& e) {
    progress.end();
    std::cerr << "polydem: error: " << e.what() << "\n";
    status = 1;
  }
  progress.end();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    write_final_csv(o.out_dir + "/final.csv", sim.world().bodies);
    write_summary_json(o.out_dir + "/summary.json", sim, script, {o.case_path, o.threads, wall});
  } catch (const std::exception& e) {
    std::cerr << "polydem: error: " << e.what() << "\n";
    return 1;
  }
  if (!o.quiet) print_stage_table(std::cerr, sim.timers(), o.threads, wall);
  if (sim.interrupted()) {
    std::cerr << "polydem: stopped by signal " << stop_signal() << " after step " << sim.world().step << " (t = "
              << sim.world().time << " s); all outputs in " << o.out_dir
              << "/ are complete for that step. There are no checkpoints yet: running the case again starts over.\n";
    return kExitInterrupted;
  }
  if (status == 0 && !o.quiet)
    std::cerr << "polydem: done: " << sim.world().bodies.mobile_count() << " particles, " << sim.steps_run()
              << " steps in " << std::setprecision(3) << wall << " s; state hash "
              << hash_text(state_hash(sim.world().bodies)) << "\n";
  return status;
}

int plugins_command(int argc, char** argv) {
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
    std::cout << "polydem 0.1.0\n";
    return 0;
  }
  if (command == "run") return run_command(argc, argv);
  if (command == "plugins") return plugins_command(argc, argv);
  if (command == "bench") return bench_command(argc, argv);
  if (command == "export") return export_command(argc, argv);
  usage_error("unknown command '" + command + "'");
}
