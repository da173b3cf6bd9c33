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

// Bump whenever a stage interface, World, ParticleStore, ContactTable or PluginInfo changes
// layout; docs/plugin_abi.md says what each version changed.
inline constexpr int kPluginAbiVersion = 12;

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
