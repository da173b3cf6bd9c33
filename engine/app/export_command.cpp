// `polydem export`: writes DIR/model.json (validation/MODEL.md) and, for a peer code, hands it
// to that code's translator (validation/translators/CODE.py), which writes the deck beside it.
// The translators are Python because the peers are driven from Python anyway (YADE is a Python
// program); the C++ side does what needs the engine: resolving the case, its random streams
// and its mass properties bit for bit.
#include "export_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "export/model_export.hpp"
#include "io/atomic_file.hpp"
#include "sched/task_system.hpp"

#ifndef POLYDEM_SOURCE_DIR
#define POLYDEM_SOURCE_DIR "."
#endif

namespace polydem {
namespace {

const char* const kExportUsage = R"(usage: polydem export --to FORMAT CASE DIR [-var NAME VALUE]... [--processes P]
                      [--sample-every K] [--polygons disc|body|clump [--spheres N]]

Resolves CASE without running it (every particle it will hold, its walls, contact law, time
step and gravity) and writes DIR/model.json (validation/MODEL.md). FORMAT json stops there;
lammps, liggghts and yade also write that code's deck into DIR and print the command that runs
it (mpirun -np P for LAMMPS and LIGGGHTS, P threads for YADE). A case exports when its force
law is 'hooke ... damping GAMMA_N', its walls are 'box' (and 'drain'), and its sources are
fill_region, particle or point_source.
  --polygons disc   polygons become discs of equal area (default; every code)
  --polygons body   LAMMPS: body/rounded/polygon, LAMMPS's own polygons (another contact law)
  --polygons clump  LAMMPS, YADE and LIGGGHTS: each polygon a rigid clump of --spheres N discs (default 12)
                    inside its outline, with its exact mass, centroid and inertia
  --processes P     MPI ranks or threads the deck is written for (default 1)
  --sample-every K  every code writes every particle's state every K steps (default: end only)
  -var NAME VALUE   as for 'run' (or -v NAME VALUE)
The translators are found in $POLYDEM_VALIDATION_DIR or the source tree's validation/.
)";

[[noreturn]] void export_usage(const std::string& message) {
  std::cerr << "polydem export: " << message << "\n" << kExportUsage;
  std::exit(2);
}

long long whole_number(const std::string& option, const std::string& text, long long lo) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo) export_usage(option + " expects a whole number >= " + std::to_string(lo) + ", got '" + text + "'");
  return v;
}

// Runs argv, waiting; returns its exit status (127 if it could not start).
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    execvp(argv[0], argv.data());
    std::perror(("polydem export: cannot start " + args[0]).c_str());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

int export_command(int argc, char** argv) {
  std::string format, case_path, dir;
  Variables vars;
  ExportOptions options;
  long long processes = 1, spheres = 12;
  std::string polygons = "disc";
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* what) -> std::string {
      if (k + 1 >= argc) export_usage(a + " needs " + what);
      return argv[++k];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kExportUsage;
      return 0;
    } else if (a == "--to") {
      format = value("a format");
    } else if (a == "--processes" || a == "-np") {
      processes = whole_number(a, value("a count"), 1);
    } else if (a == "--polygons") {
      polygons = value("disc, body or clump");
      if (polygons != "disc" && polygons != "body" && polygons != "clump")
        export_usage("--polygons expects disc, body or clump, got '" + polygons + "'");
    } else if (a == "--spheres") {
      spheres = whole_number(a, value("a count"), 2);
    } else if (a == "--sample-every") {
      options.sample_every = whole_number(a, value("a step count"), 0);
    } else if (a == "-var" || a == "--var" || a == "-v") {
      const std::string name = value("NAME VALUE");
      vars[name] = value("a VALUE after NAME");
    } else if (!a.empty() && a[0] == '-') {
      export_usage("unknown option '" + a + "'");
    } else if (case_path.empty()) {
      case_path = a;
    } else if (dir.empty()) {
      dir = a;
    } else {
      export_usage("unexpected '" + a + "' after CASE and DIR");
    }
  }
  if (format.empty()) export_usage("--to FORMAT is required");
  if (format != "json" && format != "lammps" && format != "liggghts" && format != "yade")
    export_usage("unknown format '" + format + "'; formats are json, lammps, liggghts, yade");
  if (case_path.empty() || dir.empty()) export_usage("needs CASE and DIR");
  if (polygons == "body" && format != "lammps") export_usage("--polygons body is LAMMPS's (--to lammps)");
  if (polygons == "clump" && format != "lammps" && format != "yade" && format != "liggghts")
    export_usage("--polygons clump is written for LAMMPS, YADE and LIGGGHTS (--to lammps, yade or liggghts)");

  Registry registry;
  register_builtin_plugins(registry);
  const std::string model_path = dir + "/model.json";
  try {
    CaseScript script = read_case_file(case_path, vars, registry);
    for (const auto& w : script.warnings) std::cerr << "polydem export: warning: " << w << "\n";
    make_directories(dir);
    SerialTaskSystem tasks;
    Simulation sim(registry, tasks);
    sim.inform = sim.warn = [](const std::string& m) { std::cerr << "polydem export: note: " << m << "\n"; };
    std::size_t count = 0;
    write_file_atomically(model_path, [&](std::ostream& out) { count = export_model(script, sim, options, out); });
    std::cerr << "polydem export: " << model_path << ": " << count << " particles, " << script.total_steps()
              << " steps\n";
  } catch (const std::exception& e) {
    std::cerr << "polydem export: error: " << e.what() << "\n";
    return 1;
  }
  if (format == "json") return 0;
  const char* env = std::getenv("POLYDEM_VALIDATION_DIR");
  const std::string validation = env && *env ? env : std::string(POLYDEM_SOURCE_DIR) + "/validation";
  const std::string python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  const int status = run_program({python, validation + "/translate.py", "--to", format, "--processes",
                                  std::to_string(processes), "--polygons", polygons, "--spheres",
                                  std::to_string(spheres), model_path, dir});
  if (status != 0) {
    std::cerr << "polydem export: the " << format << " translator (" << validation << "/translate.py) failed with status "
              << status << "\n";
    return 1;
  }
  return 0;
}

}  // namespace polydem
