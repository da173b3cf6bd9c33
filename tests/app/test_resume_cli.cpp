// polydem run --checkpoint-every / --resume as a user meets them: a run killed with SIGKILL at
// a random moment and resumed ends exactly as the same run never interrupted (the reference:
// state_hash in summary.json, the bytes of final.csv and thermo.csv); a damaged newest
// checkpoint is named and the one before is used; a changed case and a missing checkpoint are
// refused with a message and a non-zero exit; SIGTERM leaves a checkpoint and the command that
// resumes from it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "support/case_run.hpp"
#include "support/shell.hpp"

namespace polydem {
namespace {

// Heptagons poured onto a partly covered floor, particles draining off its ends: the paper's
// pipeline with every stateful plugin. `${steps}` sets the second run's length.
const char* const kCase = R"(variable steps 6000
timestep 2e-5
gravity 0 -9.81
boundary box xlo -0.05 xhi 0.05 ylo 0 yhi 0.1 thickness 0.01 side_walls no
boundary drain below -0.02
source fill_region xlo -0.045 xhi 0.045 ylo 0.001 yhi 0.06 count 30 shape roundish corners 7 radii 0.004,0.006 fractions 0.5,0.5 seed 5
source point_source x 0 y 0.09 spread 0.01 rate 600 count 90 vy -0.3 shape roundish corners 7 radii 0.004,0.006 fractions 0.5,0.5 density 2500 seed 3
broadphase  sweep_and_prune
narrowphase closest_feature
force       overlap_area modulus 1e7 damping 0.3 friction ${friction}
integrator  gear order 3
output thermo every 500
output vtk every 5000
probe  base_pressure every 100 window 20
probe  wall_force every 500
checkpoint every 1000
run 4000
run ${steps} until settled tolerance 1e-6 hold 0.02
)";

using Result = test::ShellResult;
using test::shell;
using test::slurp;

// A run's case file and output directory, in a fresh temporary directory.
struct RunDir {
  std::string dir, case_path, out;
  explicit RunDir(const std::string& tag) : dir(test::temp_dir(tag)), case_path(dir + "/c.case"), out(dir + "/out") {
    std::ofstream(case_path) << kCase;
  }
  Result polydem(const std::string& args) const {
    return shell(std::string(POLYDEM_BINARY) + " run " + case_path + " --out " + out + " --quiet -var friction 0.5 " + args);
  }
  std::string hash() const { return test::summary_state_hash(out); }
  std::vector<std::string> checkpoints() const {  // newest first
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(out + "/checkpoint", ec))
      if (e.path().extension() == ".ckpt") files.push_back(e.path().string());
    std::sort(files.rbegin(), files.rend());
    return files;
  }
};

void expect_same_run(const RunDir& reference, const RunDir& resumed) {
  EXPECT_EQ(resumed.hash(), reference.hash());
  EXPECT_TRUE(slurp(resumed.out + "/final.csv") == slurp(reference.out + "/final.csv")) << "final.csv differs";
  EXPECT_TRUE(slurp(resumed.out + "/thermo.csv") == slurp(reference.out + "/thermo.csv")) << "thermo.csv differs";
  EXPECT_TRUE(slurp(resumed.out + "/particles.pvd") == slurp(reference.out + "/particles.pvd")) << "particles.pvd differs";
}

// Starts polydem in the background (its output to `log`); returns its pid.
pid_t start(const RunDir& run, const std::string& extra, const std::string& log) {
  std::vector<std::string> args = {POLYDEM_BINARY, "run", run.case_path, "--out", run.out, "--quiet",
                                   "-var", "friction", "0.5"};
  std::istringstream words(extra);
  for (std::string w; words >> w;) args.push_back(w);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

bool wait_for_checkpoint(const RunDir& run, pid_t pid) {
  for (int k = 0; k < 12000; ++k) {
    if (!run.checkpoints().empty()) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// Starts the run with -var steps 40000, stops it with SIGTERM once it has a checkpoint, and
// says whether it stopped as a stopped run does (exit status 3); its output goes to `log`.
testing::AssertionResult stopped_by_sigterm_after_a_checkpoint(const RunDir& run, const std::string& log) {
  const pid_t pid = start(run, "-var steps 40000", log);
  if (!wait_for_checkpoint(run, pid)) return testing::AssertionFailure() << "no checkpoint:\n" << slurp(log);
  kill(pid, SIGTERM);
  int raw = 0;
  waitpid(pid, &raw, 0);
  if (!(WIFEXITED(raw) && WEXITSTATUS(raw) == 3)) return testing::AssertionFailure() << "not exit 3:\n" << slurp(log);
  return testing::AssertionSuccess();
}

TEST(ResumeCli, SigkillAtARandomMomentThenResumeEndsAsTheUninterruptedRun) {
  const RunDir reference("resume-reference");
  const auto begun = std::chrono::steady_clock::now();
  ASSERT_EQ(reference.polydem("-var steps 40000 --threads 1").status, 0);
  // The kill lands anywhere in the first two fifths of a run as long as the reference's: the
  // whole run takes well under a second here, and a fixed range of delays outlasted it.
  const auto run_ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - begun);
  const int latest_ms = static_cast<int>(std::min<std::int64_t>(400, run_ms.count() * 2 / 5));
  std::random_device entropy;
  for (const auto& [killed_threads, resumed_threads] : {std::pair{1, 2}, std::pair{2, 1}}) {
    const RunDir run("resume-killed");
    const int delay_ms = std::uniform_int_distribution<int>(0, latest_ms)(entropy);
    SCOPED_TRACE("killed on " + std::to_string(killed_threads) + " threads " + std::to_string(delay_ms) +
                 " ms after its first checkpoint, resumed on " + std::to_string(resumed_threads));
    const pid_t pid = start(run, "-var steps 40000 --threads " + std::to_string(killed_threads), run.dir + "/log");
    ASSERT_TRUE(wait_for_checkpoint(run, pid)) << slurp(run.dir + "/log");
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int raw = 0;
    waitpid(pid, &raw, 0);
    ASSERT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGKILL) << "the run ended before the kill";
    ASSERT_FALSE(std::filesystem::exists(run.out + "/summary.json"));
    const Result r = run.polydem("-var steps 40000 --resume --threads " + std::to_string(resumed_threads));
    ASSERT_EQ(r.status, 0) << r.output;
    expect_same_run(reference, run);
  }
}

TEST(ResumeCli, DamagedNewestCheckpointIsNamedAndThePreviousOneUsed) {
  const RunDir reference("resume-reference");
  ASSERT_EQ(reference.polydem("").status, 0);
  const RunDir run("resume-damaged");
  ASSERT_EQ(run.polydem("--checkpoint-every 1500").status, 0);  // the command line wins: 7500, 9000
  std::vector<std::string> files = run.checkpoints();
  ASSERT_EQ(files.size(), 2u) << "the newest two are kept";
  // The newest is the end of the run's (it settled after step 9000), the one before step 9000's.
  EXPECT_NE(files[1].find("step_000000009000.ckpt"), std::string::npos) << files[1];
  EXPECT_GT(files[0], files[1]);
  // One byte changed in the middle: the checksum catches it.
  {
    std::fstream f(files[0], std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(files[0]) / 2));
    f.put('\x5a');
  }
  Result r = run.polydem("--checkpoint-every 1500 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(files[0]), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("checksum"), std::string::npos) << r.output;
  expect_same_run(reference, run);
  // Cut short: the length in the header catches it.
  files = run.checkpoints();
  std::filesystem::resize_file(files[0], std::filesystem::file_size(files[0]) - 100);
  r = run.polydem("--checkpoint-every 1500 --resume");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  expect_same_run(reference, run);
}

TEST(ResumeCli, RefusesAChangedCaseAndLeavesTheOutputs) {
  const RunDir run("resume-changed");
  ASSERT_EQ(run.polydem("").status, 0);
  const std::string final_csv = slurp(run.out + "/final.csv");
  const Result r = run.polydem("-var friction 0.6 --resume");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("another version of the case"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("c.case:10"), std::string::npos) << "names the force line: " << r.output;
  EXPECT_TRUE(slurp(run.out + "/final.csv") == final_csv);
}

// A finished run goes on in a new case (LAMMPS's read_restart): the world of its end-of-run
// checkpoint, this case's stages, more steps. The reference is the first case with the extra
// `run` line appended: the same state, bit for bit (contact history and Gear's derivatives come
// with the world; the broadphase starts afresh, which changes no result). The case has no
// source still pouring: a source's schedule is a stage's state, which a new case does not take.
TEST(ResumeCli, AFinishedRunGoesOnInANewCaseFromItsCheckpoint) {
  const char* const settling = R"(timestep 2e-5
gravity 0 -9.81
boundary box xlo -0.05 xhi 0.05 ylo 0 yhi 0.1 thickness 0.01
source fill_region xlo -0.045 xhi 0.045 ylo 0.001 yhi 0.09 count 40 shape roundish corners 7 radii 0.004,0.006 fractions 0.5,0.5 seed 5
broadphase  sweep_and_prune
narrowphase closest_feature
force       overlap_area modulus 1e7 damping 0.3 friction ${friction}
integrator  gear order 3
run 3000
)";
  RunDir first("extend-first");
  std::ofstream(first.case_path) << settling;
  ASSERT_EQ(first.polydem("").status, 0);
  const std::vector<std::string> files = first.checkpoints();
  ASSERT_FALSE(files.empty());
  EXPECT_NE(files[0].find("step_000000003000.ckpt"), std::string::npos) << "the end of the run leaves one";
  RunDir reference("extend-reference");
  std::ofstream(reference.case_path) << settling << "run 2000\n";
  ASSERT_EQ(reference.polydem("").status, 0);
  RunDir next("extend-next");
  std::ofstream(next.case_path) << "read_checkpoint " << files[0] << R"(
broadphase  sweep_and_prune
narrowphase closest_feature
force       overlap_area modulus 1e7 damping 0.3 friction ${friction}
integrator  gear order 3
run 2000
)";
  const Result r = next.polydem("");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(next.hash(), reference.hash());
  EXPECT_NE(slurp(next.out + "/summary.json").find("\"particles\": 40"), std::string::npos);
  // A rerun into the first run's directory moves its checkpoints aside; none is deleted.
  const Result again = first.polydem("");
  ASSERT_EQ(again.status, 0) << again.output;
  for (const std::string& f : files) {
    const std::string moved = first.out + "/checkpoint.earlier.1" + f.substr(f.find_last_of('/'));
    EXPECT_TRUE(std::filesystem::exists(moved)) << moved;
  }
  // A checkpoint that is not one, and one read after the bodies are made, are the case's errors.
  std::ofstream(next.case_path) << "read_checkpoint " << next.case_path << "\nrun 1\n";
  Result bad = next.polydem("--check");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("read_checkpoint:"), std::string::npos) << bad.output;
  std::ofstream(next.case_path) << "boundary drain below 0\nread_checkpoint " << files[0] << "\nrun 1\n";
  bad = next.polydem("--check");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.output.find("before any source or boundary"), std::string::npos) << bad.output;
}

TEST(ResumeCli, WithoutACheckpointSaysSoAndFails) {
  const RunDir run("resume-none");
  const Result r = run.polydem("--resume");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no checkpoint in " + run.out + "/checkpoint"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(run.out + "/summary.json"));
}

TEST(ResumeCli, SigtermWritesACheckpointAndTheCommandThatResumes) {
  const RunDir reference("resume-reference");
  ASSERT_EQ(reference.polydem("-var steps 40000").status, 0);
  const RunDir run("resume-sigterm");
  const std::string log = run.dir + "/log";
  ASSERT_TRUE(stopped_by_sigterm_after_a_checkpoint(run, log));
  const std::string said = slurp(log);
  const std::size_t at = said.find("to go on:\n  ");
  ASSERT_NE(at, std::string::npos) << said;
  const std::string command = said.substr(at + 12, said.find('\n', at + 12) - at - 12);
  EXPECT_NE(command.find("--resume"), std::string::npos) << command;
  const Result r = shell(command);
  ASSERT_EQ(r.status, 0) << command << "\n" << r.output;
  expect_same_run(reference, run);
  // The resumed call's tally: the steps it ran, and its rate from them (not from every step).
  const std::string summary = slurp(run.out + "/summary.json");
  auto number = [&](const std::string& key) {
    const std::size_t k = summary.find("\"" + key + "\": ");
    EXPECT_NE(k, std::string::npos) << key << " in " << summary;
    return k == std::string::npos ? 0.0 : std::stod(summary.substr(k + key.size() + 4));
  };
  const double steps = number("steps"), resumed = number("resumed_from_step"), since = number("steps_since_resume");
  EXPECT_GT(resumed, 0);
  EXPECT_EQ(since, steps - resumed);
  EXPECT_NEAR(number("particle_steps_per_second"), number("particles") * since / number("wall_seconds"),
              1e-6 * number("particle_steps_per_second"));
  if (r.output.find("polydem: done: ") != std::string::npos) {
    EXPECT_NE(r.output.find(" of them after resuming at step "), std::string::npos) << r.output;
  }
}

TEST(ResumeCli, RefusesAResumeWhoseVtkFrameWasDeletedAndLeavesTheOutputs) {
  const RunDir run("resume-missing-frame");
  const std::string log = run.dir + "/log";
  ASSERT_TRUE(stopped_by_sigterm_after_a_checkpoint(run, log));
  const std::string series = slurp(run.out + "/particles.pvd");
  const std::size_t at = series.find("file=\"");
  ASSERT_NE(at, std::string::npos) << series;
  const std::string frame = series.substr(at + 6, series.find('"', at + 6) - at - 6);
  ASSERT_EQ(std::remove((run.out + "/" + frame).c_str()), 0) << frame;
  const std::string summary = slurp(run.out + "/summary.json");
  const Result r = run.polydem("-var steps 40000 --resume");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("the frame " + frame), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is missing"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(run.out + "/summary.json"), summary) << "a refused resume must leave the outputs as they were";
  EXPECT_EQ(slurp(run.out + "/particles.pvd"), series);
}

}  // namespace
}  // namespace polydem
