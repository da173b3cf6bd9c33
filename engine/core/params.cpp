#include "params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace polydem {

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Text: return "text";
    case ParamType::Choice: return "choice";
    case ParamType::Flag: return "yes/no";
    case ParamType::RealList: return "real list";
  }
  return "?";
}

namespace {

std::string bounds_text(const ParamSpec& s) {
  std::ostringstream out;
  if (s.min) out << (s.min_exclusive ? " > " : " >= ") << *s.min;
  if (s.min && s.max) out << " and";
  if (s.max) out << " <= " << *s.max;
  return out.str();
}

}  // namespace

double parse_real(const ParamSpec& s, const std::string& word) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw ParamError(s.name, "'" + s.name + "' expects a finite number, got '" + word + "'");
  const bool low = s.min && (s.min_exclusive ? v <= *s.min : v < *s.min);
  const bool high = s.max && v > *s.max;
  if (low || high)
    throw ParamError(s.name, "'" + s.name + "' must be" + bounds_text(s) + ", got " + word);
  return v;
}

long long parse_integer(const ParamSpec& s, const std::string& word) {
  errno = 0;
  char* end = nullptr;
  const long long n = std::strtoll(word.c_str(), &end, 10);
  if (word.empty() || *end != '\0' || errno == ERANGE)
    throw ParamError(s.name, "'" + s.name + "' expects a whole number, got '" + word + "'");
  parse_real(s, std::to_string(n));  // the bounds
  return n;
}

ParamSet ParamSet::parse(const std::vector<ParamSpec>& specs, const std::vector<std::string>& words) {
  ParamSet set;
  auto find = [&](const std::string& key) -> const ParamSpec* {
    for (const auto& s : specs)
      if (s.name == key) return &s;
    return nullptr;
  };
  auto store = [&](const ParamSpec& s, const std::string& word) {
    Value v{s.type, word, {}};
    switch (s.type) {
      case ParamType::Real: v.numbers.push_back(parse_real(s, word)); break;
      case ParamType::Integer:
        v.text = std::to_string(parse_integer(s, word));
        break;
      case ParamType::Text: break;
      case ParamType::Choice: {
        bool ok = false;
        std::string list;
        for (const auto& c : s.choices) {
          ok = ok || c == word;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!ok) throw ParamError(s.name, "'" + s.name + "' must be one of " + list + ", got '" + word + "'");
        break;
      }
      case ParamType::Flag:
        if (word == "yes" || word == "on" || word == "true") v.numbers.push_back(1);
        else if (word == "no" || word == "off" || word == "false") v.numbers.push_back(0);
        else throw ParamError(s.name, "'" + s.name + "' expects yes or no, got '" + word + "'");
        break;
      case ParamType::RealList: {
        std::size_t start = 0;
        while (true) {
          const std::size_t comma = word.find(',', start);
          v.numbers.push_back(parse_real(s, word.substr(start, comma - start)));
          if (comma == std::string::npos) break;
          start = comma + 1;
        }
        break;
      }
    }
    set.values_[s.name] = std::move(v);
  };

  for (std::size_t k = 0; k < words.size(); k += 2) try {
    const ParamSpec* s = find(words[k]);
    if (!s) {
      std::string list;
      for (const auto& sp : specs) list += (list.empty() ? "" : ", ") + sp.name;
      throw ParamError(words[k], "unknown key '" + words[k] + "'; this plugin takes " +
                                     (list.empty() ? std::string("no keys") : list), false);
    }
    if (set.given_.count(s->name)) throw ParamError(s->name, "'" + s->name + "' is given twice", false);
    if (k + 1 >= words.size())
      throw ParamError(s->name, "'" + s->name + "' needs a value (" + to_string(s->type) + ")", false);
    store(*s, words[k + 1]);
    set.given_[s->name] = true;
  } catch (ParamError& e) {
    if (e.word < 0) e.word = static_cast<int>(e.at_value ? k + 1 : k);
    throw;
  }
  for (const auto& s : specs) {
    if (set.values_.count(s.name)) continue;
    if (!s.default_value) throw ParamError("", "missing required key '" + s.name + "' (" + s.help + ")");
    if (!s.default_value->empty()) store(s, *s.default_value);
  }
  return set;
}

const ParamSet::Value& ParamSet::value(const std::string& key, ParamType type) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw ParamError(key, "parameter '" + key + "' has no value");
  const bool compatible = it->second.type == type ||
                          (type == ParamType::Text && it->second.type == ParamType::Choice);
  if (!compatible) throw std::logic_error("parameter '" + key + "' read with the wrong type");
  return it->second;
}

double ParamSet::real(const std::string& key) const { return value(key, ParamType::Real).numbers[0]; }
long long ParamSet::integer(const std::string& key) const {
  return std::stoll(value(key, ParamType::Integer).text);
}
const std::string& ParamSet::text(const std::string& key) const { return value(key, ParamType::Text).text; }
bool ParamSet::flag(const std::string& key) const { return value(key, ParamType::Flag).numbers[0] != 0; }
const std::vector<double>& ParamSet::reals(const std::string& key) const {
  return value(key, ParamType::RealList).numbers;
}

}  // namespace polydem
