#pragma once
// What a plugin library compiles against. A shared library exports one C entry point,
//
//   extern "C" const polydem::PluginLibrary* polydem_plugin_library();
//
// returning a static PluginLibrary. The engine reads `abi_version` first and calls
// `register_plugins` only when it matches kPluginAbiVersion, so a library built against other
// headers is refused with a message instead of crashing.
#include "registry.hpp"

namespace polydem {

// Bump whenever a stage interface, World, ParticleStore, ContactTable or PluginInfo changes layout.
inline constexpr int kPluginAbiVersion = 10;  // 2: Stage::save_state / load_state; 3: ranged stages;
                                            // 4: Contact laid out for the per-body sum;
                                            // 5: ContactTable loads, ForceLaw::confirms_polygon_overlap;
                                            // 6: TaskSystem::set_alone; 7: Contact::crossing,
                                            // Broadphase::current_pairs and boxes_posed,
                                            // ContactTable::key_version; 8: Observer::observes_at;
                                            // 9: the force law writes ContactTable::loads, not the records;
                                            // 10: Observer::files, Source::makes_polygons

extern "C" {
struct PluginLibrary {
  int abi_version;   // first member: read before anything else
  const char* name;  // for messages
  void (*register_plugins)(polydem::Registry& registry);
};
typedef const PluginLibrary* (*PluginEntryPoint)();
}

inline constexpr const char* kPluginEntryPointName = "polydem_plugin_library";

}  // namespace polydem
