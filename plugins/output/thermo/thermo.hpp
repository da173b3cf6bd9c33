#pragma once
// output thermo: one row of global quantities every `every` steps into thermo.csv, like LAMMPS's
// thermo output: particle and contact counts and the energy budget (kinetic, rotational,
// gravitational, stored in contact springs, and their total). The same row, in columns, goes to
// the run's log (log.polydem) and, with `screen yes`, to the terminal, as LAMMPS prints it.
#include "core/energy.hpp"
#include "io/csv_series_observer.hpp"

namespace polydem {

class ThermoOutput final : public CsvSeriesObserver<Output> {
 public:
  ThermoOutput(long long every, const std::string& file, bool screen = false);
  void observe(const World& world) override;

 private:
  bool screen_;
  bool header_sent_ = false;  // the columns' names go before the first row of the log and screen
};

}  // namespace polydem
