// source file: the discs a CSV file lists, exactly (round-trip digits), or a message naming the
// file, the line and the column.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sim/run_report.hpp"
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

// A spreadsheet's export: CRLF line ends and a UTF-8 byte-order mark. Read as the plain file is.
TEST(FileSource, ReadsCrlfAndAByteOrderMark) {
  const std::string rows = "x,y,radius\r\n0.1,0.2,0.004\r\n0.3,0.2,0.005\r\n";
  for (const std::string& text : {rows, "\xEF\xBB\xBF" + rows}) {
    auto run = test::run_case("source file path " + write("crlf.csv", text) + "\n");
    const ParticleStore& b = run->world().bodies;
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b.position[0].x(), 0.1);  // the first column, whose name follows the mark
    EXPECT_EQ(b.position[1], Vec2(0.3, 0.2));
    EXPECT_EQ(b.radius[1], 0.005);
  }
}

TEST(FileSource, SaysWhatIsWrongAndWhere) {
  EXPECT_NE(error_of("x,y\n0,0\n").find("no column 'radius'"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius\n0,0,0.01\n0,zero,0.01\n").find(":3: 'zero' in column y"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius,corners\n0,0,0.01,7\n").find("no outline file"), std::string::npos);
  EXPECT_NE(error_of("x,y,radius\n0,0,-1\n").find("radius must be positive"), std::string::npos);
}

// The reference is the run that wrote the files: a mixed polygon and disc pile after some steps
// (so angles and velocities are not trivial), written by particles_csv and read back.
TEST(FileSource, ReloadsARunsPolygonsFromTheirOutlines) {
  const std::string dir = test::temp_dir("file_source_polygons");
  auto first = test::run_case(
      "timestep 2e-5\ngravity 0 -9.81\nboundary box xlo 0 xhi 0.2 ylo 0 yhi 0.3\n"
      "source fill_region xlo 0 xhi 0.2 ylo 0 yhi 0.2 count 60 radii 0.008 shape roundish corners 7 seed 3\n"
      "source fill_region xlo 0 xhi 0.2 ylo 0.2 yhi 0.3 count 10 radii 0.006 seed 4\n"
      "broadphase sweep_and_prune\nnarrowphase closest_feature\nforce overlap_area modulus 1e6 damping 0.3 friction 0.5\n"
      "integrator gear order 3\noutput particles_csv\nrun 300\n",
      1, dir);
  first->sim->finish();
  auto second = test::run_case("source file path " + dir + "/particles.csv outlines " + dir + "/outlines.csv density 2500\n");
  const World& a = first->world();
  const World& b = second->world();
  const std::vector<std::size_t> order = mobile_in_id_order(a.bodies);
  ASSERT_EQ(b.bodies.size(), order.size());
  std::size_t polygons = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    const Shape& sa = a.shapes[a.bodies.shape[i]];
    const Shape& sb = b.shapes[b.bodies.shape[k]];
    ASSERT_EQ(sa.kind, sb.kind) << "particle " << k;
    ASSERT_EQ(sa.vertices.size(), sb.vertices.size());
    polygons += sa.kind == ShapeKind::Polygon;
    EXPECT_NEAR((a.bodies.position[i] - b.bodies.position[k]).norm(), 0, 1e-15);
    EXPECT_EQ(a.bodies.angle[i], b.bodies.angle[k]);
    EXPECT_EQ(a.bodies.velocity[i], b.bodies.velocity[k]);
    EXPECT_EQ(a.bodies.omega[i], b.bodies.omega[k]);
    EXPECT_NEAR(sb.area / sa.area, 1, 1e-12);
    EXPECT_NEAR(b.bodies.mass[k] / a.bodies.mass[i], 1, 1e-12);
    EXPECT_NEAR(b.bodies.inertia[k] / a.bodies.inertia[i], 1, 1e-11);
    for (std::size_t v = 0; v < sa.vertices.size(); ++v)
      EXPECT_NEAR((sa.vertices[v] - sb.vertices[v]).norm(), 0, 1e-15) << "particle " << k << " corner " << v;
  }
  EXPECT_EQ(polygons, 60u);
}

TEST(FileSource, NamesTheOutlineThatDoesNotFit) {
  const std::string good = write("o.csv", "id,k,x,y\n7,0,0,0\n7,1,0.01,0\n7,2,0,0.01\n");
  const std::string bad = write("o_bad.csv", "id,k,x,y\n9,0,0,0\n9,2,1,1\n");
  auto error_with_outlines = [&](const std::string& csv, const std::string& outlines) {
    try {
      test::run_case("source file path " + write("p.csv", csv) + " outlines " + outlines + "\n");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_with_outlines("id,x,y,corners\n7,0,0,4\n", good).find("p.csv:2: particle 7 has 3 corners"),
            std::string::npos);
  EXPECT_NE(error_with_outlines("id,x,y,corners\n7,0,0,3\n8,0,0,3\n", good).find("p.csv:3: particle 8 has no outline"),
            std::string::npos);
  EXPECT_NE(error_with_outlines("x,y,corners\n0,0,3\n", good).find("no column 'id'"), std::string::npos);
  EXPECT_NE(error_with_outlines("id,x,y,corners\n9,0,0,2\n", bad).find("o_bad.csv:3: corner 2 of particle 9 out of order"),
            std::string::npos);
}

}  // namespace
}  // namespace polydem
