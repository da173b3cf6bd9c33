// The world's part of a checkpoint, checked field by field against the world it was taken of,
// and by what a restored store does next (the ids it hands out, the versions it reports).
#include <gtest/gtest.h>

#include <cstring>

#include "core/world_state.hpp"
#include "support/case_run.hpp"

namespace polydem {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

World sample_world() {
  World w;
  w.gravity = Vec2(0.5, -9.81);
  w.dt = 2e-5;
  w.time = 0.1 + 0.2;  // not a round number
  w.step = 15000;
  NewBody wall;
  wall.shape = w.shapes.add(make_polygon({{-1, -0.1}, {1, -0.1}, {1, 0}, {-1, 0}}));
  wall.fixed = true;
  w.bodies.add(wall, w.shapes, 0);
  for (int k = 0; k < 6; ++k) {
    const std::size_t i = test::add_disc(w, 0.01 + 0.001 * (k % 2), Vec2(0.03 * k, 0.02), Vec2(k, -k), 0.5 * k);
    w.bodies.position_derivatives[i][2] = Vec2(1e-3 * k, 7);
    w.bodies.angle_derivatives[i][3] = -3.0 * k;
    w.bodies.size_class[i] = static_cast<std::uint8_t>(k % 2);
    w.bodies.pour_time[i] = 0.01 * k;
    w.bodies.force[i] = Vec2(k, 1.0 / 3);
  }
  std::vector<char> doomed(w.bodies.size(), 0);
  doomed[3] = 1;  // a removal: indices shift, ids stay, versions move
  w.remove_bodies(doomed);
  w.contacts.update({{0, 1}, {1, 2}, {2, 4}});
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    Contact& c = w.contacts.records()[k];
    c.touching = c.i != 2;
    c.distance = -1e-4 * c.j;
    c.normal = Vec2(0.6, 0.8);
    c.point = Vec2(c.i, c.j);
    c.feature_i = 3;
    c.feature_j = static_cast<std::int32_t>(c.j);
    c.tangential_spring = -2e-6;
    c.old_area = 1.0 / 7;
    w.contacts.loads()[k] = {Vec2(2.0, 3.0 + static_cast<double>(k)), -1, 1.0 / 9};
  }
  return w;
}

TEST(WorldState, EveryBodyArrayAndCounterRoundTrips) {
  const World w = sample_world();
  StateWriter out;
  save_world(w, out);
  World r;
  StateReader in(out.bytes(), "test");
  load_world(in, r);
  EXPECT_TRUE(in.at_end());
  const ParticleStore &a = w.bodies, &b = r.bodies;
  EXPECT_TRUE(same_bytes(a.position, b.position));
  EXPECT_TRUE(same_bytes(a.velocity, b.velocity));
  EXPECT_TRUE(same_bytes(a.force, b.force));
  EXPECT_TRUE(same_bytes(a.angle, b.angle));
  EXPECT_TRUE(same_bytes(a.omega, b.omega));
  EXPECT_TRUE(same_bytes(a.torque, b.torque));
  EXPECT_TRUE(same_bytes(a.inv_mass, b.inv_mass));
  EXPECT_TRUE(same_bytes(a.inv_inertia, b.inv_inertia));
  EXPECT_TRUE(same_bytes(a.mass, b.mass));  // +inf for the wall
  EXPECT_TRUE(same_bytes(a.inertia, b.inertia));
  EXPECT_TRUE(same_bytes(a.radius, b.radius));
  EXPECT_TRUE(same_bytes(a.shape, b.shape));
  EXPECT_TRUE(same_bytes(a.flags, b.flags));
  EXPECT_TRUE(same_bytes(a.position_derivatives, b.position_derivatives));
  EXPECT_TRUE(same_bytes(a.angle_derivatives, b.angle_derivatives));
  EXPECT_TRUE(same_bytes(a.id, b.id));
  EXPECT_TRUE(same_bytes(a.pour_time, b.pour_time));
  EXPECT_TRUE(same_bytes(a.size_class, b.size_class));
  EXPECT_EQ(b.mobile_count(), 5u);
  EXPECT_EQ(b.layout_version(), a.layout_version());
  EXPECT_EQ(b.renumber_version(), a.renumber_version());
  // Ids are never reused: the restored store goes on from 6 and -2 as the original does.
  World& rw = r;
  World copy = sample_world();
  EXPECT_EQ(rw.bodies.id[test::add_disc(rw, 0.01, Vec2(1, 1))], 6);
  EXPECT_EQ(copy.bodies.id[test::add_disc(copy, 0.01, Vec2(1, 1))], 6);
  NewBody wall;
  wall.shape = 0;
  wall.fixed = true;
  EXPECT_EQ(rw.bodies.id[rw.bodies.add(wall, rw.shapes, 0)], -2);
  // Clock and gravity to the bit.
  EXPECT_EQ(r.time, w.time);
  EXPECT_EQ(r.step, w.step);
  EXPECT_EQ(r.dt, w.dt);
  EXPECT_EQ(r.gravity, w.gravity);
  EXPECT_EQ(r.removed_particles, 1u);
}

TEST(WorldState, ShapesKeepTheirIndicesAndContactsEveryField) {
  const World w = sample_world();
  StateWriter out;
  save_world(w, out);
  World r;
  StateReader in(out.bytes(), "test");
  load_world(in, r);
  ASSERT_EQ(r.shapes.size(), w.shapes.size());
  for (std::uint32_t k = 0; k < w.shapes.size(); ++k) {
    EXPECT_EQ(r.shapes[k].kind, w.shapes[k].kind);
    EXPECT_EQ(r.shapes[k].radius, w.shapes[k].radius);
    EXPECT_EQ(r.shapes[k].second_moment, w.shapes[k].second_moment);
    EXPECT_EQ(r.shapes[k].vertices, w.shapes[k].vertices);
    EXPECT_EQ(r.shapes[k].edge_normals, w.shapes[k].edge_normals);
  }
  // The library still finds equal shapes: a source adding one again gets the old index.
  EXPECT_EQ(r.shapes.add(make_disc(0.011)), w.bodies.shape[2]);
  ASSERT_EQ(r.contacts.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const Contact &a = w.contacts.records()[k], &b = r.contacts.records()[k];
    const ContactLoad &la = w.contacts.loads()[k], &lb = r.contacts.loads()[k];
    EXPECT_EQ(std::memcmp(&a.i, &b.i, sizeof a.i), 0);
    EXPECT_EQ(b.j, a.j);
    EXPECT_EQ(b.touching, a.touching);
    EXPECT_EQ(b.distance, a.distance);
    EXPECT_EQ(b.normal, a.normal);
    EXPECT_EQ(b.point, a.point);
    EXPECT_EQ(b.feature_i, a.feature_i);
    EXPECT_EQ(b.feature_j, a.feature_j);
    EXPECT_EQ(b.tangential_spring, a.tangential_spring);
    EXPECT_EQ(b.old_area, a.old_area);
    EXPECT_EQ(lb.force, la.force);
    EXPECT_EQ(lb.torque_i, la.torque_i);
    EXPECT_EQ(lb.torque_j, la.torque_j);
  }
}

TEST(WorldState, AClosestCornerOutOfRangeIsRefused) {
  // The record keeps a corner index in a byte, the file in four: a corrupt index beyond any
  // polygon's corners must not be cut down to a byte and used.
  World w = sample_world();
  w.contacts.records()[0].feature_i = kMaxPolygonCorners;
  StateWriter out;
  save_world(w, out);
  World r;
  StateReader in(out.bytes(), "test");
  try {
    load_world(in, r);
    ADD_FAILURE() << "a corner index of " << kMaxPolygonCorners << " was taken";
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find("closest corner is out of range"), std::string::npos) << e.what();
  }
  w.contacts.records()[0].feature_i = kMaxPolygonCorners - 1;  // the last corner is fine
  StateWriter fine;
  save_world(w, fine);
  World ok;
  StateReader again(fine.bytes(), "test");
  EXPECT_NO_THROW(load_world(again, ok));
  EXPECT_EQ(ok.contacts.records()[0].feature_i, kMaxPolygonCorners - 1);
}

TEST(WorldState, AContactOutsideTheStoreIsRefused) {
  World w = sample_world();
  w.contacts.records().push_back(Contact{});
  w.contacts.loads().push_back(ContactLoad{});
  w.contacts.records().back().i = 1;
  w.contacts.records().back().j = 99;
  StateWriter out;
  save_world(w, out);
  World r;
  StateReader in(out.bytes(), "test");
  EXPECT_THROW(load_world(in, r), StateError);
}

}  // namespace
}  // namespace polydem
