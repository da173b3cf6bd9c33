#include "vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkZLibDataCompressor.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/state_stream.hpp"
#include "core/world.hpp"
#include "io/atomic_file.hpp"
#include "io/particle_tables.hpp"

namespace polydem {
namespace {

constexpr int kDiscSides = 24;

vtkNew<vtkDoubleArray> named_array(const char* name, int components) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

void write_polydata(vtkPolyData* data, const std::string& path) {
  const std::string tmp = temporary_path(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  vtkNew<vtkZLibDataCompressor> compressor;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary
  writer->SetCompressor(compressor);
  // VTK reports a failed write on its own error stream, twenty lines of it, and its return
  // value misses a full disk; its error code does not. The message is ours, once: VTK's own
  // display is off for the process (polydem reports every VTK failure itself).
  vtkObject::GlobalWarningDisplayOff();
  if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError) {
    const std::string why = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    std::remove(tmp.c_str());
    throw std::runtime_error("output vtk: cannot write '" + path + "' (" + why + ")");
  }
  publish_atomically(tmp, path);
}

void write_collection(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const auto& [time, file] : frames)
      out << "    <DataSet timestep=\"" << exact(time) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace

void write_particles_vtp(const World& w, const std::string& path) {
  const ParticleStore& b = w.bodies;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkTypeInt64Array> ids;
  ids->SetName("id");
  auto velocity = named_array("velocity", 3), omega = named_array("omega", 1), force = named_array("force", 3);
  auto pour = named_array("pour_time", 1), area = named_array("area", 1);
  vtkNew<vtkUnsignedCharArray> size_class;
  size_class->SetName("size_class");
  // Cells in id order, the same in every frame whatever order the store keeps (`sort every`).
  for (std::size_t i : mobile_in_id_order(b)) {
    const Shape& s = w.shapes[b.shape[i]];
    const double c = std::cos(b.angle[i]), sn = std::sin(b.angle[i]);
    const int corners = s.kind == ShapeKind::Disc ? kDiscSides : static_cast<int>(s.vertices.size());
    cells->InsertNextCell(corners);
    for (int k = 0; k < corners; ++k) {
      const Vec2 local = s.kind == ShapeKind::Disc
                             ? Vec2(s.radius * std::cos(2 * M_PI * k / kDiscSides), s.radius * std::sin(2 * M_PI * k / kDiscSides))
                             : s.vertices[static_cast<std::size_t>(k)];
      const Vec2 p = b.position[i] + rotate(local, c, sn);
      cells->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), 0.0));
    }
    ids->InsertNextValue(b.id[i]);
    velocity->InsertNextTuple3(b.velocity[i].x(), b.velocity[i].y(), 0);
    omega->InsertNextValue(b.omega[i]);
    force->InsertNextTuple3(b.force[i].x(), b.force[i].y(), 0);
    pour->InsertNextValue(b.pour_time[i]);
    area->InsertNextValue(s.area);
    size_class->InsertNextValue(b.size_class[i]);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetPolys(cells);
  vtkCellData* cd = data->GetCellData();
  cd->AddArray(ids);
  cd->AddArray(velocity);
  cd->AddArray(omega);
  cd->AddArray(force);
  cd->AddArray(pour);
  cd->AddArray(area);
  cd->AddArray(size_class);
  write_polydata(data, path);
}

void write_contacts_vtp(const World& w, const std::string& path) {
  const ParticleStore& b = w.bodies;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto fn = named_array("fn", 1), ft = named_array("ft", 1), force = named_array("force", 3);
  for (std::size_t k = 0; k < w.contacts.size(); ++k) {
    const Contact& c = w.contacts.records()[k];
    if (!c.touching) continue;
    const Vec2& f = w.contacts.loads()[k].force;
    // Centre to centre between particles; a wall's centre means nothing, so its end is the
    // contact point.
    const Vec2 from = b.fixed(c.i) ? c.point : b.position[c.i];
    const Vec2 to = b.fixed(c.j) ? c.point : b.position[c.j];
    lines->InsertNextCell(2);
    lines->InsertCellPoint(points->InsertNextPoint(from.x(), from.y(), 0));
    lines->InsertCellPoint(points->InsertNextPoint(to.x(), to.y(), 0));
    fn->InsertNextValue(f.dot(c.normal));
    ft->InsertNextValue(f.dot(perp(c.normal)));
    force->InsertNextTuple3(f.x(), f.y(), 0);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(fn);
  data->GetCellData()->AddArray(ft);
  data->GetCellData()->AddArray(force);
  write_polydata(data, path);
}

void VtkOutput::write_frame(const World& w) {
  if (last_written_ == w.step) return;
  last_written_ = w.step;
  make_directories(w.output_dir + "/vtk");
  char name[64];
  std::snprintf(name, sizeof name, "vtk/particles_%09lld.vtp", static_cast<long long>(w.step));
  write_particles_vtp(w, w.output_dir + "/" + name);
  particle_frames_.emplace_back(w.time, name);
  std::snprintf(name, sizeof name, "vtk/contacts_%09lld.vtp", static_cast<long long>(w.step));
  write_contacts_vtp(w, w.output_dir + "/" + name);
  contact_frames_.emplace_back(w.time, name);
  // The collections last: they list only frames that are complete on disk.
  write_collection(w.output_dir + "/particles.pvd", particle_frames_);
  write_collection(w.output_dir + "/contacts.pvd", contact_frames_);
}

void VtkOutput::save_state(StateWriter& out) const {
  out.put(last_written_);
  for (const auto* frames : {&particle_frames_, &contact_frames_}) {
    out.put<std::uint64_t>(frames->size());
    for (const auto& [time, file] : *frames) {
      out.put(time);
      out.put(file);
    }
  }
}

void VtkOutput::load_state(StateReader& in, const World& w) {
  in.get(last_written_);
  for (auto* frames : {&particle_frames_, &contact_frames_}) {
    frames->resize(in.get<std::uint64_t>());
    for (auto& [time, file] : *frames) {
      in.get(time);
      in.get(file);
    }
  }
  // A frame the series lists cannot be written again by the resumed run (its state is gone):
  // a missing one is refused, rather than left in a .pvd that names a file not there.
  for (const auto* frames : {&particle_frames_, &contact_frames_})
    for (const auto& [time, file] : *frames)
      if (!std::ifstream(w.output_dir + "/" + file))
        throw StateError("output vtk: the frame " + file + " (t = " + exact(time) + " s), written before this "
                         "checkpoint, is missing from " + w.output_dir + "/; a resumed run cannot write it again: "
                         "restore it, or run the case again without --resume");
  // Frames the killed run wrote after the checkpoint are written again, identical, when the
  // resumed run gets there; until then the series must not list them.
  if (particle_frames_.empty()) {
    std::remove((w.output_dir + "/particles.pvd").c_str());
    std::remove((w.output_dir + "/contacts.pvd").c_str());
  } else {
    write_collection(w.output_dir + "/particles.pvd", particle_frames_);
    write_collection(w.output_dir + "/contacts.pvd", contact_frames_);
  }
}

void VtkOutput::observe(const World& w) {
  if (observes_at(w.step)) write_frame(w);
}

void VtkOutput::finish(const World& w) { write_frame(w); }

}  // namespace polydem
