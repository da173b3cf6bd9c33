#pragma once
#include <ostream>

#include "core/registry.hpp"

namespace polydem {
// `polydem plugins`: every plugin of every kind (or of one), with its summary and parameters.
void print_plugins(std::ostream& out, const Registry& registry, const StageKind* only_kind);
}  // namespace polydem
