#pragma once
// A CSV table that grows during a run (thermo, probe series). Every row is flushed as written, so
// a run that is killed keeps every finished row; the file is created on the first row, in the
// world's output directory.
#include <fstream>
#include <string>

namespace polydem {

class CsvSeries {
 public:
  CsvSeries(std::string file_name, std::string header) : name_(std::move(file_name)), header_(std::move(header)) {}
  // `row` without the trailing newline.
  void write(const std::string& output_dir, const std::string& row);
  const std::string& file_name() const { return name_; }

 private:
  std::string name_, header_;
  std::ofstream out_;
};

}  // namespace polydem
