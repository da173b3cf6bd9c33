#pragma once
// probe wall_force: the total force each fixed body (floor, wall) receives from the particles,
// every `every` steps, to wall_force.csv. At rest the floor carries the weight of the pile.
#include "core/stages.hpp"
#include "io/csv_series.hpp"

namespace polydem {

class WallForceProbe final : public Probe {
 public:
  WallForceProbe(long long every, const std::string& file)
      : every_(every), csv_(file, "step,time,wall,fx,fy,torque") {}
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return step % every_ == 0; }
  void finish(const World&) override {}
  std::vector<std::string> files() const override { return {csv_.file_name()}; }
  void save_state(StateWriter& out) const override { csv_.save_state(out); }
  void load_state(StateReader& in, const World& world) override;

 private:
  long long every_;
  CsvSeries csv_;
};

}  // namespace polydem
