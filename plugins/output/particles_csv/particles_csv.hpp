#pragma once
// output particles_csv: the particle table at the end of the run (or every `every` steps,
// numbered), for plots: particles.csv with id,x,y,angle,vx,vy,omega,area,radius,corners,
// pour_time,size_class in id order, and outlines.csv with id,k,x,y, the world-frame corners of
// every polygon (discs have none: draw them from x, y, radius).
#include <string>

#include "core/stages.hpp"

namespace polydem {

class ParticlesCsvOutput final : public Output {
 public:
  ParticlesCsvOutput(long long every, std::string prefix) : every_(every), prefix_(std::move(prefix)) {}
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return every_ > 0 && step % every_ == 0; }
  void finish(const World& world) override;
  std::vector<std::string> files() const override { return {prefix_ + ".csv", "outlines.csv"}; }

 private:
  void write(const World& world, const std::string& suffix) const;
  long long every_;  // 0: only at the end
  std::string prefix_;
};

}  // namespace polydem
