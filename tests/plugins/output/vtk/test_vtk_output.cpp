// The VTK frames read back with VTK's own XML readers: one polygon cell per particle with the
// right corners and cell data, one line per contact, and .pvd series listing only whole files.
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/case_run.hpp"

namespace polydem {
namespace {

vtkSmartPointer<vtkPolyData> read(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
  return reader->GetOutput();
}

TEST(VtkOutput, FramesReadBackWithTheRightCellsAndData) {
  const std::string dir = test::temp_dir("vtk");
  auto run = test::run_case(R"(timestep 2e-5
gravity 0 -9.81
boundary box xlo 0 xhi 0.1 ylo 0 yhi 0.2
source fill_region xlo 0 xhi 0.1 ylo 0 yhi 0.05 count 20 shape roundish corners 7 radii 0.005 seed 2
source fill_region xlo 0 xhi 0.1 ylo 0.05 yhi 0.1 count 10 radii 0.004 seed 3
force overlap_area
output vtk every 2000
run 12000
)", 1, dir);
  run->sim->finish();
  const World& w = run->world();

  // The series: frames at steps 0, 2000, ..., 12000, each listed file present, nothing half-written.
  std::ifstream pvd(dir + "/particles.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  const std::string collection = text.str();
  std::regex dataset("file=\"([^\"]+)\"");
  std::vector<std::string> files;
  for (auto it = std::sregex_iterator(collection.begin(), collection.end(), dataset); it != std::sregex_iterator(); ++it)
    files.push_back((*it)[1]);
  ASSERT_EQ(files.size(), 7u) << collection;
  EXPECT_EQ(files.back(), "vtk/particles_000012000.vtp");
  for (const auto& f : files) EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/vtk"))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();

  // The last frame against the engine's state.
  auto particles = read(dir + "/" + files.back());
  ASSERT_EQ(particles->GetNumberOfCells(), 30);
  EXPECT_EQ(particles->GetNumberOfPoints(), 20 * 7 + 10 * 24);  // heptagons, discs as 24-gons
  vtkDataArray* ids = particles->GetCellData()->GetArray("id");
  vtkDataArray* pour = particles->GetCellData()->GetArray("pour_time");
  vtkDataArray* velocity = particles->GetCellData()->GetArray("velocity");
  ASSERT_TRUE(ids && pour && velocity);
  for (vtkIdType c = 0; c < 30; ++c) {
    const auto i = static_cast<std::size_t>(ids->GetTuple1(c));  // no walls before: id = index - 3
    std::size_t store = 0;
    while (w.bodies.id[store] != static_cast<std::int64_t>(i)) ++store;
    EXPECT_EQ(velocity->GetComponent(c, 1), w.bodies.velocity[store].y());  // binary: every bit
    EXPECT_EQ(pour->GetTuple1(c), 0.0);
  }
  std::size_t touching = 0;
  for (const Contact& c : w.contacts.records()) touching += c.touching;
  auto contacts = read(dir + "/vtk/contacts_000012000.vtp");
  EXPECT_EQ(contacts->GetNumberOfCells(), static_cast<vtkIdType>(touching));
  EXPECT_GT(touching, 10u);
  ASSERT_NE(contacts->GetCellData()->GetArray("fn"), nullptr);
  for (vtkIdType c = 0; c < contacts->GetNumberOfCells(); ++c)
    EXPECT_GE(contacts->GetCellData()->GetArray("fn")->GetTuple1(c), 0.0);
}

}  // namespace
}  // namespace polydem
