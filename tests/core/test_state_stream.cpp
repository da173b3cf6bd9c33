// The checkpoint stream: values come back bit for bit, and every way of misreading it (a block
// of another name, bytes left over, data cut short) is an error that says where.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/rng.hpp"
#include "core/state_stream.hpp"

namespace polydem {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(StateStream, ValuesComeBackBitForBit) {
  const double specials[] = {-0.0, 0.1, std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::infinity(), std::nan("0x7ab")};
  StateWriter out;
  for (double d : specials) out.put(d);
  out.put<std::int64_t>(-42);
  out.put(std::string("a\0b", 3));
  out.put(std::vector<Vec2>{{1.5, -2.25}, {std::nextafter(1.0, 2.0), 3}});
  out.put(std::vector<std::array<double, 4>>{{1, 2, 3, 4}});
  out.put(std::vector<std::string>{"x", ""});
  StateReader in(out.bytes(), "test");
  for (double d : specials) EXPECT_TRUE(same_bits(in.get<double>(), d));
  EXPECT_EQ(in.get<std::int64_t>(), -42);
  EXPECT_EQ(in.get_string(), std::string("a\0b", 3));
  std::vector<Vec2> v;
  in.get(v);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], Vec2(1.5, -2.25));
  EXPECT_TRUE(same_bits(v[1].x(), std::nextafter(1.0, 2.0)));
  std::vector<std::array<double, 4>> a;
  in.get(a);
  EXPECT_EQ(a.at(0)[3], 4);
  std::vector<std::string> s;
  in.get(s);
  EXPECT_EQ(s, (std::vector<std::string>{"x", ""}));
  EXPECT_TRUE(in.at_end());
}

TEST(StateStream, BlocksCatchMisreadsByName) {
  StateWriter out;
  std::size_t h = out.begin_block("probe base_pressure");
  out.put(1.0);
  out.put(2.0);
  out.end_block(h);
  {
    StateReader in(out.bytes(), "file.ckpt");
    StateReader b = in.block("probe base_pressure");
    b.get<double>();
    try {
      b.expect_end();
      FAIL() << "a block read only in part must be an error";
    } catch (const StateError& e) {
      EXPECT_NE(std::string(e.what()).find("probe base_pressure"), std::string::npos) << e.what();
    }
  }
  StateReader in(out.bytes(), "file.ckpt");
  EXPECT_THROW(in.block("output vtk"), StateError);
  const std::string cut = out.bytes().substr(0, out.bytes().size() - 3);
  StateReader short_in(cut, "file.ckpt");
  EXPECT_THROW(short_in.block("probe base_pressure"), StateError);
}

TEST(StateStream, LengthsBeyondTheDataAreRefusedNotAllocated) {
  StateWriter out;
  out.put<std::uint64_t>(~0ull >> 4);  // a damaged length
  StateReader in(out.bytes(), "x");
  std::vector<double> v;
  EXPECT_THROW(in.get(v), StateError);
}

TEST(Rng, RestoredStreamDrawsWhatTheSavedOneWould) {
  Rng original(7);
  for (int k = 0; k < 1000; ++k) original.uniform();
  Rng restored(1);
  restored.set_state(original.state());
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(same_bits(restored.uniform(), original.uniform())) << k;
  EXPECT_THROW(restored.set_state("not a state"), std::runtime_error);
}

}  // namespace
}  // namespace polydem
