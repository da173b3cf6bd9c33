// source file: the discs a CSV file lists, exactly (round-trip digits), or a message naming the
// file, the line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/case_run.hpp"

namespace polydem {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_dir("file_source") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& csv) {
  try {
    test::run_case("source file path " + write("bad.csv", csv) + "\n");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FileSource, LoadsEveryColumnExactly) {
  const std::string path = write("p.csv",
                                 "id,x,y,vx,vy,omega,radius,density\n"
                                 "0,0.1,0.2,1.5,-0.25,3,0.004,1000\n"
                                 "1,0.30000000000000004,0.2,0,0,0,0.005,2000\n");
  auto run = test::run_case("source file path " + path + "\n");
  const ParticleStore& b = run->world().bodies;
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.position[0], Vec2(0.1, 0.2));
  EXPECT_EQ(b.velocity[0], Vec2(1.5, -0.25));
  EXPECT_EQ(b.omega[0], 3);
  EXPECT_EQ(b.position[1].x(), 0.30000000000000004);
  EXPECT_DOUBLE_EQ(b.mass[0], 1000 * M_PI * 0.004 * 0.004);
  EXPECT_DOUBLE_EQ(b.mass[1], 2000 * M_PI * 0.005 * 0.005);
  EXPECT_DOUBLE_EQ(b.inertia[1], 0.5 * b.mass[1] * 0.005 * 0.005);
}

TEST(FileSource, SaysWhatIsWrongAndWhere) {
  EXPECT_NE(error_of("x,y\n0,0\n").find("no column 'radius'"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius\n0,0,0.01\n0,zero,0.01\n").find(":3: 'zero' in column y"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius,corners\n0,0,0.01,7\n").find("polygon"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius\n0,0,-1\n").find("radius must be positive"), std::string::npos);
}

}  // namespace
}  // namespace polydem
