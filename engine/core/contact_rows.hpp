#pragma once
// The touching contacts as a table in id order, whatever order the store keeps (`sort every`):
// each pair once, with the lower id as i, the normal from i to j and the force on j. What
// `output contacts_csv` writes and the Python module's Simulation.contacts() returns.
#include <cstdint>
#include <vector>

#include "world.hpp"

namespace polydem {

struct ContactRow {
  std::int64_t i, j;   // particle ids (a wall's id where the contact is with a wall)
  Vec2 point;          // where the force acts
  Vec2 normal;         // unit, from i to j
  Vec2 force;          // the force i exerts on j (N/m)
  double fn, ft;       // force . normal, force . perp(normal)
};

std::vector<ContactRow> touching_contacts_by_id(const World& world);

}  // namespace polydem
