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

// A line as read, without the carriage return of a CRLF file (a spreadsheet's export).
void drop_carriage_return(std::string& line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// One CSV file read row by row, its cells fetched by column name, every bad cell reported as
// file:line: what and where.
class CsvReader {
 public:
  explicit CsvReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error("cannot read particle file '" + path + "'");
    std::string line;
    if (!std::getline(in_, line)) throw std::runtime_error(path + ": empty file; expected a header line");
    drop_carriage_return(line);
    if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark: not the first column's name
    const std::vector<std::string> header = split_csv(line);
    for (std::size_t k = 0; k < header.size(); ++k) column_[header[k]] = k;
  }
  bool has(const std::string& name) const { return column_.count(name) > 0; }
  // The next non-empty row; false at the end.
  bool next() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      drop_carriage_return(line);
      if (line.empty()) continue;
      cells_ = split_csv(line);
      return true;
    }
    return false;
  }
  double number(const std::string& name, double fallback) const {
    const auto c = column_.find(name);
    if (c == column_.end()) return fallback;
    const std::string& cell = this->cell(c->second);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cell.size() || !std::isfinite(v))
      fail("'" + cell + "' in column " + name + " is not a finite number");
    return v;
  }
  std::string text(const std::string& name) const { return cell(column_.at(name)); }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": " + what);
  }

 private:
  const std::string& cell(std::size_t k) const {
    if (k >= cells_.size()) fail("too few columns");
    return cells_[k];
  }
  std::string path_;
  std::ifstream in_;
  std::map<std::string, std::size_t> column_;
  std::vector<std::string> cells_;
  long line_ = 1;
};

// outlines.csv as particles_csv writes it: id,k,x,y, the corners of each polygon in the world,
// k counting from 0 in order.
std::map<std::string, std::vector<Vec2>> read_outlines(const std::string& path) {
  CsvReader in(path);
  for (const char* required : {"id", "k", "x", "y"})
    if (!in.has(required))
      throw std::runtime_error(path + ": no column '" + required + "' in the header; an outline file has id,k,x,y");
  std::map<std::string, std::vector<Vec2>> outlines;
  while (in.next()) {
    std::vector<Vec2>& corners = outlines[in.text("id")];
    if (in.number("k", -1) != static_cast<double>(corners.size()))
      in.fail("corner " + in.text("k") + " of particle " + in.text("id") + " out of order; expected corner " +
              std::to_string(corners.size()));
    corners.emplace_back(in.number("x", 0), in.number("y", 0));
  }
  return outlines;
}

}  // namespace

void FileSource::insert(World& world) {
  if (done_) return;
  done_ = true;
  CsvReader in(p_.path);
  for (const char* required : {"x", "y"})
    if (!in.has(required))
      throw std::runtime_error(p_.path + ": no column '" + required + "' in the header; x and y are required");
  std::map<std::string, std::vector<Vec2>> outlines;
  if (!p_.outlines.empty()) {
    if (!in.has("id"))
      throw std::runtime_error(p_.path + ": no column 'id' in the header; it names each polygon's outline in " +
                               p_.outlines);
    outlines = read_outlines(p_.outlines);
  }
  while (in.next()) {
    NewBody body;
    const Vec2 position(in.number("x", 0), in.number("y", 0));
    body.angle = in.number("angle", 0);
    const double corners = in.number("corners", 0);
    if (corners > 0) {
      if (p_.outlines.empty())
        in.fail("a polygon (corners > 0), but no outline file: give 'outlines' (the outlines.csv written beside "
                "particles.csv), else only discs load");
      const auto found = outlines.find(in.text("id"));
      if (found == outlines.end()) in.fail("particle " + in.text("id") + " has no outline in " + p_.outlines);
      if (static_cast<double>(found->second.size()) != corners)
        in.fail("particle " + in.text("id") + " has " + std::to_string(found->second.size()) + " corners in " +
                p_.outlines + ", not " + in.text("corners"));
      // Back into the body frame: the outline lies at the row's angle about the row's centre.
      const double c = std::cos(body.angle), s = std::sin(body.angle);
      std::vector<Vec2> local;
      for (const Vec2& p : found->second) local.push_back(rotate(p - position, c, -s));
      Vec2 centroid(0, 0);
      try {
        body.shape = world.shapes.add(make_polygon(std::move(local), &centroid));
      } catch (const ShapeError& e) {
        in.fail("particle " + in.text("id") + ": " + e.what());
      }
      body.position = position + rotate(centroid, c, s);  // the outline's centroid (rounding away)
    } else {
      if (!in.has("radius")) in.fail("no column 'radius' in the header; a disc (corners 0 or absent) needs one");
      const double radius = in.number("radius", 0);
      if (!(radius > 0)) in.fail("radius must be positive");
      body.shape = world.shapes.add(make_disc(radius));
      body.position = position;
    }
    body.velocity = Vec2(in.number("vx", 0), in.number("vy", 0));
    body.omega = in.number("omega", 0);
    body.density = in.number("density", p_.density);
    world.bodies.add(body, world.shapes, world.time);
  }
}

}  // namespace polydem
