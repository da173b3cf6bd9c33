#pragma once
// For tests that drive the polydem program as a user does: a shell line's output and status,
// a file's bytes, and the state hash a run reported.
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

// The "state_hash" a run wrote into OUT/summary.json ("0x" and 16 hex digits), or
// "(no state_hash)" when there is none.
inline std::string summary_state_hash(const std::string& out_dir) {
  const std::string s = slurp(out_dir + "/summary.json");
  const std::size_t at = s.find("\"state_hash\": \"");
  return at == std::string::npos ? "(no state_hash)" : s.substr(at + 15, 18);
}

}  // namespace polydem::test
