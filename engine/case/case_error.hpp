#pragma once
// Errors in a case file. Every one names the file, the line, the offending word and what was
// expected, and prints the line with the word underlined, as a compiler would:
//
//   heap.case:12:7: error: unknown force law 'hook'; available: hooke
//     force hook kn 1e5
//           ^~~~
#include <stdexcept>
#include <string>

namespace polydem {

struct CaseLocation {
  std::string file;
  int line = 0;
  int column = 0;          // 1-based column of the word; 0 for the line as a whole
  std::string line_text;
  std::string word;
};

class CaseError : public std::runtime_error {
 public:
  CaseError(CaseLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}
  const CaseLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const CaseLocation& where, const std::string& message);
  CaseLocation where_;
  std::string message_;
};

}  // namespace polydem
