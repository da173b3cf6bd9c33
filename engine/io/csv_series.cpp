#include "csv_series.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace polydem {

void CsvSeries::write(const std::string& output_dir, const std::string& row) {
  if (!out_.is_open()) {
    const std::string path = (output_dir.empty() ? std::string(".") : output_dir) + "/" + name_;
    out_.open(path, std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
    out_ << header_ << '\n';
  }
  out_ << row << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing '" + name_ + "' failed (disk full?)");
}

}  // namespace polydem
