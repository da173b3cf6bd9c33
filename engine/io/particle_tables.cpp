#include "particle_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

#include "../core/fnv1a.hpp"
#include "atomic_file.hpp"
#include "json_text.hpp"

namespace polydem {

std::vector<std::size_t> mobile_in_id_order(const ParticleStore& b) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (!b.fixed(i)) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return b.id[x] < b.id[y]; });
  return order;
}

std::vector<Vec2> outline(const World& w, std::size_t i) {
  const ParticleStore& b = w.bodies;
  const Shape& s = w.shapes[b.shape[i]];
  const double c = std::cos(b.angle[i]), sn = std::sin(b.angle[i]);
  std::vector<Vec2> corners;
  corners.reserve(s.vertices.size());
  for (const Vec2& v : s.vertices) corners.push_back(b.position[i] + rotate(v, c, sn));
  return corners;
}

void write_outlines_csv(std::ostream& out, const World& w, const std::vector<std::size_t>& order) {
  out << "id,k,x,y\n";
  for (std::size_t i : order) {
    const std::vector<Vec2> corners = outline(w, i);
    for (std::size_t k = 0; k < corners.size(); ++k)
      out << w.bodies.id[i] << ',' << k << ',' << exact(corners[k].x()) << ',' << exact(corners[k].y()) << '\n';
  }
}

std::uint64_t state_hash(const ParticleStore& b) {
  Fnv1a h;
  for (std::size_t i : mobile_in_id_order(b))
    for (const double v : {b.position[i].x(), b.position[i].y(), b.angle[i], b.velocity[i].x(), b.velocity[i].y(), b.omega[i]})
      h.add(v);
  return h.value();
}

std::string hash_text(std::uint64_t hash) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

void write_final_csv(const std::string& path, const ParticleStore& b) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "id,x,y,angle,vx,vy,omega\n";
    for (std::size_t i : mobile_in_id_order(b)) {
      out << b.id[i] << ',' << exact(b.position[i].x()) << ',' << exact(b.position[i].y()) << ','
          << exact(b.angle[i]) << ',' << exact(b.velocity[i].x()) << ',' << exact(b.velocity[i].y()) << ','
          << exact(b.omega[i]) << '\n';
    }
  });
}

}  // namespace polydem
