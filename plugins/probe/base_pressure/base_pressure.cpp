#include "base_pressure.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/memory_estimate.hpp"
#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "io/result_table_csv.hpp"

namespace polydem {

void BasePressureProbe::lay_out_bins(const World& w, std::size_t floor) {
  double lo = p_.xlo.value_or(0), hi = p_.xhi.value_or(0);
  if (!p_.xlo || !p_.xhi) {
    // The floor's extent, from its corners.
    const Shape& s = w.shapes[w.bodies.shape[floor]];
    double min_x = w.bodies.position[floor].x(), max_x = min_x;
    const double c = std::cos(w.bodies.angle[floor]), sn = std::sin(w.bodies.angle[floor]);
    for (const Vec2& v : s.vertices) {
      const double x = w.bodies.position[floor].x() + rotate(v, c, sn).x();
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
    }
    if (!p_.xlo) lo = min_x;
    if (!p_.xhi) hi = max_x;
  }
  double bin = 0;
  if (p_.bin) {
    bin = *p_.bin;
  } else {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < w.bodies.size(); ++i)
      if (!w.bodies.fixed(i)) sum += 2 * w.bodies.radius[i], ++n;
    if (n == 0) return;  // no particles yet: decide when there are
    bin = 2 * sum / static_cast<double>(n);
  }
  const double count = std::max(1.0, std::ceil((hi - lo) / bin));
  std::ostringstream what;
  what << count << " bins of " << bin << " m over the floor's " << hi - lo << " m, " << p_.window << " samples of them,";
  // Each sample holds a load and a count per bin.
  refuse_oversized_grid("probe base_pressure: " + what.str(), count * 2 * sizeof(double) * static_cast<double>(p_.window),
                        "raise 'bin' (default: about two particle diameters)");
  bins_ = static_cast<std::size_t>(count);
  lo_ = lo;
  bin_ = bin;
}

void BasePressureProbe::observe(const World& w) {
  if (!observes_at(w.step)) return;
  const ParticleStore& b = w.bodies;
  std::size_t floor = b.size();
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.id[i] == p_.floor && b.fixed(i)) floor = i;
  if (floor == b.size())
    throw std::runtime_error("probe base_pressure: no fixed body with id " + std::to_string(p_.floor) +
                             " (the floor); give 'floor ID' (walls have ids -1, -2, ... in creation order)");
  if (bins_ == 0) lay_out_bins(w, floor);
  if (bins_ == 0) return;
  Sample s{std::vector<double>(bins_, 0.0), std::vector<double>(bins_, 0.0)};
  for (std::size_t r = 0; r < w.contacts.size(); ++r) {
    const Contact& c = w.contacts.records()[r];
    if (!c.touching || (c.i != floor && c.j != floor)) continue;
    // The force the floor receives; pressing down on it is positive pressure.
    const Vec2& force = w.contacts.loads()[r].force;
    const Vec2 on_floor = c.j == floor ? force : Vec2(-force);
    const double k = std::floor((c.point.x() - lo_) / bin_);
    if (k < 0 || k >= static_cast<double>(bins_)) continue;
    s.force[static_cast<std::size_t>(k)] += -on_floor.y();
    s.contacts[static_cast<std::size_t>(k)] += 1;
  }
  samples_.push_back(std::move(s));
  while (samples_.size() > p_.window) samples_.pop_front();
}

void BasePressureProbe::save_state(StateWriter& out) const {
  out.put(lo_);
  out.put(bin_);
  out.put<std::uint64_t>(bins_);
  out.put<std::uint64_t>(samples_.size());
  for (const Sample& s : samples_) {
    out.put(s.force);
    out.put(s.contacts);
  }
}

void BasePressureProbe::load_state(StateReader& in, const World&) {
  in.get(lo_);
  in.get(bin_);
  bins_ = in.get<std::uint64_t>();
  samples_.resize(in.get<std::uint64_t>());
  for (Sample& s : samples_) {
    in.get(s.force);
    in.get(s.contacts);
  }
}

std::vector<double> BasePressureProbe::centres() const {
  std::vector<double> x;
  for (std::size_t k = 0; k < bins_; ++k) x.push_back(lo_ + (static_cast<double>(k) + 0.5) * bin_);
  return x;
}

std::vector<double> BasePressureProbe::pressure() const {
  std::vector<double> p(bins_, 0.0);
  for (const Sample& s : samples_)
    for (std::size_t k = 0; k < bins_; ++k) p[k] += s.force[k];
  for (double& v : p) v /= static_cast<double>(std::max<std::size_t>(1, samples_.size())) * bin_;
  return p;
}

std::vector<double> BasePressureProbe::contact_counts() const {
  std::vector<double> n(bins_, 0.0);
  for (const Sample& s : samples_)
    for (std::size_t k = 0; k < bins_; ++k) n[k] += s.contacts[k];
  for (double& v : n) v /= static_cast<double>(std::max<std::size_t>(1, samples_.size()));
  return n;
}

ResultTable BasePressureProbe::results() const {
  return {{"x", "p", "contacts"}, {centres(), pressure(), contact_counts()}};
}

void BasePressureProbe::finish(const World& w) { write_table_csv(w.output_dir + "/" + p_.file, results()); }

}  // namespace polydem
