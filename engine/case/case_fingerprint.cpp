#include "case_fingerprint.hpp"

#include <algorithm>

#include "../core/fnv1a.hpp"

namespace polydem {

std::vector<std::string> resolved_commands(const CaseScript& script) {
  std::vector<std::string> texts;
  for (const Command& c : script.commands) texts.push_back(c.text);
  return texts;
}

std::uint64_t case_fingerprint(const std::vector<std::string>& commands) {
  Fnv1a h;
  for (const std::string& text : commands) {
    h.add(text);
    h.add("\n");
  }
  return h.value();
}

std::string case_difference(const CaseScript& script, const std::vector<std::string>& saved) {
  const std::size_t n = script.commands.size();
  for (std::size_t k = 0; k < std::min(n, saved.size()); ++k) {
    const Command& c = script.commands[k];
    if (c.text != saved[k])
      return c.where.file + ":" + std::to_string(c.where.line) + " is now '" + c.text +
             "', the checkpointed run had '" + saved[k] + "' there";
  }
  if (n > saved.size())
    return script.commands[saved.size()].where.file + ":" + std::to_string(script.commands[saved.size()].where.line) +
           ": '" + script.commands[saved.size()].text + "' is new (the checkpointed run ended before it)";
  if (n < saved.size()) return "the case lost its last commands, from '" + saved[n] + "' on";
  return "";
}

}  // namespace polydem
