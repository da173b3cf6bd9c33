#include "plugin_listing.hpp"

#include <iomanip>

namespace polydem {

void print_plugins(std::ostream& out, const Registry& registry, const StageKind* only) {
  for (StageKind kind : kAllStageKinds) {
    if (only && *only != kind) continue;
    out << to_string(kind) << "\n";
    for (const PluginInfo* p : registry.of_kind(kind)) {
      out << "  " << std::left << std::setw(18) << p->name << p->summary;
      if (p->origin != "built-in") out << "  [from " << p->origin << "]";
      out << "\n";
      if (p->params.empty()) out << "      (no parameters)\n";
      for (const ParamSpec& s : p->params) {
        std::string def = !s.default_value ? "required" : s.default_value->empty() ? "optional" : "default " + *s.default_value;
        std::string type = to_string(s.type);
        if (s.type == ParamType::Choice) {
          type.clear();
          for (const auto& c : s.choices) type += (type.empty() ? "" : "|") + c;
        }
        out << "      " << std::setw(20) << s.name << std::setw(14) << type << " " << std::setw(8)
            << (s.unit.empty() ? "-" : s.unit) << std::setw(18) << def << " " << s.help << "\n";
      }
    }
    if (registry.of_kind(kind).empty()) out << "  (none)\n";
  }
}

}  // namespace polydem
