#pragma once
// Self-describing plugin parameters: each plugin lists its keys with a type, unit, default and
// one line of help; the case reader checks a stage line against that list before anything runs,
// and `polydem plugins` prints it. Values are single words; lists are comma-separated
// ("radii 0.01,0.02"), so parsing never has to guess where a list ends.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace polydem {

enum class ParamType { Real, Integer, Text, Choice, Flag, RealList };

const char* to_string(ParamType type);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<std::string> default_value;  // none: the key is required
  std::string unit;                           // "" for dimensionless
  std::string help;
  std::vector<std::string> choices;           // ParamType::Choice only
  // Optional bounds for Real, Integer and each element of RealList.
  std::optional<double> min, max;
  bool min_exclusive = false;
};

// Raised while parsing or validating parameters. `key` names the offending key ("" when the
// problem is the line as a whole), so the case reader can point at the right word.
struct ParamError : std::runtime_error {
  ParamError(std::string key_, const std::string& what, bool at_value_ = true)
      : std::runtime_error(what), key(std::move(key_)), at_value(at_value_) {}
  std::string key;
  bool at_value;  // the value is wrong (else the key: unknown, repeated, without value)
  int word = -1;  // index of the offending word in the parsed words, when known
};

// One word checked against one spec (type and bounds); throws ParamError.
double parse_real(const ParamSpec& spec, const std::string& word);
long long parse_integer(const ParamSpec& spec, const std::string& word);

class ParamSet {
 public:
  // Parses `key value key value ...` against the specs. Throws ParamError naming the key.
  static ParamSet parse(const std::vector<ParamSpec>& specs, const std::vector<std::string>& words);

  double real(const std::string& key) const;
  long long integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;  // Text and Choice
  bool flag(const std::string& key) const;
  const std::vector<double>& reals(const std::string& key) const;
  // Whether the case set the key (defaults do not count); for keys that exclude each other.
  bool given(const std::string& key) const { return given_.count(key) != 0; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }

 private:
  struct Value {
    ParamType type;
    std::string text;
    std::vector<double> numbers;
  };
  const Value& value(const std::string& key, ParamType type) const;
  std::map<std::string, Value> values_;
  std::map<std::string, bool> given_;
};

}  // namespace polydem
