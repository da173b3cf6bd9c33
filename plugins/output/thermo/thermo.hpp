#pragma once
// output thermo: one row of global quantities every `every` steps into thermo.csv, like LAMMPS's
// thermo output: particle and contact counts and the energy budget (kinetic, rotational,
// gravitational, stored in contact springs, and their total). The same row, in columns, goes to
// the run's log (log.polydem) and, with `screen yes`, to the terminal, as LAMMPS prints it.
#include "core/stages.hpp"
#include "io/csv_series.hpp"

namespace polydem {

struct EnergyBudget {
  double kinetic = 0, rotational = 0, gravitational = 0, contact = 0;
  double total() const { return kinetic + rotational + gravitational + contact; }
};
// Gravitational energy is -m g.x, zero at the origin.
EnergyBudget energy_budget(const World& world);
// The bodies' part alone (contact left 0): no contact is clipped, for callers that watch motion.
EnergyBudget body_energy(const World& world);

class ThermoOutput final : public Output {
 public:
  ThermoOutput(long long every, const std::string& file, bool screen = false);
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return step % every_ == 0; }
  void finish(const World&) override {}
  std::vector<std::string> files() const override { return {csv_.file_name()}; }
  void save_state(StateWriter& out) const override { csv_.save_state(out); }
  void load_state(StateReader& in, const World& world) override;

 private:
  long long every_;
  CsvSeries csv_;
  bool screen_;
  bool header_sent_ = false;  // the columns' names go before the first row of the log and screen
};

}  // namespace polydem
