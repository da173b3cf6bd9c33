// The polydem program as a user meets it: --help, plugins, a run's files, and bad input that
// must end with a message naming file, line and word and a non-zero exit, never a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/case_run.hpp"
#include "support/sample_cases.hpp"
#include "support/shell.hpp"

namespace polydem {
namespace {

using Result = test::ShellResult;
using test::shell;
using test::slurp;

Result polydem(const std::string& args) { return shell(std::string(POLYDEM_BINARY) + " " + args); }

std::string write_case(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/c.case";
  std::ofstream(path) << text;
  return path;
}

TEST(Cli, HelpAndVersion) {
  Result r = polydem("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("polydem run CASE"), std::string::npos);
  EXPECT_NE(r.output.find("polydem run --help"), std::string::npos);
  // Each command's own --help too, as a user tries it first: exit 0, even with other words
  // around it (a case that does not exist is not read).
  for (const char* args : {"run --help", "run no-such.case -h", "plugins --help", "bench --help", "export --help"}) {
    r = polydem(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.output.find("usage"), std::string::npos) << args;
  }
  // run's is its own: every option and output, not the list of commands.
  for (const char* args : {"run --help", "run no-such.case -h"}) {
    r = polydem(args);
    for (const char* option : {"--threads N, -t N", "--out DIR, -o DIR", "--quiet, -q", "-v NAME VALUE",
                               "--checkpoint-every N", "--resume", "--check", "--share-passes", "log.polydem"})
      EXPECT_NE(r.output.find(option), std::string::npos) << args << ": " << option;
    EXPECT_EQ(r.output.find("polydem bench"), std::string::npos) << args;
  }
  r = polydem("--version");
  EXPECT_EQ(r.status, 0);
  // It names the build's vector instructions (cmake -DPOLYDEM_SIMD), for bug reports and benchmarks.
  EXPECT_NE(r.output.find(std::string("vector instructions: ") + POLYDEM_SIMD_NAME), std::string::npos) << r.output;
  EXPECT_EQ(polydem("").status, 2);
  r = polydem("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(Cli, PluginsListsEveryKindWithParameters) {
  Result r = polydem("plugins");
  EXPECT_EQ(r.status, 0);
  for (const char* text : {"broadphase", "narrowphase", "force", "integrator", "source", "boundary", "probe",
                           "output", "brute_force", "hooke", "kn", "N/m^2", "default 1e5", "fill_region"})
    EXPECT_NE(r.output.find(text), std::string::npos) << text;
  r = polydem("plugins force");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output.find("brute_force"), std::string::npos);
  EXPECT_EQ(polydem("plugins nonsense").status, 2);
}

TEST(Cli, RunWritesSummaryAndFinalCsv) {
  const std::string dir = test::temp_dir("cli-run");
  const std::string c = write_case(dir, R"(timestep 1e-4
gravity 0 -9.81
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.3
source fill_region xlo 0 xhi 0.2 ylo 0 yhi 0.2 count ${n} radii 0.005 seed 2
output thermo every 50
run 200
)");
  Result r = polydem("run " + c + " --threads 2 --out " + dir + "/out -var n 30 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string summary = slurp(dir + "/out/summary.json");
  for (const char* key : {"\"particles\": 30", "\"steps\": 200", "\"threads\": 2", "\"wall_seconds\"",
                          "\"particle_steps_per_second\"", "\"stage_seconds\"", "\"state_hash\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  const std::string final_csv = slurp(dir + "/out/final.csv");
  EXPECT_EQ(std::count(final_csv.begin(), final_csv.end(), '\n'), 31);
  const std::string thermo = slurp(dir + "/out/thermo.csv");
  EXPECT_EQ(std::count(thermo.begin(), thermo.end(), '\n'), 1 + 5);  // header, steps 0..200 by 50
  // -v, LAMMPS's short form of -var.
  ASSERT_EQ(polydem("run " + c + " --out " + dir + "/short -v n 12 --quiet").status, 0);
  EXPECT_NE(slurp(dir + "/short/summary.json").find("\"particles\": 12"), std::string::npos);
}

// LAMMPS's habits: a log of the run in OUT/log.polydem, and thermo's rows on the terminal when
// the case asks (`screen yes`), in columns, under their names.
TEST(Cli, LogsTheRunAndPrintsThermoWhenAsked) {
  const std::string dir = test::temp_dir("cli-log");
  const std::string c = write_case(dir, R"(variable n 20
timestep 1e-4
gravity 0 -9.81
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.3
source fill_region xlo 0 xhi 0.2 ylo 0 yhi 0.2 count ${n} radii 0.005 seed 2
output thermo every 50 screen yes
print poured ${n} discs
run 200
)");
  Result r = polydem("run " + c + " --threads 1 --out " + dir + "/out -v n 12 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  // The screen: the header once, then steps 0, 50, ..., 200, each with its particle count.
  EXPECT_EQ(r.output.find("Step"), r.output.rfind("Step")) << r.output;
  EXPECT_NE(r.output.find("Particles"), std::string::npos) << r.output;
  for (const char* row : {"         0 ", "        50 ", "       200 "}) EXPECT_NE(r.output.find(row), std::string::npos) << row;
  EXPECT_EQ(r.output.find("done:"), std::string::npos) << "--quiet keeps the notes off the screen";
  EXPECT_NE(r.output.find("poured 12 discs"), std::string::npos) << "print is shown, quiet or not";
  const std::string log = slurp(dir + "/out/log.polydem");
  for (const std::string& line : {std::string(" run ") + c, std::string("-v n 12"), std::string("variable n 12"),
                                  std::string("5: source fill_region xlo 0 xhi 0.2 ylo 0 yhi 0.2 count 12"),
                                  std::string("8: run 200"), std::string("poured 12 discs"), std::string("TotEng"), std::string("       200 "),
                                  std::string("polydem: done: 12 particles, 200 steps"), std::string("Amdahl")})
    EXPECT_NE(log.find(line), std::string::npos) << line << "\n" << log;
  // Without `screen yes` the rows are in the log only.
  std::string text = slurp(c);
  text.erase(text.find(" screen yes"), 11);
  std::ofstream(c) << text;
  r = polydem("run " + c + " --threads 1 --out " + dir + "/quiet --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("Step"), std::string::npos) << r.output;
  EXPECT_NE(slurp(dir + "/quiet/log.polydem").find("TotEng"), std::string::npos);
}

TEST(Cli, CaseErrorsNameFileLineAndWordAndExitOne) {
  const std::string dir = test::temp_dir("cli-err");
  const std::string c = write_case(dir, "timestep 1e-4\n\nforce hook kn 1e5\nrun 10\n");
  Result r = polydem("run " + c + " --out " + dir + "/out");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(c + ":3:7: error: unknown force law 'hook'; available: hooke"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("^~~~"), std::string::npos) << r.output;
  r = polydem("run " + dir + "/missing.case");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no such case file"), std::string::npos);
}

// A run that blows up must not look finished: summary.json says "failed", the error and the
// step it failed in, and the blown-up particles are in failed_state.csv, not final.csv.
TEST(Cli, AFailedRunSaysSoInItsOutputs) {
  const std::string dir = test::temp_dir("cli-failed");
  const std::string ok = write_case(dir, "timestep 1e-4\ngravity 0 -9.81\nsource particle x 0 y 1 radius 0.005\nrun 10\n");
  ASSERT_EQ(polydem("run " + ok + " --out " + dir + "/out --quiet").status, 0);  // a finished run first
  EXPECT_NE(slurp(dir + "/out/summary.json").find("\"status\": \"finished\""), std::string::npos);
  const std::string bad = write_case(dir, test::kSinkingDisc + "run 2000\n");
  Result r = polydem("run " + bad + " --out " + dir + "/out");
  EXPECT_EQ(r.status, 1);
  const std::string summary = slurp(dir + "/out/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"error\": \"the run blew up: at step "), std::string::npos) << summary;
  const std::size_t at = r.output.find("blew up: at step ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string step = r.output.substr(at + 17, r.output.find(' ', at + 17) - at - 17);
  EXPECT_NE(summary.find("\"failed_at_step\": " + step + ","), std::string::npos) << "the message says step " << step;
  EXPECT_TRUE(slurp(dir + "/out/final.csv").empty()) << "final.csv of the finished run must go";
  EXPECT_NE(slurp(dir + "/out/failed_state.csv").find("id,x,y"), std::string::npos);
  EXPECT_EQ(r.output.find("error: error"), std::string::npos) << r.output;
}

// A command that fails as it runs (a source that cannot place its particle) names its line
// once, and a run that never stepped prints no stage table.
TEST(Cli, ACommandFailingBeforeTheFirstStepPrintsNoStageTable) {
  const std::string dir = test::temp_dir("cli-nostep");
  const std::string c = write_case(dir, R"(timestep 1e-4
boundary box xlo -1 xhi 1 ylo 0 yhi 1
source particle x 0 y 0.001 radius 0.01
run 10
)");
  Result r = polydem("run " + c + " --out " + dir + "/out");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(c + ":3:1: error: source 'particle'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("polydem: error: " + c), std::string::npos) << "error: twice\n" << r.output;
  EXPECT_EQ(r.output.find("Amdahl"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("stage        seconds"), std::string::npos) << r.output;
  EXPECT_NE(slurp(dir + "/out/summary.json").find("\"status\": \"failed\""), std::string::npos);
}

// One run at a time in an --out: a second is refused naming the first's pid and touches none of
// its files; a lock left by a killed run is no lock; an unwritable --out fails before a step.
// A grid sized from a parameter (a bin, a cell) that cannot fit in memory is refused at its line
// with the sizes and the remedy, as the sources refuse a count; before, each of these grew to
// gigabytes and ended in std::bad_alloc or the kernel's OOM killer.
TEST(Cli, GridsSizedFromAParameterAreRefusedAtTheirLine) {
  const std::string dir = test::temp_dir("cli-grids");
  const std::string head = R"(timestep 1e-5
gravity 0 -9.81
boundary box xlo -1 xhi 1 ylo 0 yhi 1
source fill_region xlo -0.5 xhi 0.5 ylo 0.01 yhi 0.3 count 40 radii 0.01 seed 1
)";
  const std::pair<std::string, std::string> cases[] = {
      {"probe base_pressure every 10 bin 1e-9", "raise 'bin'"},
      {"broadphase cell_list cell_size 1e-8", "raise 'cell_size'"},
      {"probe stress_field every 10 cell 1e-7", "raise 'cell'"},
      {"probe base_pressure every 10 floor -7", "no fixed body with id -7"},  // any stage's error, located
  };
  for (const auto& [line, remedy] : cases) {
    const std::string c = write_case(dir, head + line + "\nrun 20\n");
    Result r = polydem("run " + c + " --out " + dir + "/out --quiet");
    EXPECT_EQ(r.status, 1) << line << "\n" << r.output;
    EXPECT_NE(r.output.find("c.case:5:1: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(remedy), std::string::npos) << r.output;
    if (remedy.rfind("raise", 0) == 0) {
      EXPECT_NE(r.output.find("GiB; this machine has"), std::string::npos) << r.output;
    }
    EXPECT_NE(slurp(dir + "/out/summary.json").find("\"status\": \"failed\""), std::string::npos);
  }
}

// A disk that fills as a frame is written (here a file-size limit, with SIGXFSZ ignored so that
// the writes fail with EFBIG as on a full disk they fail with ENOSPC) ends the run with one
// message at the vtk line, and leaves no half-written file under any name. Before: about 20
// lines of VTK's own errors, a 4096-byte and a 0-byte .vtp under their final names, and .tmp files.
TEST(Cli, AFullDiskLeavesNoHalfWrittenVtkFrame) {
  const std::string dir = test::temp_dir("cli-full-disk");
  const std::string c = write_case(dir, R"(timestep 1e-4
boundary box xlo -1 xhi 1 ylo 0 yhi 1
source fill_region xlo -0.9 xhi 0.9 ylo 0.01 yhi 0.9 count 1500 radii 0.005 seed 1
output vtk every 10
run 20
)");
  const Result r = shell("trap '' XFSZ; ulimit -f 64; exec " + std::string(POLYDEM_BINARY) + " run " + c + " --out " +
                         dir + "/out --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("c.case:4:1: error: output vtk: cannot write"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("vtkXMLPolyDataWriter"), std::string::npos) << "VTK's own error output:\n" << r.output;
  std::error_code ec;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/out", ec)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    if (e.path().extension() == ".vtp") ADD_FAILURE() << "a frame under its final name: " << e.path();
  }
}

TEST(Cli, ASecondRunOnTheSameOutIsRefusedWithTheFirstsPid) {
  const std::string dir = test::temp_dir("cli-lock");
  const std::string c = write_case(dir, "timestep 1e-4\ngravity 0 -9.81\nsource particle x 0 y 1 radius 0.005\n"
                                        "checkpoint every 1000\nrun 100000000\n");
  // The first runs in the background until the lock file holds its pid, then the second tries.
  const std::string script = std::string(POLYDEM_BINARY) + " run " + c + " --out " + dir + "/out --quiet & pid=$!; " +
                             "for k in $(seq 100); do [ -s " + dir + "/out/.polydem.lock ] && break; sleep 0.05; done; " +
                             "sleep 0.3; timeout 20 " + POLYDEM_BINARY + " run " + c + " --out " + dir + "/out --quiet; echo second=$?; " +
                             "echo first=$pid; kill -TERM $pid; wait $pid";
  Result r = shell(script);
  EXPECT_NE(r.output.find("second=1"), std::string::npos) << r.output;
  const std::size_t at = r.output.find("first=");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string pid = r.output.substr(at + 6, r.output.find('\n', at) - at - 6);
  EXPECT_NE(r.output.find("another polydem run (pid " + pid + ") is writing in " + dir + "/out/"), std::string::npos)
      << r.output;
  // The first was stopped by SIGTERM and wrote its checkpoint: the second deleted none of them.
  EXPECT_NE(slurp(dir + "/out/summary.json").find("\"status\": \"stopped\""), std::string::npos);
  // Its lock is gone with it (the file stays): a new run takes the directory.
  const std::string quick = write_case(dir, "timestep 1e-4\nsource particle x 0 y 1 radius 0.005\nrun 10\n");
  EXPECT_EQ(polydem("run " + quick + " --out " + dir + "/out --quiet").status, 0);
}

TEST(Cli, AnUnwritableOutFailsBeforeTheFirstStep) {
  // /proc/self is a directory no one can create files in, root included (chmod would not stop root).
  const std::string dir = test::temp_dir("cli-unwritable");
  const std::string c = write_case(dir, "timestep 1e-4\nsource particle x 0 y 1 radius 0.005\nrun 1000000\n");
  Result r = polydem("run " + c + " --out /proc/self");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("cannot write in the output directory /proc/self/"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("final.csv"), std::string::npos) << "it ran to the end before failing:\n" << r.output;
}

// Polygons with a force law for discs only are refused by --check, at the source, naming the
// law and its line (before, --check said ok and the run failed at its first polygon pair).
TEST(Cli, CheckRefusesPolygonsWithADiscOnlyForceLaw) {
  const std::string dir = test::temp_dir("cli-polylaw");
  const std::string base = "timestep 1e-5\nboundary box xlo -1 xhi 1 ylo 0 yhi 1\n"
                           "source fill_region xlo 0 xhi 0.5 ylo 0 yhi 0.5 count 10 shape roundish radii 0.01\n";
  Result r = polydem("run " + write_case(dir, base + "run 100\n") + " --check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(":3:8: error: this source makes polygons, and force 'hooke' (the default"), std::string::npos)
      << r.output;
  r = polydem("run " + write_case(dir, base + "force hooke kn 1e6\nrun 100\n") + " --check");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("force 'hooke' (line 4)"), std::string::npos) << r.output;
  EXPECT_EQ(polydem("run " + write_case(dir, base + "force overlap_area\nrun 100\n") + " --check").status, 0);
  // The export of such a case stays possible: the peers run the polygons as discs.
  EXPECT_EQ(polydem("export --to json " + write_case(dir, base + "force hooke kn 1e6 damping 10\nrun 100\n") + " " +
                    dir + "/model").status, 0);
}

TEST(Cli, BadOptionsExitTwo) {
  EXPECT_EQ(polydem("run").status, 2);
  EXPECT_EQ(polydem("run a.case --threads zero").status, 2);
  EXPECT_EQ(polydem("run a.case --threads").status, 2);
  EXPECT_EQ(polydem("run a.case -var onlyname").status, 2);
  EXPECT_EQ(polydem("run a.case --bogus").status, 2);
  Result r = polydem("run a.case --share-passes sometimes");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--share-passes expects auto or always, got 'sometimes'"), std::string::npos) << r.output;
  EXPECT_EQ(polydem("bench --share-passes").status, 2);
}

TEST(Cli, StepsSharedOrAloneEndInTheSameState) {
  // --share-passes auto (the default) runs this small system's steps on one thread once that
  // proves faster; always shares every step. The same bits either way, and as on one thread.
  const std::string dir = test::temp_dir("cli-share");
  const std::string c = write_case(dir, R"(timestep 1e-4
gravity 0 -9.81
boundary box xlo 0 xhi 0.3 ylo 0 yhi 0.3
source fill_region xlo 0 xhi 0.3 ylo 0 yhi 0.2 count 600 radii 0.003,0.004 seed 5
run 1200
)");
  auto hash = [&](const std::string& options, const std::string& out) {
    Result r = polydem("run " + c + " --quiet " + options + " --out " + dir + "/" + out);
    EXPECT_EQ(r.status, 0) << r.output;
    return test::summary_state_hash(dir + "/" + out);
  };
  const std::string one = hash("--threads 1", "one");
  EXPECT_NE(one, "(no state_hash)");
  EXPECT_EQ(hash("--threads 2 --share-passes auto", "auto"), one);
  EXPECT_EQ(hash("--threads 2 --share-passes always", "always"), one);
  // The policy's first windows time both ways: some steps ran alone, and the summary says so.
  EXPECT_NE(slurp(dir + "/always/summary.json").find("\"steps_alone\": 0,"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/auto/summary.json").find("\"steps_alone\": 0,"), std::string::npos);
}

TEST(Cli, CheckReadsWithoutRunning) {
  const std::string dir = test::temp_dir("cli-check");
  const std::string c = write_case(dir, "timestep 1e-4\nrun 1000000000\n");
  Result r = polydem("run " + c + " --check --out " + dir + "/out");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1000000000 steps"), std::string::npos);
  EXPECT_FALSE(std::ifstream(dir + "/out/summary.json").good());
}

TEST(Cli, ATimeStepAboveTheStableEstimateWarns) {
  const std::string dir = test::temp_dir("cli-dt");
  const std::string c = write_case(dir, R"(timestep 1e-3
source fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.1 count 3 radii 0.01
force hooke kn 1e9
run 2
)");
  Result r = polydem("run " + c + " --out " + dir + "/out --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: timestep 0.001 s is above the force law's stable estimate"), std::string::npos) << r.output;
  // The estimate says which particles it is for: an error later in a pour, with more (and lighter)
  // particles present, gives another number, and says so the same way.
  EXPECT_NE(r.output.find(" s for the lightest of the 3 particles present (step 0)"), std::string::npos) << r.output;
}

TEST(Cli, SigintStopsAfterAStepWithEveryOutputWritten) {
  const std::string dir = test::temp_dir("cli-sigint");
  const std::string c = write_case(dir, R"(timestep 2e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.2 ylo 0 yhi 0.4
source fill_region xlo 0 xhi 0.2 ylo 0 yhi 0.3 count 200 shape roundish radii 0.005 seed 1
force overlap_area
output vtk every 500
output thermo every 500
probe base_pressure every 100
run 100000000
)");
  // Started in the background, interrupted after a second, as a user's Ctrl-C would.
  const std::string script = std::string(POLYDEM_BINARY) + " run " + c + " --out " + dir +
                             "/out --quiet & pid=$!; sleep 1.5; kill -INT $pid; wait $pid; echo exit=$?";
  Result r = shell(script);
  EXPECT_NE(r.output.find("exit=3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped by signal 2 after step"), std::string::npos) << r.output;
  const std::string summary = slurp(dir + "/out/summary.json");
  EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos) << summary;
  const std::string final_csv = slurp(dir + "/out/final.csv");
  EXPECT_EQ(std::count(final_csv.begin(), final_csv.end(), '\n'), 201);
  EXPECT_FALSE(slurp(dir + "/out/base_pressure.csv").empty()) << "probes finished too";
  EXPECT_NE(slurp(dir + "/out/particles.pvd").find("</VTKFile>"), std::string::npos);
}

TEST(Cli, BenchPrintsItsJson) {
  // Benchmarks measure; this only checks that the command works and says what it measured.
  Result r = polydem("bench --shape 5-gon --particles 200 --steps 20 --warmup 50 --repeat 2 --threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* key : {"\"shape\": \"5-gon\"", "\"particles\": 200", "\"threads\": 2", "\"steps\": 20",
                          "\"particle_steps_per_second\"", "\"contacts\"", "\"stage_seconds\"", "\"cores\"",
                          "\"peak_bytes_per_particle\"", "\"candidate_pairs\"", "\"share_passes\": \"auto\""})
    EXPECT_NE(r.output.find(key), std::string::npos) << key << "\n" << r.output;
  // Progress on stderr: the warm-up's last line (off a terminal, one every few seconds and the
  // last), and a line per repetition; none of it with --quiet, the stage table still.
  for (const char* line : {"polydem: bench warm-up: step 50/50 (100%)", "polydem bench: repetition 1 of 2: ",
                           "polydem bench: repetition 2 of 2: "})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  Result quiet = polydem("bench --particles 50 --steps 5 --warmup 20 --repeat 1 --threads 1 --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("warm-up: step"), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find("repetition 1 of 1:"), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("stage table"), std::string::npos) << quiet.output;
  EXPECT_EQ(polydem("bench --shape cube").status, 2);
  EXPECT_EQ(polydem("bench --particles 1").status, 2);
  // Every N gets a box that holds it: 4, 100 and 121 once did not (fill_region placed one short).
  for (const char* n : {"2", "4", "100", "121"}) {
    Result small = polydem(std::string("bench --particles ") + n + " --steps 1 --warmup 0 --repeat 1 --threads 1");
    EXPECT_EQ(small.status, 0) << n << ": " << small.output;
  }
}

TEST(Cli, BenchSavesAPolygonPackingThatRunsAgain) {
  // What bench/vs_peers --shape heptagon relies on: the warmed-up heptagons, outlines and all,
  // written as a case that polydem runs (and exports) again.
  const std::string dir = test::temp_dir("cli_bench_save");
  Result r = polydem("bench --shape heptagon --particles 150 --steps 5 --warmup 30 --repeat 1 --save " + dir + "/p");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string outlines = slurp(dir + "/p/outlines.csv");
  EXPECT_EQ(std::count(outlines.begin(), outlines.end(), '\n'), 1 + 150 * 7);
  Result again = polydem("run " + dir + "/p/packing.case --quiet --out " + dir + "/out");
  ASSERT_EQ(again.status, 0) << again.output;
  const std::string final_csv = slurp(dir + "/out/final.csv");
  EXPECT_EQ(std::count(final_csv.begin(), final_csv.end(), '\n'), 151);
  // --from times the saved packing again, its shape and count taken from the save.
  Result timed = polydem("bench --from " + dir + "/p --steps 5 --warmup 5 --repeat 1");
  ASSERT_EQ(timed.status, 0) << timed.output;
  for (const char* key : {"\"shape\": \"heptagon\"", "\"particles\": 150", "\"warmup\": 5"})
    EXPECT_NE(timed.output.find(key), std::string::npos) << key << "\n" << timed.output;
  Result missing = polydem("bench --from " + dir + "/nothing");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("no packing there"), std::string::npos) << missing.output;
}

TEST(Cli, BenchWarmsUpToAPackingAtRest) {
  // What the benchmark times must be a settled packing at every size. 1000 heptagons after 0.2 s
  // of falling and ringing moved at a median 15 mm/s without the warm-up's quench and 0.7 mm/s
  // with it; at rest means well under the speed a grain gains falling its own size, sqrt(g d)
  // = 0.31 m/s: here a hundredth of that.
  const std::string dir = test::temp_dir("cli_bench_rest");
  Result r = polydem("bench --shape heptagon --particles 1000 --steps 5 --warmup 10000 --repeat 1 --save " + dir + "/p");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir + "/p/packing.csv");
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "id,x,y,angle,vx,vy,omega,radius,corners,density");
  std::vector<double> speeds;
  while (std::getline(in, line)) {
    double field[6];
    std::istringstream row(line);
    for (double& f : field) {
      std::string word;
      std::getline(row, word, ',');
      f = std::stod(word);
    }
    speeds.push_back(std::hypot(field[4], field[5]));
  }
  ASSERT_EQ(speeds.size(), 1000u);
  std::nth_element(speeds.begin(), speeds.begin() + 500, speeds.end());
  EXPECT_LT(speeds[500], 0.01 * std::sqrt(9.81 * 0.01));
}

}  // namespace
}  // namespace polydem
