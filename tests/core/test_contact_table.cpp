// ContactTable: history survives for pairs that stay, new pairs start fresh, records stay in
// canonical (i, j) order, and the per-body index lists each body's contacts in that order.
#include "core/contact_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

namespace polydem {
namespace {

PairList pairs(std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> list) {
  PairList out;
  for (auto [i, j] : list) out.push_back({i, j});
  return out;
}

// Marks a record with history a fresh one cannot have.
void stamp(Contact& c, double v) {
  c.tangential_spring = v;
  c.old_area = 10 * v;
  c.feature_i = static_cast<std::int32_t>(v);
  c.touching = true;
}

void expect_fresh(const Contact& c) {
  EXPECT_EQ(c.tangential_spring, 0) << c.i << "," << c.j;
  EXPECT_EQ(c.old_area, 0) << c.i << "," << c.j;
  EXPECT_EQ(c.feature_i, -1);
  EXPECT_EQ(c.feature_j, -1);
  EXPECT_FALSE(c.touching);
}

void expect_pairs(const ContactTable& t, const PairList& expected) {
  ASSERT_EQ(t.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(t.records()[k].i, expected[k].i) << "record " << k;
    EXPECT_EQ(t.records()[k].j, expected[k].j) << "record " << k;
  }
}

TEST(ContactTable, StartsEmptyAndFillsFresh) {
  ContactTable t;
  EXPECT_EQ(t.size(), 0u);
  const PairList p = pairs({{0, 1}, {0, 3}, {2, 3}});
  t.update(p);
  expect_pairs(t, p);
  for (const Contact& c : t.records()) expect_fresh(c);
}

TEST(ContactTable, KeepsHistoryOfPairsThatRemain) {
  ContactTable t;
  t.update(pairs({{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  for (Contact& c : t.records()) stamp(c, 1 + c.i * 10 + c.j);

  // (0,3) and (2,3) leave, (0,2) and (3,4) arrive; (0,1) and (1,2) stay.
  const PairList next = pairs({{0, 1}, {0, 2}, {1, 2}, {3, 4}});
  t.update(next);
  expect_pairs(t, next);
  const auto& r = t.records();
  EXPECT_EQ(r[0].tangential_spring, 2);  // (0,1): 1 + 0 + 1
  EXPECT_EQ(r[0].old_area, 20);
  EXPECT_EQ(r[0].feature_i, 2);
  EXPECT_EQ(r[2].tangential_spring, 13);  // (1,2): 1 + 10 + 2
  EXPECT_EQ(r[2].old_area, 130);
  expect_fresh(r[1]);
  expect_fresh(r[3]);
}

TEST(ContactTable, DroppedPairComingBackStartsFresh) {
  ContactTable t;
  t.update(pairs({{0, 1}}));
  stamp(t.records()[0], 5);
  t.update(pairs({}));
  EXPECT_EQ(t.size(), 0u);
  t.update(pairs({{0, 1}}));
  ASSERT_EQ(t.size(), 1u);
  expect_fresh(t.records()[0]);
}

TEST(ContactTable, SamePairsKeepEverything) {
  ContactTable t;
  const PairList p = pairs({{1, 2}, {1, 5}, {4, 9}});
  t.update(p);
  for (Contact& c : t.records()) stamp(c, c.j);
  t.update(p);
  t.update(p);
  expect_pairs(t, p);
  for (const Contact& c : t.records()) {
    EXPECT_EQ(c.tangential_spring, double(c.j));
    EXPECT_EQ(c.old_area, 10.0 * c.j);
  }
}

TEST(ContactTable, SameFirstBodyDifferentSecond) {
  // Ordering by (i, j): (2,7) must not be mistaken for (2,5) while merging.
  ContactTable t;
  t.update(pairs({{2, 5}, {2, 7}, {3, 4}}));
  for (Contact& c : t.records()) stamp(c, c.j);
  t.update(pairs({{2, 6}, {2, 7}, {3, 5}}));
  const auto& r = t.records();
  ASSERT_EQ(r.size(), 3u);
  expect_fresh(r[0]);
  EXPECT_EQ(r[1].old_area, 70);
  expect_fresh(r[2]);
}

// A body's contacts in canonical order, as (record, +1 if the body is j / -1 if i): the index's
// records it is j in, then the records from records_from(b) on.
std::vector<std::pair<std::uint32_t, int>> contacts_of(const ContactTable& t, std::uint32_t b) {
  std::vector<std::pair<std::uint32_t, int>> got;
  for (const std::uint32_t* k = t.as_j_begin(b); k != t.as_j_end(b); ++k) got.push_back({*k, +1});
  for (std::size_t k = t.records_from(b); k < t.records_from(b + 1); ++k)
    got.push_back({static_cast<std::uint32_t>(k), -1});
  return got;
}

TEST(ContactTable, IndexBodiesCanonicalOrderAndSigns) {
  ContactTable t;
  t.update(pairs({{0, 1}, {0, 2}, {1, 2}, {1, 4}, {2, 3}}));
  t.index_bodies(6);  // body 5 has no contacts
  using List = std::vector<std::pair<std::uint32_t, int>>;
  EXPECT_EQ(contacts_of(t, 0), (List{{0, -1}, {1, -1}}));
  EXPECT_EQ(contacts_of(t, 1), (List{{0, +1}, {2, -1}, {3, -1}}));
  EXPECT_EQ(contacts_of(t, 2), (List{{1, +1}, {2, +1}, {4, -1}}));
  EXPECT_EQ(contacts_of(t, 3), (List{{4, +1}}));
  EXPECT_EQ(contacts_of(t, 4), (List{{3, +1}}));
  EXPECT_TRUE(contacts_of(t, 5).empty());
  // The records each body has with bodies after it: from the first whose i is that body.
  const std::size_t from[] = {0, 2, 4, 5, 5, 5, 5};
  for (std::size_t b = 0; b <= 6; ++b) EXPECT_EQ(t.records_from(b), from[b]) << "body " << b;
}

TEST(ContactTable, IndexBodiesAfterShrinking) {
  // The index is rebuilt, not appended to: stale entries from a larger table must go.
  ContactTable t;
  t.update(pairs({{0, 1}, {0, 2}, {1, 2}}));
  t.index_bodies(3);
  t.update(pairs({{1, 2}}));
  t.index_bodies(3);
  using List = std::vector<std::pair<std::uint32_t, int>>;
  EXPECT_TRUE(contacts_of(t, 0).empty());
  EXPECT_EQ(contacts_of(t, 1), (List{{0, -1}}));
  EXPECT_EQ(contacts_of(t, 2), (List{{0, +1}}));
}

// A reorder of the bodies (ParticleStore::permute's map): every record keeps its history as
// seen from its new first body, the records are in canonical order again, and each body's
// contacts are listed under its new index.
TEST(ContactTable, RemapWithAPermutationTurnsRecordsRound) {
  ContactTable t;
  t.update(pairs({{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
  for (std::size_t k = 0; k < t.size(); ++k) {
    Contact& c = t.records()[k];
    stamp(c, 1 + c.i * 10 + c.j);
    c.feature_j = static_cast<std::int8_t>(2 + c.j);
    c.normal = Vec2(0.6, 0.8);
    c.point = Vec2(c.i, c.j);
    c.distance = -0.01 * (1 + c.j);
    c.crossing = CrossingEdges{1, 2, 3, 4};
    t.loads()[k] = ContactLoad{Vec2(1 + k, -2.0), 10.0 + k, 20.0 + k};
  }
  const std::vector<Contact> before = t.records();
  const std::vector<ContactLoad> loads_before = t.loads();
  // Old body 0 becomes 3, 1 becomes 0, 2 stays, 3 becomes 1.
  const std::vector<std::uint32_t> old_to_new{3, 0, 2, 1};
  t.remap(old_to_new);
  expect_pairs(t, pairs({{0, 2}, {0, 3}, {1, 2}, {1, 3}}));
  // Each new record against the old one it came from.
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Contact& c = t.records()[k];
    const ContactLoad& l = t.loads()[k];
    std::size_t from = before.size();
    for (std::size_t o = 0; o < before.size(); ++o)
      if (std::minmax(old_to_new[before[o].i], old_to_new[before[o].j]) == std::minmax(c.i, c.j)) from = o;
    ASSERT_LT(from, before.size());
    const Contact& o = before[from];
    const bool turned = old_to_new[o.i] > old_to_new[o.j];
    EXPECT_EQ(c.point, o.point);
    EXPECT_EQ(c.distance, o.distance);
    EXPECT_EQ(c.old_area, o.old_area);
    EXPECT_EQ(c.touching, o.touching);
    if (turned) {
      EXPECT_EQ(c.feature_i, o.feature_j);
      EXPECT_EQ(c.feature_j, o.feature_i);
      EXPECT_EQ(c.normal, -o.normal);
      // The spring as a vector, its stretch along perp(normal), turns round with the normal.
      EXPECT_EQ(c.tangential_spring * perp(c.normal), -(o.tangential_spring * perp(o.normal)));
      EXPECT_EQ(c.crossing.a_in, CrossingEdges::kUnknown);
      EXPECT_EQ(l.force, -loads_before[from].force);
      EXPECT_EQ(l.torque_i, loads_before[from].torque_j);
      EXPECT_EQ(l.torque_j, loads_before[from].torque_i);
    } else {
      EXPECT_EQ(c.feature_i, o.feature_i);
      EXPECT_EQ(c.normal, o.normal);
      EXPECT_EQ(c.tangential_spring, o.tangential_spring);
      EXPECT_EQ(c.crossing.b_out, 4);
      EXPECT_EQ(l.force, loads_before[from].force);
      EXPECT_EQ(l.torque_i, loads_before[from].torque_i);
    }
  }
  // (0,1) -> (3,0) and (0,3) -> (3,1) turned round; (1,2) -> (0,2) and (2,3) -> (2,1): one each.
  t.index_bodies(4);
  EXPECT_EQ(contacts_of(t, 0).size(), 2u);
  EXPECT_EQ(contacts_of(t, 3).size(), 2u);
  EXPECT_EQ(t.records_from(1), 2u);
}

// Many random updates against a std::map model: same pairs in the same order, same history,
// and a per-body index that matches a brute-force scan.
TEST(ContactTable, RandomUpdatesMatchAMapModel) {
  constexpr std::uint32_t kBodies = 25;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0, 1);
  struct History {
    double spring;
    double area;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, History> model;
  ContactTable t;
  double next_stamp = 1;

  for (int round = 0; round < 300; ++round) {
    // Each pair is present with a probability that drifts, so the table grows and shrinks,
    // and most pairs of the last round stay (as they do between steps).
    const double keep = 0.8 + 0.2 * unit(rng), add = 0.05 + 0.2 * unit(rng) * (round % 7 == 0 ? 3 : 1);
    PairList next;
    for (std::uint32_t i = 0; i < kBodies; ++i)
      for (std::uint32_t j = i + 1; j < kBodies; ++j) {
        const bool was = model.count({i, j}) != 0;
        if (unit(rng) < (was ? keep : add)) next.push_back({i, j});
      }
    if (round % 50 == 49) next.clear();  // now and then, everything leaves at once

    std::map<std::pair<std::uint32_t, std::uint32_t>, History> updated;
    for (const Pair& p : next) {
      auto it = model.find({p.i, p.j});
      updated[{p.i, p.j}] = it != model.end() ? it->second : History{0.0, 0.0};
    }
    model.swap(updated);
    t.update(next);

    ASSERT_EQ(t.size(), model.size()) << "round " << round;
    std::size_t k = 0;
    for (const auto& [key, h] : model) {
      const Contact& c = t.records()[k++];
      ASSERT_EQ(c.i, key.first) << "round " << round;
      ASSERT_EQ(c.j, key.second) << "round " << round;
      ASSERT_EQ(c.tangential_spring, h.spring) << "round " << round << " pair " << c.i << "," << c.j;
      ASSERT_EQ(c.old_area, h.area) << "round " << round << " pair " << c.i << "," << c.j;
    }

    // A force law writes new history into some records.
    k = 0;
    for (auto& [key, h] : model) {
      Contact& c = t.records()[k++];
      if (unit(rng) < 0.5) {
        h = {next_stamp, 2 * next_stamp};
        c.tangential_spring = h.spring;
        c.old_area = h.area;
        next_stamp += 1;
      }
    }

    t.index_bodies(kBodies);
    for (std::uint32_t b = 0; b < kBodies; ++b) {
      std::vector<std::pair<std::uint32_t, int>> expected;
      for (std::uint32_t m = 0; m < t.size(); ++m) {
        if (t.records()[m].i == b) expected.push_back({m, -1});
        if (t.records()[m].j == b) expected.push_back({m, +1});
      }
      ASSERT_EQ(contacts_of(t, b), expected) << "round " << round << " body " << b;
    }
  }
  EXPECT_GT(next_stamp, 1000);  // the rounds really carried history
}

}  // namespace
}  // namespace polydem
