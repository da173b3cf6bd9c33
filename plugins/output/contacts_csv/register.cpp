#include "contacts_csv.hpp"
#include "core/registry.hpp"

namespace polydem {

void register_contacts_csv(Registry& registry) {
  PluginInfo info{StageKind::Output, "contacts_csv",
                  "the force network at the end: every contact's point, normal, normal and tangential force",
                  {}, nullptr};
  info.params = {{"file", ParamType::Text, "contacts.csv", "", "file name in the output directory", {}, {}, {}}};
  info.create = [](const ParamSet& p) { return std::make_unique<ContactsCsvOutput>(p.text("file")); };
  registry.add(std::move(info));
}

}  // namespace polydem
