#pragma once
namespace polydem {
class Registry;
// Registers every built-in plugin (the table in builtin_plugins.cpp).
void register_builtin_plugins(Registry& registry);
}  // namespace polydem
