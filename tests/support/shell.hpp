#pragma once
// For tests that drive the polydem program as a user does: a shell line's output and status,
// and a file's bytes.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace polydem::test {

struct ShellResult {
  int status;          // exit status, -1 if killed by a signal
  std::string output;  // stdout and stderr together
};

// Runs a shell command line (backgrounding and signals allowed); both streams, and the status.
inline ShellResult shell(const std::string& line) {
  FILE* pipe = popen(("{ " + line + "; } 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

// The whole file, byte for byte ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace polydem::test
