#include "json_text.hpp"

#include <cmath>
#include <cstdio>

#include "atomic_file.hpp"

namespace polydem {

namespace {

// The length of the well-formed UTF-8 sequence at s[k] (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when the bytes there are not one.
std::size_t utf8_sequence(const std::string& s, std::size_t k) {
  const auto byte = [&](std::size_t i) { return i < s.size() ? static_cast<unsigned char>(s[i]) : 0u; };
  const unsigned b0 = byte(k);
  const auto continuation = [&](std::size_t i) { return (byte(i) & 0xC0) == 0x80; };
  if (b0 < 0x80) return 1;
  if (b0 >= 0xC2 && b0 <= 0xDF) return continuation(k + 1) ? 2 : 0;
  if (b0 >= 0xE0 && b0 <= 0xEF) {
    const unsigned b1 = byte(k + 1);
    const bool ok = (b0 == 0xE0 ? b1 >= 0xA0 : true) && (b0 == 0xED ? b1 <= 0x9F : true);
    return ok && continuation(k + 1) && continuation(k + 2) ? 3 : 0;
  }
  if (b0 >= 0xF0 && b0 <= 0xF4) {
    const unsigned b1 = byte(k + 1);
    const bool ok = (b0 == 0xF0 ? b1 >= 0x90 : true) && (b0 == 0xF4 ? b1 <= 0x8F : true);
    return ok && continuation(k + 1) && continuation(k + 2) && continuation(k + 3) ? 4 : 0;
  }
  return 0;
}

}  // namespace

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (std::size_t k = 0; k < s.size();) {
    const char c = s[k];
    const std::size_t length = utf8_sequence(s, k);
    if (length == 0) {  // not UTF-8: JSON must be, so the byte becomes U+FFFD
      out += "\\ufffd";
      ++k;
      continue;
    }
    if (length > 1) {
      out.append(s, k, length);
      k += length;
      continue;
    }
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
    ++k;
  }
  return out + "\"";
}

// JSON has no infinity or NaN: write null rather than an unreadable file.
std::string json_number(double v) { return std::isfinite(v) ? exact(v) : "null"; }

}  // namespace polydem
