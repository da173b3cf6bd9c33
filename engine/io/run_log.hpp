#pragma once
// log.polydem, LAMMPS's log.lammps for polydem: what a run did, in the order it did it, for a
// reader after the fact. The command line, the case's commands as executed (variables
// substituted), the warnings and notes, thermo's rows, the end (or the error) and the stage
// table. Each line is flushed as written, so a killed run's log ends where the run did. A resumed
// run appends to the log of the run it goes on with.
#include <fstream>
#include <string>

namespace polydem {

class RunLog {
 public:
  // Opens OUT/log.polydem (truncated, or appended to with `append`). A log that cannot be
  // written never stops a run: `ok()` is false and lines go nowhere.
  RunLog(const std::string& out_dir, bool append);
  void line(const std::string& text);
  // Several lines at once (a table printed to a stream).
  void text(const std::string& lines);
  bool ok() const { return static_cast<bool>(out_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace polydem
