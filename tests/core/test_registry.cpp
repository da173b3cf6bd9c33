// The registry: the built-in table, lookups and their messages, name clashes, and loading plugin
// libraries (the example, its wrong-ABI twin, files that are not plugins). Ends with the example
// plugin driven through a case file, as a user would.
#include "core/registry.hpp"

#include <gtest/gtest.h>
#include <link.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "builtin_plugins.hpp"
#include "core/plugin_api.hpp"
#include "plugins/broadphase/brute_force/brute_force.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Registry builtins() {
  Registry r;
  register_builtin_plugins(r);
  return r;
}

// The message of the RegistryError `f` throws ("" and a failure when it throws none).
template <class F>
std::string registry_error(F f) {
  try {
    f();
  } catch (const RegistryError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RegistryError thrown";
  return "";
}

PluginInfo dummy(StageKind kind, const std::string& name) {
  return {kind, name, "test plugin", {}, [](const ParamSet&) { return std::make_unique<BruteForceBroadphase>(); }};
}

TEST(Registry, BuiltinsCoverEveryKind) {
  const Registry r = builtins();
  const std::pair<StageKind, const char*> expected[] = {
      {StageKind::Broadphase, "brute_force"}, {StageKind::Narrowphase, "exhaustive"},
      {StageKind::Force, "hooke"},            {StageKind::Integrator, "velocity_verlet"},
      {StageKind::Source, "fill_region"},     {StageKind::Boundary, "box"},
      {StageKind::Probe, "wall_force"},       {StageKind::Output, "thermo"},
  };
  for (const auto& [kind, name] : expected) {
    SCOPED_TRACE(name);
    const PluginInfo* p = r.find(kind, name);
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->kind, kind);
    EXPECT_EQ(p->name, name);
    EXPECT_EQ(p->origin, "built-in");
    EXPECT_FALSE(p->summary.empty());
    EXPECT_TRUE(static_cast<bool>(p->create));
    EXPECT_EQ(&r.get(kind, name), p);
    // A built-in must build from its defaults alone unless it has required keys.
    bool required = false;
    for (const ParamSpec& s : p->params) required = required || !s.default_value;
    if (!required) {
      EXPECT_NE(p->create(ParamSet::parse(p->params, {})), nullptr);
    }
  }
  for (StageKind kind : kAllStageKinds) EXPECT_FALSE(r.of_kind(kind).empty()) << to_string(kind);
}

TEST(Registry, FindIsByKindAndName) {
  const Registry r = builtins();
  EXPECT_EQ(r.find(StageKind::Force, "brute_force"), nullptr);  // a broadphase, not a force law
  EXPECT_EQ(r.find(StageKind::Force, "Hooke"), nullptr);        // names are case-sensitive
  EXPECT_EQ(r.find(StageKind::Force, ""), nullptr);
}

TEST(Registry, GetUnknownListsAvailableNames) {
  // Own plugins only, so that the list does not change whenever a built-in is added.
  Registry r;
  r.add(dummy(StageKind::Force, "hooke"));
  r.add(dummy(StageKind::Force, "second_law"));
  const std::string what = registry_error([&] { r.get(StageKind::Force, "hook"); });
  EXPECT_TRUE(contains(what, "unknown force law 'hook'")) << what;
  EXPECT_TRUE(contains(what, "available: hooke, second_law")) << what;
}

TEST(Registry, NamesOfKind) {
  Registry empty;
  EXPECT_EQ(empty.names_of_kind(StageKind::Probe), "(none)");
  const std::string what = registry_error([&] { empty.get(StageKind::Probe, "x"); });
  EXPECT_TRUE(contains(what, "(none)")) << what;
  Registry two;
  two.add(dummy(StageKind::Output, "thermo"));
  two.add(dummy(StageKind::Output, "vtk"));
  EXPECT_EQ(two.names_of_kind(StageKind::Output), "thermo, vtk");  // in registration order
}

TEST(Registry, DuplicateBuiltinNameIsAnError) {
  Registry r = builtins();
  const std::size_t before = r.of_kind(StageKind::Force).size();
  const std::string what = registry_error([&] { r.add(dummy(StageKind::Force, "hooke")); });
  EXPECT_TRUE(contains(what, "hooke")) << what;
  EXPECT_EQ(r.of_kind(StageKind::Force).size(), before);
  // The same name in another kind is a different plugin.
  EXPECT_NO_THROW(r.add(dummy(StageKind::Probe, "hooke")));
}

TEST(Registry, NeedsNameAndFactory) {
  Registry r;
  EXPECT_THROW(r.add(dummy(StageKind::Force, "")), RegistryError);
  PluginInfo no_factory = dummy(StageKind::Force, "f");
  no_factory.create = nullptr;
  EXPECT_THROW(r.add(no_factory), RegistryError);
  EXPECT_TRUE(r.of_kind(StageKind::Force).empty());
}

// Registry::add keeps the caller's origin when no library is loading, which is enough to
// exercise the override path without a second plugin library.
TEST(Registry, NonBuiltinOverridesBuiltinWithWarning) {
  Registry r = builtins();
  const std::size_t outputs = r.of_kind(StageKind::Output).size();
  PluginInfo replacement = dummy(StageKind::Output, "thermo");
  replacement.origin = "/opt/lib/libmy_thermo.so";
  replacement.summary = "replacement";
  EXPECT_TRUE(r.take_warnings().empty());
  r.add(replacement);
  const std::vector<std::string> warnings = r.take_warnings();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(contains(warnings[0], "thermo")) << warnings[0];
  EXPECT_TRUE(contains(warnings[0], "/opt/lib/libmy_thermo.so")) << warnings[0];
  EXPECT_TRUE(contains(warnings[0], "overrides the built-in")) << warnings[0];
  EXPECT_TRUE(r.take_warnings().empty());  // taken
  EXPECT_EQ(r.get(StageKind::Output, "thermo").summary, "replacement");
  EXPECT_EQ(r.of_kind(StageKind::Output).size(), outputs);  // replaced, not added
  // A second non-built-in of the same name is a clash, not another override.
  PluginInfo again = dummy(StageKind::Output, "thermo");
  again.origin = "/opt/lib/other.so";
  EXPECT_THROW(r.add(again), RegistryError);
}

TEST(Registry, StageCastRefusesTheWrongKind) {
  const PluginInfo liar = dummy(StageKind::Force, "liar");  // claims a force law, builds a broadphase
  EXPECT_THROW(stage_cast<ForceLaw>(liar.create(ParamSet()), liar), RegistryError);
  EXPECT_NE(stage_cast<Broadphase>(liar.create(ParamSet()), liar), nullptr);
}

TEST(Registry, LoadsTheExamplePlugin) {
  Registry r = builtins();
  r.load_library(POLYDEM_EXAMPLE_PLUGIN);
  const PluginInfo* p = r.find(StageKind::Output, "center_of_mass");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->origin, POLYDEM_EXAMPLE_PLUGIN);
  EXPECT_NE(p->create(ParamSet::parse(p->params, {"every", "5"})), nullptr);
  EXPECT_TRUE(r.take_warnings().empty());
  EXPECT_EQ(r.get(StageKind::Output, "thermo").origin, "built-in");  // untouched
  // Plugins added after the load are built-ins again (the loading origin is cleared).
  r.add(dummy(StageKind::Probe, "later"));
  EXPECT_EQ(r.get(StageKind::Probe, "later").origin, "built-in");
}

// The same file twice (a case that loads it in two places) registers its plugins once; the
// second load does nothing and says so (its caller turns that into a note).
TEST(Registry, LoadingTheSameLibraryTwiceIsANoOp) {
  Registry r;
  EXPECT_TRUE(r.load_library(POLYDEM_EXAMPLE_PLUGIN));
  EXPECT_FALSE(r.load_library(POLYDEM_EXAMPLE_PLUGIN));
  EXPECT_EQ(r.of_kind(StageKind::Output).size(), 1u);
  EXPECT_EQ(r.get(StageKind::Output, "center_of_mass").origin, POLYDEM_EXAMPLE_PLUGIN);
}

TEST(Registry, RefusesWrongAbi) {
  Registry r;
  const std::string what = registry_error([&] { r.load_library(POLYDEM_WRONG_ABI_PLUGIN); });
  EXPECT_TRUE(contains(what, "ABI")) << what;
  EXPECT_TRUE(contains(what, "9999")) << what;
  EXPECT_TRUE(contains(what, "this polydem has version " + std::to_string(kPluginAbiVersion))) << what;
  EXPECT_TRUE(contains(what, POLYDEM_WRONG_ABI_PLUGIN)) << what;
  EXPECT_EQ(r.find(StageKind::Output, "center_of_mass"), nullptr);  // nothing registered
}

// The fuzzer's guard: with loading refused, even a good library is not opened.
TEST(Registry, RefuseLoadingRefusesEvenAGoodLibrary) {
  Registry r;
  r.refuse_loading("no loading here");
  const std::string what = registry_error([&] { r.load_library(POLYDEM_EXAMPLE_PLUGIN); });
  EXPECT_EQ(what, "no loading here");
  EXPECT_EQ(r.find(StageKind::Output, "center_of_mass"), nullptr);
}

TEST(Registry, RefusesMissingFile) {
  Registry r;
  const std::string path = "/nonexistent/libnothing.so";
  const std::string what = registry_error([&] { r.load_library(path); });
  EXPECT_TRUE(contains(what, path)) << what;
  EXPECT_TRUE(contains(what, "does not exist")) << what;
}

TEST(Registry, RefusesTextFile) {
  const std::string path = test::temp_dir("registry") + "/not_a_library.so";
  std::ofstream(path) << "this is not an ELF file\n";
  Registry r;
  const std::string what = registry_error([&] { r.load_library(path); });
  EXPECT_TRUE(contains(what, "cannot load plugin library")) << what;
  EXPECT_TRUE(contains(what, path)) << what;
}

TEST(Registry, RefusesDirectory) {
  Registry r;
  EXPECT_THROW(r.load_library(test::temp_dir("registry-dir")), RegistryError);
}

// The path of a loaded shared object whose file name contains `part`, "" when none is loaded.
std::string loaded_object(const std::string& part) {
  struct Search {
    std::string part, found;
  } search{part, ""};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name && std::string(info->dlpi_name).find(s->part) != std::string::npos) {
          s->found = info->dlpi_name;
          return 1;
        }
        return 0;
      },
      &search);
  return search.found;
}

TEST(Registry, RefusesSharedLibraryWithoutEntryPoint) {
  // The engine library itself: a real shared object, but not a plugin.
  const std::string engine = loaded_object("libpolydem_engine");
  ASSERT_FALSE(engine.empty()) << "the engine library is not loaded as a shared object";
  Registry r;
  const std::string what = registry_error([&] { r.load_library(engine); });
  EXPECT_TRUE(contains(what, "is not a polydem plugin library")) << what;
  EXPECT_TRUE(contains(what, kPluginEntryPointName)) << what;
}

// The example plugin in a case: discs on a lattice, apart, falling freely; the centre of mass
// must follow y0 - g t^2 / 2 (velocity Verlet is exact for a constant force).
TEST(Registry, ExamplePluginInACaseRecordsFreeFall) {
  const std::string out = test::temp_dir("center-of-mass");
  const double dt = 1e-4, g = 9.81;
  const std::string text = std::string("plugin load ") + POLYDEM_EXAMPLE_PLUGIN + R"(
timestep 1e-4
gravity 0 -9.81
source fill_region xlo 0 xhi 0.2 ylo 0.5 yhi 0.6 count 6 radii 0.01 pattern lattice
output center_of_mass every 10
run 100
)";
  auto run = test::run_case(text, 1, out);
  run->sim->finish();
  ASSERT_EQ(run->world().bodies.mobile_count(), 6u);

  // The stage line carries the loaded plugin's info.
  const PluginInfo* info = nullptr;
  for (const Command& c : run->script.commands)
    if (c.type == CommandType::Stage && c.plugin->kind == StageKind::Output) info = c.plugin;
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->name, "center_of_mass");
  EXPECT_EQ(info->origin, POLYDEM_EXAMPLE_PLUGIN);

  std::ifstream csv(out + "/center_of_mass.csv");
  ASSERT_TRUE(csv) << "no center_of_mass.csv in " << out;
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "step,time,mass,x,y");
  std::vector<long long> steps;
  double y0 = 0, x0 = 0;
  const double mass = 6 * 2500 * M_PI * 0.01 * 0.01;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    long long step;
    double time, m, x, y;
    char c1, c2, c3, c4;
    ASSERT_TRUE(row >> step >> c1 >> time >> c2 >> m >> c3 >> x >> c4 >> y) << line;
    if (steps.empty()) {
      y0 = y;
      x0 = x;
      EXPECT_NEAR(y0, 0.51, 1e-12);  // the lattice's first row, one radius above ylo
    }
    const double t = step * dt;
    EXPECT_NEAR(time, t, 1e-12) << line;
    EXPECT_NEAR(m, mass, 1e-12 * mass) << line;
    EXPECT_NEAR(x, x0, 1e-12) << line;
    EXPECT_NEAR(y, y0 - 0.5 * g * t * t, 1e-9) << line;
    steps.push_back(step);
  }
  std::vector<long long> expected;
  for (long long s = 0; s <= 100; s += 10) expected.push_back(s);
  EXPECT_EQ(steps, expected);
  for (const Contact& c : run->world().contacts.records()) EXPECT_FALSE(c.touching);
}

}  // namespace
}  // namespace polydem
