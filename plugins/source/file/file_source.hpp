#pragma once
// source file: places the particles listed in a CSV file once, when its line is executed: a
// packing saved by `polydem bench --save`, a run's particles.csv, or one made elsewhere. The
// header names the columns; x and y are required, radius for discs; vx, vy, omega, angle and
// density are optional (density: else the `density` key). A row whose `corners` is above zero
// is a polygon: its corners come from the `outlines` file (id,k,x,y in the world, as
// particles_csv writes outlines.csv), matched by the `id` column; without one it is refused
// rather than run as a disc.
#include <string>

#include "core/stages.hpp"
#include "core/state_stream.hpp"

namespace polydem {

struct FileSourceParameters {
  std::string path;
  std::string outlines;  // empty: discs only
  double density = 2500;
};

class FileSource final : public Source {
 public:
  explicit FileSource(const FileSourceParameters& p) : p_(p) {}
  void insert(World& world) override;
  // Whether its rows are polygons is known only once the file is read, at insert(): it says
  // false, so that a case of discs with an outlines file is not refused for a law of discs.
  // Whether it has placed its particles: a resumed run must not place them again.
  void save_state(StateWriter& out) const override { out.put(done_); }
  void load_state(StateReader& in, const World&) override { in.get(done_); }

 private:
  FileSourceParameters p_;
  bool done_ = false;
};

}  // namespace polydem
