#include "bench.hpp"

// A dense hexagonal packing of N particles in a box under gravity, the same stages as the heap
// cases (polygons: sweep_and_prune, closest_feature, overlap_area, gear 3; discs: hooke and
// velocity_verlet as the peer codes use). After a warm-up in which the packing settles into
// contact and is quenched to rest (0.5 s of simulated time by default: 67 rows of heptagons ring
// until about 0.35 s and then hold ~1.95 contacts per particle; see warm_up), the same S steps
// are timed `repeat` times in a row;
// `--save` keeps the warmed-up packing and `--from` times it again without the warm-up (a
// 64000-heptagon warm-up takes minutes: bench/HISTORY.md, "engine/app/bench.cpp: --save and
// --from"). The JSON gives every repetition,
// the median and the best, and the stage breakdown of the best. Case reading and packing are
// excluded from the timings; no output is written. Memory: the peak resident size over the
// whole run (warm-up included) less what the process held before the case was read, per particle.
#include <algorithm>
#include <boost/thread/thread.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "io/atomic_file.hpp"
#include "io/json_text.hpp"
#include "sim/run_report.hpp"
#include "core/energy.hpp"
#include "progress.hpp"
#include "share_passes_option.hpp"
#include "sched/thread_pool.hpp"
#include "sim/simulation.hpp"
#include "sim/stage_table.hpp"

namespace polydem {
namespace {

constexpr const char* kBenchUsage =
    "usage: polydem bench [--shape heptagon|disc|N-gon] [--particles N] [--threads T] [--steps S]"
    " [--warmup W] [--repeat R] [--save DIR | --from DIR] [--share-passes auto|always] [--sort N] [--quiet]\n";

[[noreturn]] void bench_usage(const std::string& message) {
  std::cerr << "polydem bench: " << message << "\n" << kBenchUsage;
  std::exit(2);
}

void bench_help() {
  std::cout << kBenchUsage
            << "Times S steps of a settled, dense packing of N particles in a box (no pouring) after W warm-up\n"
               "steps, R times, and prints JSON: particle_steps_per_second (median), the best, contacts, and\n"
               "seconds per stage; the best repetition's stage table goes to stderr. In the warm-up the rows\n"
               "fall into contact (half of it), are quenched to rest (two fifths: every body is stopped when\n"
               "the kinetic energy has passed a maximum) and run free (the rest).\n"
               "  --shape      heptagon (default), disc, or N-gon for 3 to 64 corners\n"
               "  --particles  N, default 4500            --threads  T, default: every core\n"
               "  --steps      S, default 1000            --warmup   W, default 0.5 s simulated (discs 10000\n"
               "                                          steps, polygons 25000), 1000 with --from\n"
               "  --repeat     R, default 3               --save DIR writes the warmed-up packing and a case\n"
               "                                          that times it (packing.csv, outlines.csv, packing.case)\n"
               "  --from DIR   starts from the packing --save wrote (shape and N come from DIR/bench.txt)\n"
               "  --share-passes auto (default): steps run on one thread while that has been faster than\n"
               "               sharing them; always: every step is shared (as in 'polydem run')\n"
               "  --sort N     puts the bodies in spatial order every N steps (the case command 'sort every N');\n"
               "               default 1000, as in 'polydem run'; 0: never\n"
               "  --quiet, -q  no progress on stderr (the warm-up's, and a line per repetition)\n";
}

long parse_count(const std::string& option, const std::string& value, long min, long max) {
  char* end = nullptr;
  const long n = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < min || n > max)
    bench_usage(option + " expects a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                ", got '" + value + "'");
  return n;
}

// The process's peak resident memory so far, bytes (Linux reports ru_maxrss in KiB).
double peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// The case text of the packing: a floor and two walls, hexagonal rows; square up to 4500
// particles, then as deep (67 rows) and wider. A deeper column settles slower: a square of 16000
// heptagons was still ringing after the 10000 warm-up steps (0.82 contacts per particle against
// 1.9), so at a fixed depth every N is timed in the same settled state. With `saved`, the packing
// comes from the files --save wrote in that directory instead.
std::string packing_case(const std::string& shape, long particles, int corners, const std::string& saved = "") {
  const double r = 0.005;
  constexpr long kMaxRows = 67;
  const long per_row = std::max({1L, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(particles)))),
                                 (particles + kMaxRows - 1) / kMaxRows});
  const double width = (static_cast<double>(per_row) + 0.5) * 2 * r;
  // fill_region skips a place where a particle would touch a wall, and its hexagonal pitch is
  // 2 r (1 + 1e-9), so that rounding never makes neighbours touch. So in this width every row
  // holds per_row - 1 (a full row loses its first place to the left wall, a row shifted by half
  // a pitch its last to the pitch's excess), and the bottom row on the floor stays empty. The
  // region is then rows + 2 rows high, with enough rows for N: 67 for 4500, 16000 and 64000.
  long rows = (particles + per_row - 1) / per_row;
  while ((rows + 1) * (per_row - 1) < particles) ++rows;
  const double height = (static_cast<double>(rows) + 2) * std::sqrt(3.0) * r + 2 * r;
  const bool disc = shape == "disc";
  std::ostringstream c;
  c << "timestep " << (disc ? "5e-5" : "2e-5") << "\ngravity 0 -9.81\n"
    << "boundary box xlo 0 xhi " << exact(width) << " ylo 0 yhi " << exact(height + 0.1) << "\n";
  if (!saved.empty()) {
    c << "source file path " << saved << "/packing.csv";
    if (!disc) c << " outlines " << saved << "/outlines.csv";
  } else {
    c << "source fill_region xlo 0 xhi " << exact(width) << " ylo 0 yhi " << exact(height) << " count " << particles
      << " pattern hexagonal radii " << (disc ? "0.0045,0.005" : "0.005") << " seed 1";
    if (!disc) c << " shape roundish corners " << corners;
  }
  c << "\nbroadphase sweep_and_prune skin " << exact(r / 10) << "\nnarrowphase closest_feature\n";
  // Discs: damping as gamma_n times the reduced mass (damping ratio about 0.24, restitution 0.5,
  // for two mean discs), the form every peer code has, so that a saved packing exports.
  if (disc) c << "force hooke kn 1e6 damping 1600 tangential_damping no friction 0.5\nintegrator velocity_verlet\n";
  else c << "force overlap_area modulus 1e7 damping 0.3 friction 0.5\nintegrator gear order 3\n";
  return c.str();
}

// The packing after its warm-up, as `source file` reads it (polygons with their outlines), and
// a case that times it: what bench/vs_peers exports to the other codes, so that every code
// starts from the same state.
void save_packing(const World& w, const std::string& dir, const std::string& case_text) {
  make_directories(dir);
  const ParticleStore& b = w.bodies;
  const std::vector<std::size_t> order = mobile_in_id_order(b);
  write_file_atomically(dir + "/packing.csv", [&](std::ostream& out) {
    out << "id,x,y,angle,vx,vy,omega,radius,corners,density\n";
    for (std::size_t i : order) {
      const Shape& s = w.shapes[b.shape[i]];
      out << b.id[i] << ',' << exact(b.position[i].x()) << ',' << exact(b.position[i].y()) << ',' << exact(b.angle[i])
          << ',' << exact(b.velocity[i].x()) << ',' << exact(b.velocity[i].y()) << ',' << exact(b.omega[i]) << ','
          << exact(b.radius[i]) << ',' << s.vertices.size() << ',' << exact(b.mass[i] / s.area) << '\n';
    }
  });
  write_file_atomically(dir + "/outlines.csv", [&](std::ostream& out) { write_outlines_csv(out, w, order); });
  write_file_atomically(dir + "/packing.case", [&](std::ostream& out) {
    out << "# polydem bench --save: the settled packing, timed from here (bench/vs_peers runs it everywhere)\n"
        << case_text;
  });
}

// Kinetic energy of the mobile bodies, translation and rotation (J per unit depth), as thermo
// reports it.
double kinetic_energy(const World& w) {
  const EnergyBudget e = body_energy(w);
  return e.kinetic + e.rotational;
}

// Stops every mobile body where it is. The accelerations stay: they are the forces' and the
// corrector keeps them; the higher Gear derivatives go with the motion they described.
void stop_bodies(ParticleStore& b) {
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    b.velocity[i] = Vec2::Zero();
    b.omega[i] = 0;
    for (std::size_t d = 1; d < b.position_derivatives[i].size(); ++d) {
      b.position_derivatives[i][d] = Vec2::Zero();
      b.angle_derivatives[i][d] = 0;
    }
  }
}

// The warm-up: the rows fall into contact (the first half), a quench takes the ringing out (the
// next two fifths), and the packing then runs free, so that what is timed is the engine's own
// dynamics. Without the quench a wide bed went on bouncing as a whole: after 0.5 s, 64 000
// heptagons moved at a median 4.5 cm/s (the bed's mean vy +4.8 cm/s) and 1000 at 0.04 cm/s, so
// that the sizes were timed in different states, the large ones spending the skin and the
// narrowphase's motion bound on a motion that brings no pair closer. The quench stops every body
// when the kinetic energy has passed a maximum (checked every 20 steps): for one mode of
// vibration that is where it passes its rest position, so stopping there leaves nothing of it.
void warm_up(Simulation& sim, long steps, RunMonitor* progress) {
  constexpr long kChunk = 20;
  const long fall = steps / 2, quench = steps * 2 / 5;
  sim.run(fall, steps, progress);
  double last = kinetic_energy(sim.world());
  for (long done = 0; done + kChunk <= quench; done += kChunk) {
    sim.run(kChunk, steps, progress);
    const double now = kinetic_energy(sim.world());
    if (now < last) {
      stop_bodies(sim.world().bodies);
      last = 0;
    } else {
      last = now;
    }
  }
  const long rest = steps - fall - quench / kChunk * kChunk;
  sim.run(rest, steps, progress);
}

}  // namespace

int bench_command(int argc, char** argv) {
  std::string shape = "heptagon";
  long particles = 4500, steps = 1000, warmup = -1, repeat = 3;  // warmup -1: the default below
  std::string save;  // where to write the warmed-up packing and the case that times it
  std::string from;  // a packing --save wrote, timed again
  unsigned threads = std::max(1u, boost::thread::hardware_concurrency());
  bool adaptive = true;  // --share-passes auto
  bool quiet = false;  // --quiet: no progress on stderr
  std::string sort_line;  // --sort N: "sort every N\n"; none: the engine's default
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--help" || a == "-h") {
      bench_help();
      return 0;
    }
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) bench_usage(a + " needs a value");
      return argv[++k];
    };
    if (a == "--shape") shape = value();
    else if (a == "--particles") particles = parse_count(a, value(), 2, 10000000);
    else if (a == "--threads") threads = static_cast<unsigned>(parse_count(a, value(), 1, 1024));
    else if (a == "--steps") steps = parse_count(a, value(), 1, 100000000);
    else if (a == "--warmup") warmup = parse_count(a, value(), 0, 100000000);
    else if (a == "--repeat") repeat = parse_count(a, value(), 1, 1000);
    else if (a == "--save") save = value();
    else if (a == "--from") from = value();
    else if (a == "--quiet" || a == "-q") quiet = true;
    else if (a == "--sort") sort_line = "sort every " + std::to_string(parse_count(a, value(), 0, 100000000)) + "\n";
    else if (a == "--share-passes") {
      const std::string v = value();
      const std::optional<bool> word = parse_share_passes(v);
      if (!word) bench_usage(std::string(share_passes_expected()) + ", got '" + v + "'");
      adaptive = *word;
    }
    else bench_usage("unknown option '" + a + "'");
  }
  if (!from.empty()) {
    // The packing's own shape and count, so that the box around it is the one it settled in.
    std::ifstream in(from + "/bench.txt");
    std::string key_shape, key_particles;
    if (!(in >> key_shape >> shape >> key_particles >> particles) || key_shape != "shape" ||
        key_particles != "particles")
      bench_usage("--from " + from + ": no packing there (" + from + "/bench.txt, written by --save, is missing or unreadable)");
    if (!save.empty()) bench_usage("--from and --save: the packing is saved already");
  }
  int corners = 7;
  if (shape != "disc" && shape != "heptagon") {
    const std::size_t dash = shape.find("-gon");
    if (dash == std::string::npos || dash + 4 != shape.size()) bench_usage("--shape is heptagon, disc or N-gon (e.g. 5-gon)");
    corners = static_cast<int>(parse_count("--shape", shape.substr(0, dash), 3, kMaxPolygonCorners));
  }

  // What the program holds before any particle exists (code, libraries, the registry), so that
  // the peak minus this is what the particles cost.
  const double baseline_bytes = peak_resident_bytes();
  Registry registry;
  register_builtin_plugins(registry);
  ThreadPoolTaskSystem tasks(threads);
  Simulation sim(registry, tasks);
  sim.adaptive_sharing = adaptive;
  CaseScript script = read_case_text(packing_case(shape, particles, corners, from) + sort_line, "bench", {}, registry);
  sim.execute(script, nullptr);
  // A loaded packing only needs its Gear derivatives back and the loading's transient gone.
  if (warmup < 0) warmup = !from.empty() ? 1000 : static_cast<long>(std::lround(0.5 / sim.world().dt));
  {
    // The warm-up takes minutes at 64 000 particles: its progress, as `polydem run` shows it
    // (the timed steps run without a monitor).
    ProgressMonitor progress(quiet, "bench warm-up");
    if (!from.empty()) sim.run(warmup, warmup, &progress);
    else warm_up(sim, warmup, &progress);
    progress.end();
  }
  if (!save.empty()) {
    save_packing(sim.world(), save, packing_case(shape, particles, corners, save) + sort_line + "run " + std::to_string(steps) + "\n");
    write_file_atomically(save + "/bench.txt", [&](std::ostream& out) {
      out << "shape " << shape << "\nparticles " << particles << '\n';
    });
  }

  struct Timing {
    double wall;
    StageTimers stages;
  };
  std::vector<Timing> timings;
  for (long r = 0; r < repeat; ++r) {
    const StageTimers before = sim.timers();
    const auto start = std::chrono::steady_clock::now();
    sim.run(steps, steps, nullptr);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    StageTimers spent;
    for (std::size_t k = 0; k < kStageParts; ++k) {
      const ParallelAccount& now = sim.timers().parallel(k);
      const ParallelAccount& then = before.parallel(k);
      spent.add(k, sim.timers().seconds(k) - before.seconds(k),
                {now.wall - then.wall, now.work - then.work, now.critical - then.critical, now.calls - then.calls});
    }
    timings.push_back({wall, spent});
    if (!quiet) {
      // Formatted apart, so that std::cerr's precision stays what the stage table below expects.
      std::ostringstream line;
      line << "polydem bench: repetition " << r + 1 << " of " << repeat << ": " << std::setprecision(4) << wall
           << " s, " << std::setprecision(3) << sim.world().bodies.mobile_count() * static_cast<double>(steps) / wall / 1e6
           << " M particle-steps/s\n";
      std::cerr << line.str() << std::flush;
    }
  }
  std::vector<double> walls;
  for (const Timing& t : timings) walls.push_back(t.wall);
  std::sort(walls.begin(), walls.end());
  const double median = walls[walls.size() / 2];
  const auto best = std::min_element(timings.begin(), timings.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
  std::size_t contacts = 0;
  for (const Contact& c : sim.world().contacts.records()) contacts += c.touching;
  const double n = static_cast<double>(sim.world().bodies.mobile_count());

  const double peak_bytes = peak_resident_bytes();

  std::ostringstream out;
  out << "{\n  \"shape\": " << json_string(shape) << ",\n  \"particles\": " << sim.world().bodies.mobile_count()
      << ",\n  \"threads\": " << threads << ",\n  \"share_passes\": " << json_string(adaptive ? "auto" : "always")
      << ",\n  \"steps_alone\": " << sim.sharing().alone_steps()  // warm-up and timed steps together
      << ",\n  \"steps\": " << steps << ",\n  \"warmup\": " << warmup
      << ",\n  \"steps_in_one_pass\": " << sim.one_pass_steps()  // warm-up and timed steps together
      << ",\n  \"blocks_set_aside\": " << sim.ordered_pass().deferred_blocks()
      << ",\n  \"set_aside_waited\": " << sim.ordered_pass().waits()
      << ",\n  \"sorts\": " << sim.sorts()  // warm-up and timed steps together
      << ",\n  \"from\": " << json_string(from)
      << ",\n  \"repeat\": " << repeat << ",\n  \"contacts\": " << contacts
      << ",\n  \"contacts_per_particle\": " << exact(static_cast<double>(contacts) / n)
      << ",\n  \"candidate_pairs\": " << sim.world().contacts.size()
      << ",\n  \"particle_steps_per_second\": " << exact(n * steps / median)
      << ",\n  \"best_particle_steps_per_second\": " << exact(n * steps / best->wall)
      << ",\n  \"wall_seconds\": [";
  for (std::size_t k = 0; k < timings.size(); ++k) out << (k ? ", " : "") << exact(timings[k].wall);
  out << "],\n  \"median_wall_seconds\": " << exact(median) << ",\n  \"best_wall_seconds\": " << exact(best->wall)
      << ",\n  \"peak_resident_bytes\": " << exact(peak_bytes)
      << ",\n  \"baseline_resident_bytes\": " << exact(baseline_bytes)
      << ",\n  \"peak_bytes_per_particle\": " << exact((peak_bytes - baseline_bytes) / n)
      << ",\n  \"stage_seconds\": {";
  for (std::size_t k = 0; k < kStageParts; ++k)
    out << (k ? ", " : "") << json_string(kStagePartNames[k]) << ": " << exact(best->stages.seconds(k));
  out << "},\n  \"simd\": \"" POLYDEM_SIMD_NAME "\",\n  \"cores\": " << boost::thread::hardware_concurrency()
      << ",\n  \"cpu\": " << json_string(cpu_model()) << "\n}\n";
  std::cout << out.str();
  // The best repetition's stage table on stderr, as `polydem run` prints it: where the time
  // went, and what the wake-ups and waits of the parallel passes cost.
  std::cerr << "polydem bench: stage table of the best of " << repeat << " repetitions\n";
  print_stage_table(std::cerr, best->stages, threads, best->wall);
  print_sharing(std::cerr, sim.sharing());
  return 0;
}

}  // namespace polydem
