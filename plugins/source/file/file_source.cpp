#include "file_source.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/world.hpp"

namespace polydem {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

void FileSource::insert(World& world) {
  if (done_) return;
  done_ = true;
  std::ifstream in(p_.path);
  if (!in) throw std::runtime_error("cannot read particle file '" + p_.path + "'");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(p_.path + ": empty file; expected a header line");
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = split_csv(line);
  for (std::size_t k = 0; k < header.size(); ++k) column[header[k]] = k;
  for (const char* required : {"x", "y", "radius"})
    if (!column.count(required))
      throw std::runtime_error(p_.path + ": no column '" + required + "' in the header; x, y and radius are required");
  long line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_csv(line);
    auto value = [&](const std::string& name, double fallback) {
      const auto c = column.find(name);
      if (c == column.end()) return fallback;
      if (c->second >= cells.size())
        throw std::runtime_error(p_.path + ":" + std::to_string(line_number) + ": too few columns");
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cells[c->second], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c->second].size() || !std::isfinite(v))
        throw std::runtime_error(p_.path + ":" + std::to_string(line_number) + ": '" + cells[c->second] +
                                 "' in column " + name + " is not a finite number");
      return v;
    };
    if (value("corners", 0) > 0)
      throw std::runtime_error(p_.path + ":" + std::to_string(line_number) +
                               ": a polygon (corners > 0); the file has no corner coordinates, so only discs load");
    const double radius = value("radius", 0);
    if (!(radius > 0))
      throw std::runtime_error(p_.path + ":" + std::to_string(line_number) + ": radius must be positive");
    NewBody body;
    body.shape = world.shapes.add(make_disc(radius));
    body.position = Vec2(value("x", 0), value("y", 0));
    body.angle = value("angle", 0);
    body.velocity = Vec2(value("vx", 0), value("vy", 0));
    body.omega = value("omega", 0);
    body.density = value("density", p_.density);
    world.bodies.add(body, world.shapes, world.time);
  }
}

}  // namespace polydem
