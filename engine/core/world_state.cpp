#include "world_state.hpp"

#include <stdexcept>

namespace polydem {

void save_shape(const Shape& s, StateWriter& out) {
  out.put(s.kind);
  out.put(s.radius);
  out.put(s.area);
  out.put(s.second_moment);
  out.put(s.vertices);
  out.put(s.edge_normals);
}

Shape load_shape(StateReader& in) {
  Shape s;
  in.get(s.kind);
  in.get(s.radius);
  in.get(s.area);
  in.get(s.second_moment);
  in.get(s.vertices);
  in.get(s.edge_normals);
  return s;
}

void save_shapes(const ShapeLibrary& shapes, StateWriter& out) {
  const std::size_t h = out.begin_block("shapes");
  out.put<std::uint64_t>(shapes.size());
  for (std::uint32_t k = 0; k < shapes.size(); ++k) save_shape(shapes[k], out);
  out.end_block(h);
}

void load_shapes(StateReader& outer, ShapeLibrary& shapes) {
  StateReader in = outer.block("shapes");
  if (shapes.size() != 0) throw StateError(in.what() + ": the shape library is not empty");
  const auto n = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    Shape s = load_shape(in);
    // Stored shapes are distinct, so adding them in order gives each its old index back.
    if (shapes.add(std::move(s)) != k) throw StateError(in.what() + ": shape " + std::to_string(k) + " repeats an earlier one");
  }
  in.expect_end();
}

void save_bodies(const ParticleStore& b, StateWriter& out) {
  const std::size_t h = out.begin_block("bodies");
  out.put(b.counters());
  b.for_each_array([&](const auto& v) { out.put(v); });
  out.end_block(h);
}

void load_bodies(StateReader& outer, ParticleStore& b) {
  StateReader in = outer.block("bodies");
  b.restore_counters(in.get<ParticleStore::Counters>());
  b.for_each_array([&](auto& v) { in.get(v); });
  in.expect_end();
  const std::size_t n = b.position.size();
  bool same_length = true;
  b.for_each_array([&](const auto& v) { same_length = same_length && v.size() == n; });
  if (!same_length) throw StateError(in.what() + ": the body arrays differ in length");
}

void save_contacts(const ContactTable& contacts, StateWriter& out) {
  if (contacts.loads().size() != contacts.size()) throw std::logic_error("save_contacts: one load per record expected");
  const std::size_t h = out.begin_block("contacts");
  out.put<std::uint64_t>(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts.records()[k];
    const ContactLoad& load = contacts.loads()[k];
    out.put(c.i);
    out.put(c.j);
    out.put(c.touching);
    out.put(c.distance);
    out.put(c.normal);
    out.put(c.point);
    out.put<std::int32_t>(c.feature_i);  // four bytes in the file (the format kept), one in the record
    out.put<std::int32_t>(c.feature_j);
    out.put(c.tangential_spring);
    out.put(c.old_area);
    out.put(load.force);
    out.put(load.torque_i);
    out.put(load.torque_j);
  }
  out.end_block(h);
}

namespace {

// A closest-feature index: -1 (none yet) or a corner.
std::int8_t feature(StateReader& in) {
  const auto k = in.get<std::int32_t>();
  if (k < -1 || k >= kMaxPolygonCorners) throw StateError(in.what() + ": a contact's closest corner is out of range");
  return static_cast<std::int8_t>(k);
}

}  // namespace

void load_contacts(StateReader& outer, ContactTable& contacts) {
  StateReader in = outer.block("contacts");
  std::vector<Contact> records(in.get<std::uint64_t>());
  std::vector<ContactLoad> loads(records.size());
  for (std::size_t k = 0; k < records.size(); ++k) {
    Contact& c = records[k];
    ContactLoad& load = loads[k];
    in.get(c.i);
    in.get(c.j);
    in.get(c.touching);
    in.get(c.distance);
    in.get(c.normal);
    in.get(c.point);
    c.feature_i = feature(in);
    c.feature_j = feature(in);
    in.get(c.tangential_spring);
    in.get(c.old_area);
    in.get(load.force);
    in.get(load.torque_i);
    in.get(load.torque_j);
  }
  in.expect_end();
  contacts.replace(std::move(records), std::move(loads));
}

void save_world(const World& w, StateWriter& out) {
  const std::size_t h = out.begin_block("world");
  out.put(w.gravity);
  out.put(w.dt);
  out.put(w.time);
  out.put(w.step);
  out.put<std::uint64_t>(w.removed_particles);
  save_shapes(w.shapes, out);
  save_bodies(w.bodies, out);
  save_contacts(w.contacts, out);
  out.end_block(h);
}

void load_world(StateReader& outer, World& w) {
  StateReader in = outer.block("world");
  in.get(w.gravity);
  in.get(w.dt);
  in.get(w.time);
  in.get(w.step);
  w.removed_particles = in.get<std::uint64_t>();
  load_shapes(in, w.shapes);
  load_bodies(in, w.bodies);
  load_contacts(in, w.contacts);
  in.expect_end();
  for (std::size_t i = 0; i < w.bodies.size(); ++i)
    if (w.bodies.shape[i] >= w.shapes.size()) throw StateError(in.what() + ": a body refers to a missing shape");
  for (const Contact& c : w.contacts.records())
    if (c.i >= c.j || c.j >= w.bodies.size()) throw StateError(in.what() + ": a contact refers to a missing body");
}

}  // namespace polydem
