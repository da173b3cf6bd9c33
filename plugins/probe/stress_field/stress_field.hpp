#pragma once
// probe stress_field: the coarse-grained stress tensor on a grid (paper figs 6, 7, 9). Each
// particle p carries  s_p = - sum over its contacts of (contact point - centre of p) (x) force on p
// (compression positive); a cell's stress is the sum of its particles' s_p over the cell's area,
// averaged over the last `window` samples. stress.csv has, per cell, the tensor, its principal
// values s1 >= s2, the angle of the major axis from x (degrees), and the particle count.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/stages.hpp"
#include "core/types.hpp"

namespace polydem {

struct StressFieldParameters {
  std::optional<double> cell;  // m; default four mean particle diameters
  long long every = 100;
  std::size_t window = 50;
  std::string file = "stress.csv";
};

struct StressCell {
  Vec2 centre;
  Eigen::Matrix2d stress;  // symmetric part, Pa
  double s1, s2, angle_degrees;
  double particles;        // mean count in the cell
};

class StressFieldProbe final : public Probe {
 public:
  explicit StressFieldProbe(const StressFieldParameters& p) : p_(p) {}
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return step % p_.every == 0; }
  void finish(const World& world) override;
  std::vector<std::string> files() const override { return {p_.file}; }
  // x, y (m, cell centres), sxx, sxy, syy, s1, s2 (Pa), angle (degrees), particles: the file's columns.
  ResultTable results() const override;
  // The grid over the last sample's particles, averaged over the window.
  std::vector<StressCell> cells(std::size_t& columns) const;
  // The sample window.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  // The grid of cells over the last sample's particles; throws if it could not fit in memory.
  struct Grid {
    Vec2 lo;
    double size = 0;
    std::size_t columns = 0, rows = 0;
  };
  Grid grid() const;
  StressFieldParameters p_;
  struct Sample {
    std::vector<Vec2> positions;
    std::vector<Eigen::Matrix2d> moments;  // s_p of each mobile particle
    double mean_diameter;
  };
  std::deque<Sample> samples_;
};

}  // namespace polydem
