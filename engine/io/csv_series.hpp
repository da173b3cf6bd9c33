#pragma once
// A CSV table that grows during a run (thermo, probe series). Every row is flushed as written, so
// a run that is killed keeps every finished row; the file is created on the first row, in the
// world's output directory. A checkpoint records how long the file was; a resumed run cuts it
// back to that length (dropping rows the killed run wrote after the checkpoint) and appends.
#include <cstdint>
#include <fstream>
#include <string>

namespace polydem {

class StateWriter;
class StateReader;

class CsvSeries {
 public:
  CsvSeries(std::string file_name, std::string header) : name_(std::move(file_name)), header_(std::move(header)) {}
  // `row` without the trailing newline.
  void write(const std::string& output_dir, const std::string& row);
  const std::string& file_name() const { return name_; }

  void save_state(StateWriter& out) const;
  // Throws std::runtime_error if the file is now shorter than at the checkpoint.
  void load_state(StateReader& in, const std::string& output_dir);

 private:
  std::string path(const std::string& output_dir) const;
  std::string name_, header_;
  std::ofstream out_;
  bool started_ = false;    // the file exists and has its header
  std::uint64_t bytes_ = 0;  // its length so far
};

}  // namespace polydem
