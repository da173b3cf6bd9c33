#pragma once
// The skeleton of an observer that appends rows to one CSV series every `every` steps (output
// thermo, probe wall_force, the center_of_mass example plugin): when it observes, the file it
// writes, and its checkpointed state (how far the file got), so that each writes only its rows.
// Kind is Probe or Output.
#include <string>
#include <vector>

#include "../core/stages.hpp"
#include "../core/world.hpp"
#include "csv_series.hpp"

namespace polydem {

template <class Kind>
class CsvSeriesObserver : public Kind {
 public:
  CsvSeriesObserver(long long every, std::string file, std::string header)
      : every_(every), csv_(std::move(file), std::move(header)) {}
  bool observes_at(long long step) const override { return step % every_ == 0; }
  void finish(const World&) override {}
  std::vector<std::string> files() const override { return {csv_.file_name()}; }
  void save_state(StateWriter& out) const override { csv_.save_state(out); }
  void load_state(StateReader& in, const World& world) override { csv_.load_state(in, world.output_dir); }

 protected:
  // One row, without its newline, into the world's output directory.
  void write_row(const World& world, const std::string& row) { csv_.write(world.output_dir, row); }

 private:
  long long every_;
  CsvSeries csv_;
};

}  // namespace polydem
