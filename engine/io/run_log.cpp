#include "run_log.hpp"

#include <sstream>

namespace polydem {

RunLog::RunLog(const std::string& out_dir, bool append)
    : path_(out_dir + "/log.polydem"), out_(path_, append ? std::ios::app : std::ios::trunc) {}

void RunLog::line(const std::string& text) {
  if (!out_) return;
  out_ << text << '\n';
  out_.flush();
}

void RunLog::text(const std::string& lines) {
  std::istringstream in(lines);
  for (std::string l; std::getline(in, l);) line(l);
}

}  // namespace polydem
