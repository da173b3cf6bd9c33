#include "csv_series.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "core/state_stream.hpp"

namespace polydem {

std::string CsvSeries::path(const std::string& output_dir) const {
  return (output_dir.empty() ? std::string(".") : output_dir) + "/" + name_;
}

void CsvSeries::write(const std::string& output_dir, const std::string& row) {
  if (!out_.is_open()) {
    const std::string file = path(output_dir);
    // A resumed series appends to the file as the checkpoint left it; a new one starts it.
    out_.open(file, started_ ? std::ios::app : std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write '" + file + "': " + std::strerror(errno));
    if (!started_) {
      out_ << header_ << '\n';
      bytes_ = header_.size() + 1;
      started_ = true;
    }
  }
  out_ << row << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing '" + name_ + "' failed (disk full?)");
  bytes_ += row.size() + 1;
}

void CsvSeries::save_state(StateWriter& out) const {
  out.put(started_);
  out.put(bytes_);
}

void CsvSeries::load_state(StateReader& in, const std::string& output_dir) {
  in.get(started_);
  in.get(bytes_);
  out_.close();
  if (!started_) return;  // the first row will start the file afresh
  const std::string file = path(output_dir);
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec || size < bytes_)
    throw std::runtime_error("'" + file + "' has " + (ec ? std::string("gone") : std::to_string(size) + " bytes") +
                             "; the checkpoint needs its first " + std::to_string(bytes_) +
                             " bytes (was it changed since?)");
  std::filesystem::resize_file(file, bytes_, ec);
  if (ec) throw std::runtime_error("cannot cut '" + file + "' back to the checkpoint: " + ec.message());
}

}  // namespace polydem
