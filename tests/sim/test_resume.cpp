// A run that is checkpointed, cut off and resumed must end exactly where the same run never
// stopped ends: the reference is that uninterrupted run, and the comparison is the state hash,
// the bytes of final.csv and the bytes of every file either run leaves (CSV series, probes,
// VTK frames and .pvd series). The cut is an exception from the monitor, which abandons the
// run mid-way as a kill would (only the flushed rows and finished files stay).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/state_stream.hpp"
#include "sim/checkpoint_directory.hpp"
#include "sim/run_report.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

// The paper's pipeline: heptagons poured onto a floor that is already partly covered, while
// particles roll off its ends into a drain; every stateful plugin of that pipeline is in it.
const char* const kHeptagonPour = R"(
timestep 2e-5
gravity 0 -9.81
boundary box xlo -0.05 xhi 0.05 ylo 0 yhi 0.1 thickness 0.01 side_walls no
boundary drain below -0.02
source fill_region xlo -0.045 xhi 0.045 ylo 0.001 yhi 0.06 count 30 shape roundish corners 7 radii 0.004,0.006 fractions 0.5,0.5 seed 5
source point_source x 0 y 0.09 spread 0.01 rate 600 count 60 vy -0.3 shape roundish corners 7 radii 0.004,0.006 fractions 0.5,0.5 density 2500 seed 3
broadphase  sweep_and_prune
narrowphase closest_feature
force       overlap_area modulus 1e7 damping 0.3 friction 0.5
integrator  gear order 3
output thermo every 500
output vtk every 2000
probe  base_pressure every 100 window 20
probe  stress_field every 100 window 20
probe  wall_force every 500
run 6000
run 6000 until settled tolerance 1e-6 hold 0.02
)";

// Discs: a packing that settles under the settle rule while rain still falls onto it.
const char* const kDiscs = R"(
timestep 5e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.1 ylo 0 yhi 0.3
source fill_region xlo 0.002 xhi 0.098 ylo 0.002 yhi 0.12 count 100 radii 0.003,0.004 fractions 0.5,0.5 seed 4
source rain xlo 0.01 xhi 0.09 y 0.15 period 0.01 per_layer 3 count 12 radii 0.003 seed 9
broadphase  cell_list
force       hooke kn 1e5 restitution 0.3 friction 0.5
integrator  velocity_verlet
output thermo every 200
probe  wall_force every 200
run 1000
run 8000 until settled tolerance 1e-3 hold 0.02
)";

struct Cut {};  // thrown to abandon a run, as a kill would

class CutAt final : public RunMonitor {
 public:
  explicit CutAt(std::int64_t step) : step_(step) {}
  void step_done(const World& world, long long, long long) override {
    if (world.step == step_) throw Cut{};
  }

 private:
  std::int64_t step_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file under `dir` but the checkpoints, by relative path.
std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel.rfind("checkpoint", 0) != 0) files[rel] = slurp(e.path().string());
  }
  return files;
}

void finish(test::CaseRun& run) {
  run.sim->finish();
  write_final_csv(run.world().output_dir + "/final.csv", run.world().bodies);
}

struct Outcome {
  std::uint64_t hash;
  std::map<std::string, std::string> files;
  std::int64_t resumed_step = -1;
};

Outcome straight(const std::string& text, unsigned threads) {
  auto run = test::prepare_case(text, threads, test::temp_dir("straight"));
  run->sim->execute(run->script, nullptr);
  finish(*run);
  return {state_hash(run->world().bodies), files_of(run->world().output_dir)};
}

// Checkpoints every `every` steps, cut off at step `cut`, resumed by a new engine (another
// thread count) from the newest checkpoint in the same output directory.
Outcome cut_and_resumed(const std::string& text, long long every, std::int64_t cut, unsigned threads_before,
                        unsigned threads_after) {
  const std::string out = test::temp_dir("resumed");
  const CheckpointDirectory checkpoints(out);
  {
    auto run = test::prepare_case(text, threads_before, out);
    run->sim->checkpoint_every = every;
    run->sim->checkpoint = [&](const Simulation& s) { checkpoints.write(s, run->script); };
    CutAt monitor(cut);
    EXPECT_THROW(run->sim->execute(run->script, &monitor), Cut);
  }
  auto run = test::prepare_case(text, threads_after, out);
  run->sim->checkpoint_every = every;
  run->sim->checkpoint = [&](const Simulation& s) { checkpoints.write(s, run->script); };
  const LoadedCheckpoint loaded = load_newest_checkpoint(checkpoints, [](const std::string& m) { ADD_FAILURE() << m; });
  resume_from_checkpoint(*run->sim, run->script, loaded, nullptr);
  finish(*run);
  return {state_hash(run->world().bodies), files_of(out), loaded.step};
}

void expect_same(const Outcome& reference, const Outcome& resumed) {
  EXPECT_EQ(hash_text(resumed.hash), hash_text(reference.hash));
  ASSERT_TRUE(reference.files.count("final.csv"));
  EXPECT_TRUE(resumed.files.at("final.csv") == reference.files.at("final.csv")) << "final.csv differs";
  for (const auto& [name, bytes] : reference.files) {
    ASSERT_TRUE(resumed.files.count(name)) << name << " is missing after the resume";
    EXPECT_TRUE(resumed.files.at(name) == bytes) << name << " differs after the resume";
  }
  for (const auto& [name, bytes] : resumed.files) EXPECT_TRUE(reference.files.count(name)) << "extra file " << name;
}

TEST(Resume, HeptagonPourEndsBitIdenticalWhereverItIsCut) {
  const Outcome reference = straight(kHeptagonPour, 1);
  ASSERT_GT(reference.files.count("vtk/particles_000012000.vtp"), 0u);
  // Cut within the first run (resumed at 4500), just after its end (resumed at its last step,
  // 6000) and within the second (resumed at 9000); 2 threads before, 1 after and back.
  const struct {
    std::int64_t cut;
    unsigned before, after;
  } cuts[] = {{5200, 2, 1}, {6700, 1, 2}, {9800, 2, 2}};
  for (const auto& c : cuts) {
    SCOPED_TRACE("cut at step " + std::to_string(c.cut));
    const Outcome resumed = cut_and_resumed(kHeptagonPour, 1500, c.cut, c.before, c.after);
    EXPECT_EQ(resumed.resumed_step, c.cut / 1500 * 1500);
    expect_same(reference, resumed);
  }
}

TEST(Resume, DiscsSettlingUnderRainEndBitIdentical) {
  auto probe = test::run_case(kDiscs, 1, test::temp_dir("settle"));
  ASSERT_TRUE(probe->sim->settled_time()) << "the case must settle for the settle rule's progress to matter";
  const double settled = *probe->sim->settled_time();
  const Outcome reference = straight(kDiscs, 2);
  // Cut during the calm spell before settling (0.02 s = 400 steps): the checkpoint holds the
  // rule's calm_since, from before the checkpoint.
  const auto settle_step = static_cast<std::int64_t>(settled / 5e-5 + 0.5);
  const std::int64_t cut = settle_step - 50;
  const Outcome resumed = cut_and_resumed(kDiscs, 300, cut, 1, 2);
  EXPECT_GT(resumed.resumed_step, 1000);
  expect_same(reference, resumed);
}

TEST(Resume, RestoredStateSavesToTheSameBytes) {
  // Every piece of state (bodies, shapes, contacts, clock, loop counters, each stage) read back
  // must be written out again unchanged: a piece that does not round-trip shows as a difference.
  for (const char* text : {kHeptagonPour, kDiscs}) {
    auto run = test::prepare_case(text, 1, test::temp_dir("bytes"));
    std::string saved;
    run->sim->checkpoint_every = 3000;
    run->sim->checkpoint = [&](const Simulation& s) {
      if (s.world().step == 3000) saved = checkpoint_payload(s, run->script);
    };
    CutAt monitor(3100);
    EXPECT_THROW(run->sim->execute(run->script, &monitor), Cut);
    ASSERT_FALSE(saved.empty());
    auto again = test::prepare_case(text, 1, run->world().output_dir);
    StateReader in(saved, "saved");
    in.block("case");
    again->sim->restore(again->script, in);
    EXPECT_TRUE(checkpoint_payload(*again->sim, again->script) == saved);
    EXPECT_EQ(again->world().step, 3000);
  }
}

}  // namespace
}  // namespace polydem
