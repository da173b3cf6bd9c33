#include "json_text.hpp"

#include <cmath>
#include <cstdio>

#include "atomic_file.hpp"

namespace polydem {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// JSON has no infinity or NaN: write null rather than an unreadable file.
std::string json_number(double v) { return std::isfinite(v) ? exact(v) : "null"; }

}  // namespace polydem
