#pragma once
// The two pieces of JSON the engine writes by hand (summary.json, model.json): a quoted string
// (JSON is UTF-8: a byte that is not part of a well-formed UTF-8 sequence is written as U+FFFD)
// and a number that reads back exactly.
#include <string>

namespace polydem {

std::string json_string(const std::string& s);
// JSON has no infinity or NaN: they are written as null rather than an unreadable file.
std::string json_number(double v);

}  // namespace polydem
