#pragma once
// The particle tables every run and output writes the same way: particles in id order, the
// state hash, final.csv and the polygons' outlines. Depends on core alone, so that outputs
// (plugins) and the run's report both use it.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "../core/world.hpp"

namespace polydem {

// Store indices of the mobile particles, sorted by id: the order every table is written in.
std::vector<std::size_t> mobile_in_id_order(const ParticleStore& bodies);

// FNV-1a over the exact bytes of x, y, angle, vx, vy, omega of every mobile particle, taken in
// id order: independent of how particles are stored, equal only for bit-identical states.
std::uint64_t state_hash(const ParticleStore& bodies);
std::string hash_text(std::uint64_t hash);  // "0x" and 16 hex digits

void write_final_csv(const std::string& path, const ParticleStore& bodies);

// The world-frame corners of body i, from its position and angle (none for a disc).
std::vector<Vec2> outline(const World& world, std::size_t i);

// outlines.csv: id,k,x,y, the world-frame corners of every polygon among `order` (discs have
// none), as particles_csv writes it and `source file ... outlines` reads it back.
void write_outlines_csv(std::ostream& out, const World& world, const std::vector<std::size_t>& order);

}  // namespace polydem
