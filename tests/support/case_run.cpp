#include "case_run.hpp"

#include <cstdlib>
#include <stdexcept>

namespace polydem::test {

std::string temp_dir(const std::string& tag) {
  std::string pattern = "/tmp/polydem-test-" + tag + "-XXXXXX";
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

}  // namespace polydem::test
