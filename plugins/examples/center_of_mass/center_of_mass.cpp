// An example external plugin, built as its own shared library and loaded by a case file with
//   plugin load PATH/libpolydem_center_of_mass.so
// It adds one output, `center_of_mass`, writing the particles' mass-weighted centre every N
// steps. A plugin library needs only the engine headers and this one entry point.
#include <sstream>

#include "core/plugin_api.hpp"
#include "core/world.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_series.hpp"

#ifndef POLYDEM_EXAMPLE_ABI
#define POLYDEM_EXAMPLE_ABI polydem::kPluginAbiVersion
#endif

namespace {

using namespace polydem;

class CenterOfMassOutput final : public Output {
 public:
  explicit CenterOfMassOutput(long long every) : every_(every), csv_("center_of_mass.csv", "step,time,mass,x,y") {}
  bool observes_at(long long step) const override { return step % every_ == 0; }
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
    csv_.write(w.output_dir, row.str());
  }
  void finish(const World&) override {}
  // The series is the plugin's only state: how far its file got, for resumed runs.
  std::vector<std::string> files() const override { return {csv_.file_name()}; }
  void save_state(StateWriter& out) const override { csv_.save_state(out); }
  void load_state(StateReader& in, const World& w) override { csv_.load_state(in, w.output_dir); }

 private:
  long long every_;
  CsvSeries csv_;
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
