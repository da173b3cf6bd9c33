#include "stress_field.hpp"

#include <cmath>
#include <sstream>

#include "core/memory_estimate.hpp"
#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "io/result_table_csv.hpp"

namespace polydem {

void StressFieldProbe::observe(const World& w) {
  if (!observes_at(w.step)) return;
  const ParticleStore& b = w.bodies;
  std::vector<Eigen::Matrix2d> moment(b.size(), Eigen::Matrix2d::Zero());
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts.records()[k];
    if (!c.touching) continue;
    // i receives -force, j receives +force, both at the contact point.
    const Vec2& force = w.contacts.loads()[k].force;
    moment[c.i] += (c.point - b.position[c.i]) * force.transpose();
    moment[c.j] -= (c.point - b.position[c.j]) * force.transpose();
  }
  Sample s;
  double diameters = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.fixed(i)) continue;
    s.positions.push_back(b.position[i]);
    s.moments.push_back(moment[i]);
    diameters += 2 * b.radius[i];
  }
  s.mean_diameter = s.positions.empty() ? 0.0 : diameters / static_cast<double>(s.positions.size());
  samples_.push_back(std::move(s));
  while (samples_.size() > p_.window) samples_.pop_front();
  if (!samples_.back().positions.empty()) grid();  // refuses at the first sample a grid that cannot fit
}

void StressFieldProbe::save_state(StateWriter& out) const {
  out.put<std::uint64_t>(samples_.size());
  for (const Sample& s : samples_) {
    out.put(s.positions);
    out.put<std::uint64_t>(s.moments.size());
    for (const Eigen::Matrix2d& m : s.moments)
      for (int k = 0; k < 4; ++k) out.put(m(k % 2, k / 2));
    out.put(s.mean_diameter);
  }
}

void StressFieldProbe::load_state(StateReader& in, const World&) {
  samples_.resize(in.get<std::uint64_t>());
  for (Sample& s : samples_) {
    in.get(s.positions);
    s.moments.resize(in.get<std::uint64_t>());
    for (Eigen::Matrix2d& m : s.moments)
      for (int k = 0; k < 4; ++k) in.get(m(k % 2, k / 2));
    in.get(s.mean_diameter);
  }
}

StressFieldProbe::Grid StressFieldProbe::grid() const {
  const Sample& last = samples_.back();
  Grid g;
  g.size = p_.cell.value_or(4 * last.mean_diameter);
  Vec2 hi = last.positions[0];
  g.lo = hi;
  for (const Vec2& x : last.positions) {
    g.lo = g.lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double columns = std::floor((hi.x() - g.lo.x()) / g.size) + 1, rows = std::floor((hi.y() - g.lo.y()) / g.size) + 1;
  std::ostringstream what;
  what << columns << " x " << rows << " cells of " << g.size << " m over the particles' " << hi.x() - g.lo.x() << " x "
       << hi.y() - g.lo.y() << " m";
  // Per cell: a summed tensor, a count and the cell written out.
  refuse_oversized_grid("probe stress_field: " + what.str(),
                        columns * rows * (sizeof(Eigen::Matrix2d) + sizeof(double) + sizeof(StressCell)),
                        "raise 'cell' (default: four mean particle diameters)");
  g.columns = static_cast<std::size_t>(columns);
  g.rows = static_cast<std::size_t>(rows);
  return g;
}

std::vector<StressCell> StressFieldProbe::cells(std::size_t& columns) const {
  columns = 0;
  if (samples_.empty() || samples_.back().positions.empty()) return {};
  const Grid g = grid();
  const Vec2 lo = g.lo;
  const double size = g.size;
  columns = g.columns;
  const std::size_t rows = g.rows;
  std::vector<Eigen::Matrix2d> sum(columns * rows, Eigen::Matrix2d::Zero());
  std::vector<double> count(columns * rows, 0.0);
  for (const Sample& s : samples_)
    for (std::size_t p = 0; p < s.positions.size(); ++p) {
      const double cx = std::floor((s.positions[p].x() - lo.x()) / size);
      const double cy = std::floor((s.positions[p].y() - lo.y()) / size);
      if (cx < 0 || cy < 0 || cx >= static_cast<double>(columns) || cy >= static_cast<double>(rows)) continue;
      const std::size_t k = static_cast<std::size_t>(cy) * columns + static_cast<std::size_t>(cx);
      sum[k] += s.moments[p];
      count[k] += 1;
    }
  const double samples = static_cast<double>(samples_.size());
  std::vector<StressCell> out;
  for (std::size_t k = 0; k < sum.size(); ++k) {
    StressCell c;
    c.centre = lo + size * Vec2(static_cast<double>(k % columns) + 0.5, static_cast<double>(k / columns) + 0.5);
    const Eigen::Matrix2d m = sum[k] / (samples * size * size);
    c.stress = 0.5 * (m + m.transpose());
    const double mean = 0.5 * (c.stress(0, 0) + c.stress(1, 1));
    const double half = 0.5 * (c.stress(0, 0) - c.stress(1, 1));
    const double radius = std::hypot(half, c.stress(0, 1));
    c.s1 = mean + radius;
    c.s2 = mean - radius;
    c.angle_degrees = 0.5 * std::atan2(2 * c.stress(0, 1), c.stress(0, 0) - c.stress(1, 1)) * 180 / M_PI;
    if (c.angle_degrees <= -90) c.angle_degrees += 180;
    c.particles = count[k] / samples;
    out.push_back(c);
  }
  return out;
}

ResultTable StressFieldProbe::results() const {
  std::size_t columns = 0;
  const std::vector<StressCell> grid = cells(columns);
  ResultTable t{{"x", "y", "sxx", "sxy", "syy", "s1", "s2", "angle", "particles"}, std::vector<std::vector<double>>(9)};
  for (const StressCell& c : grid) {
    const double row[] = {c.centre.x(), c.centre.y(), c.stress(0, 0), c.stress(0, 1), c.stress(1, 1),
                          c.s1,         c.s2,         c.angle_degrees, c.particles};
    for (std::size_t k = 0; k < 9; ++k) t.columns[k].push_back(row[k]);
  }
  return t;
}

void StressFieldProbe::finish(const World& w) { write_table_csv(w.output_dir + "/" + p_.file, results()); }

}  // namespace polydem
