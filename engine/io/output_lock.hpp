#pragma once
// One run at a time in an output directory. A run takes OUT/.polydem.lock with flock(2) and
// writes its pid into it; a second run on the same OUT is refused with that pid. The lock is the
// kernel's, held by the open file, so it goes with the process however that ends: a lock file
// left by a killed run is stale by construction, and the next run simply takes it. Taking it
// also proves OUT writable before the first step.
#include <string>

namespace polydem {

class OutputLock {
 public:
  // Throws std::runtime_error naming OUT and, when another run holds it, that run's pid.
  explicit OutputLock(const std::string& out_dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace polydem
