#include "point_source.hpp"

#include <cmath>
#include <stdexcept>
#include <sstream>
#include <string>

#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "core/world_state.hpp"
#include "source/common/placement.hpp"

namespace polydem {

PointSource::PointSource(const PointSourceParameters& p) : p_(p), rng_(p.mix.seed) {}

void PointSource::draw(Rng& rng, std::size_t& size_class, double& radius, Shape& shape) const {
  size_class = p_.mix.draw_class(rng);
  radius = p_.mix.radii[size_class];
  shape = make_shape(p_.mix.shape, radius, rng);
}

void PointSource::insert(World& world) {
  // At most a few tries a step: a blocked spot is retried on the next step, not hunted for.
  constexpr int kTries = 8;
  while (inserted_ < p_.count) {
    const double due = p_.start + static_cast<double>(inserted_) / p_.rate;
    if (world.time < due) return;
    if (!drawn_) {
      draw(rng_, class_, radius_, shape_);
      drawn_ = true;
    }
    bool placed = false;
    int walled = 0;  // tries that a wall blocked, which no later step will clear
    for (int t = 0; t < kTries && !placed; ++t) {
      const Vec2 at = p_.spot + Vec2(rng_.uniform(-p_.spread, p_.spread), rng_.uniform(-p_.spread, p_.spread));
      if (!circle_is_free(world, at, radius_)) {
        walled += circle_hits_a_wall(world, at, radius_);
        continue;
      }
      NewBody body;
      body.shape = world.shapes.add(shape_);
      body.position = at;
      body.angle = p_.mix.shape.kind == ShapeRecipe::Disc ? 0.0 : rng_.uniform(0, 2 * M_PI);
      body.velocity = p_.velocity;
      body.density = p_.mix.density;
      body.size_class = static_cast<std::uint8_t>(class_);
      world.bodies.add(body, world.shapes, world.time);
      placed = true;
    }
    // A spot in a wall or a floor would pour nothing, for ever, without a word.
    if (walled == kTries) {
      std::ostringstream m;
      m << "its spot (" << p_.spot.x() << ", " << p_.spot.y() << ") lies in a wall or floor: a particle of radius "
        << radius_ << " m never fits there; move x, y clear of the walls (by more than the largest radius plus "
        << "'spread')";
      throw std::runtime_error(m.str());
    }
    if (!placed) return;  // the spot is busy: try again next step
    worst_delay_ = std::max(worst_delay_, world.time - due);
    drawn_ = false;
    ++inserted_;
  }
}

void PointSource::save_state(StateWriter& out) const {
  out.put(rng_.state());
  out.put(inserted_);
  out.put(worst_delay_);
  out.put(drawn_);
  out.put<std::uint64_t>(class_);
  out.put(radius_);
  save_shape(shape_, out);  // the particle drawn and still waiting for a free spot
}

void PointSource::load_state(StateReader& in, const World&) {
  rng_.set_state(in.get_string());
  in.get(inserted_);
  in.get(worst_delay_);
  in.get(drawn_);
  class_ = in.get<std::uint64_t>();
  in.get(radius_);
  shape_ = load_shape(in);
}

bool PointSource::plan(const World& world, long long last_step, std::vector<PlannedInsertion>& out) const {
  // insert() replayed on a copy of the random stream, every first try succeeding. The clock is
  // summed step by step exactly as the step loop sums it, so the due test sees the same bits.
  Rng rng = rng_;
  long long inserted = inserted_;
  bool drawn = drawn_;
  std::size_t size_class = class_;
  double radius = radius_;
  Shape shape = shape_;
  double time = world.time;
  for (long long step = world.step; step < last_step && inserted < p_.count; ++step, time += world.dt) {
    while (inserted < p_.count && time >= p_.start + static_cast<double>(inserted) / p_.rate) {
      if (!drawn) draw(rng, size_class, radius, shape);
      PlannedInsertion planned;
      planned.step = step;
      planned.shape = shape;
      planned.body.position = p_.spot + Vec2(rng.uniform(-p_.spread, p_.spread), rng.uniform(-p_.spread, p_.spread));
      planned.body.angle = p_.mix.shape.kind == ShapeRecipe::Disc ? 0.0 : rng.uniform(0, 2 * M_PI);
      planned.body.velocity = p_.velocity;
      planned.body.density = p_.mix.density;
      planned.body.size_class = static_cast<std::uint8_t>(size_class);
      out.push_back(std::move(planned));
      drawn = false;
      ++inserted;
    }
  }
  return true;
}

}  // namespace polydem
