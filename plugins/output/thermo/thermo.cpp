#include "thermo.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/world.hpp"
#include "io/atomic_file.hpp"

namespace polydem {

ThermoOutput::ThermoOutput(long long every, const std::string& file, bool screen)
    : CsvSeriesObserver(every, file,
                        "step,time,particles,contacts,kinetic_energy,rotational_energy,gravitational_energy,"
                        "contact_energy,total_energy"),
      screen_(screen) {}

void ThermoOutput::observe(const World& w) {
  if (!observes_at(w.step)) return;
  std::size_t touching = 0;
  for (const Contact& c : w.contacts.records()) touching += c.touching;
  const EnergyBudget e = energy_budget(w);
  std::ostringstream row;
  row << w.step << ',' << exact(w.time) << ',' << w.bodies.mobile_count() << ',' << touching << ','
      << exact(e.kinetic) << ',' << exact(e.rotational) << ',' << exact(e.gravitational) << ','
      << exact(e.contact) << ',' << exact(e.total());
  write_row(w, row.str());
  if (!w.log && !screen_) return;
  auto send = [&](const std::string& line) {
    if (w.log) w.log(line, screen_);
    else std::cout << line << std::endl;
  };
  char line[256];
  if (!header_sent_) {
    header_sent_ = true;
    std::snprintf(line, sizeof line, "%10s %12s %9s %9s %12s %12s %12s %12s %12s", "Step", "Time", "Particles",
                  "Contacts", "KinEng", "RotEng", "PotEng", "ContactEng", "TotEng");
    send(line);
  }
  std::snprintf(line, sizeof line, "%10lld %12.6g %9zu %9zu %12.6g %12.6g %12.6g %12.6g %12.6g",
                static_cast<long long>(w.step), w.time, w.bodies.mobile_count(), touching, e.kinetic, e.rotational,
                e.gravitational, e.contact, e.total());
  send(line);
}

}  // namespace polydem
