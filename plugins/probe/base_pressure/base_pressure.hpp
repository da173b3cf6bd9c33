#pragma once
// probe base_pressure: the vertical force the floor receives from the particles, binned along x
// and divided by the bin width: in 2D, with forces per unit depth, N/m per metre = Pa. Sampled
// every `every` steps; base_pressure.csv (x,p,contacts) holds the mean over the last `window`
// samples, so a run that ends `until settled` reports the settled heap. The bins add up to the
// total vertical force on the floor: at rest, the weight it carries.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/stages.hpp"

namespace polydem {

struct BasePressureParameters {
  std::int64_t floor = -1;         // the floor's body id (box makes its floor first: -1)
  std::optional<double> xlo, xhi;  // default: the floor's extent
  std::optional<double> bin;       // default: two mean particle diameters
  long long every = 100;
  std::size_t window = 50;
  std::string file = "base_pressure.csv";
};

class BasePressureProbe final : public Probe {
 public:
  explicit BasePressureProbe(const BasePressureParameters& p) : p_(p) {}
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return step % p_.every == 0; }
  void finish(const World& world) override;
  std::vector<std::string> files() const override { return {p_.file}; }
  // x (m, bin centres), p (Pa), contacts: the file's columns.
  ResultTable results() const override;
  // Bin centres and the window's mean pressure (Pa) and contact count, for tests and writers.
  std::vector<double> centres() const;
  std::vector<double> pressure() const;
  std::vector<double> contact_counts() const;
  double bin_width() const { return bin_; }
  // The bins and the sample window.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  void lay_out_bins(const World& world, std::size_t floor);
  BasePressureParameters p_;
  double lo_ = 0, bin_ = 0;
  std::size_t bins_ = 0;
  struct Sample {
    std::vector<double> force;  // N/m per bin
    std::vector<double> contacts;
  };
  std::deque<Sample> samples_;
};

}  // namespace polydem
