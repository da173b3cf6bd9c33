// An example external plugin, built as its own shared library and loaded by a case file with
//   plugin load PATH/libpolydem_center_of_mass.so
// It adds one output, `center_of_mass`, writing the particles' mass-weighted centre every N
// steps. A plugin library needs only the engine headers and this one entry point.
#include <sstream>

#include "core/plugin_api.hpp"
#include "core/world.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_series_observer.hpp"

#ifndef POLYDEM_EXAMPLE_ABI
#define POLYDEM_EXAMPLE_ABI polydem::kPluginAbiVersion
#endif

namespace {

using namespace polydem;

// CsvSeriesObserver writes the series and checkpoints how far its file got (for resumed runs):
// the plugin writes only its rows.
class CenterOfMassOutput final : public CsvSeriesObserver<Output> {
 public:
  explicit CenterOfMassOutput(long long every) : CsvSeriesObserver(every, "center_of_mass.csv", "step,time,mass,x,y") {}
  void observe(const World& w) override {
    if (!observes_at(w.step)) return;
    double mass = 0;
    Vec2 moment(0, 0);
    for (std::size_t i = 0; i < w.bodies.size(); ++i) {
      if (w.bodies.fixed(i)) continue;
      mass += w.bodies.mass[i];
      moment += w.bodies.mass[i] * w.bodies.position[i];
    }
    const Vec2 c = mass > 0 ? Vec2(moment / mass) : Vec2(0, 0);
    std::ostringstream row;
    row << w.step << ',' << exact(w.time) << ',' << exact(mass) << ',' << exact(c.x()) << ',' << exact(c.y());
    write_row(w, row.str());
  }
};

void register_plugins(Registry& registry) {
  PluginInfo info{StageKind::Output, "center_of_mass",
                  "example external plugin: the particles' centre of mass every N steps", {}, nullptr};
  info.params = {{"every", ParamType::Integer, "100", "steps", "write every this many steps", {}, 1.0, {}}};
  info.create = [](const ParamSet& p) { return std::make_unique<CenterOfMassOutput>(p.integer("every")); };
  registry.add(std::move(info));
}

const PluginLibrary kLibrary{POLYDEM_EXAMPLE_ABI, "center_of_mass example", &register_plugins};

}  // namespace

extern "C" const polydem::PluginLibrary* polydem_plugin_library() { return &kLibrary; }
