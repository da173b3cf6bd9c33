#include "case_error.hpp"

namespace polydem {

std::string CaseError::format(const CaseLocation& w, const std::string& message) {
  std::string out = w.file;
  if (w.line > 0) out += ":" + std::to_string(w.line);
  if (w.column > 0) out += ":" + std::to_string(w.column);
  out += ": error: " + message;
  if (!w.line_text.empty()) {
    out += "\n    " + w.line_text;
    if (w.column > 0) {
      out += "\n    " + std::string(static_cast<std::size_t>(w.column - 1), ' ') + "^";
      if (w.word.size() > 1) out += std::string(w.word.size() - 1, '~');
    }
  }
  return out;
}

}  // namespace polydem
