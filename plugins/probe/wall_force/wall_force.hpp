#pragma once
// probe wall_force: the total force each fixed body (floor, wall) receives from the particles,
// every `every` steps, to wall_force.csv. At rest the floor carries the weight of the pile.
#include "io/csv_series_observer.hpp"

namespace polydem {

class WallForceProbe final : public CsvSeriesObserver<Probe> {
 public:
  WallForceProbe(long long every, const std::string& file)
      : CsvSeriesObserver(every, file, "step,time,wall,fx,fy,torque") {}
  void observe(const World& world) override;
};

}  // namespace polydem
