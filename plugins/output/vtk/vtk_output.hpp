#pragma once
// output vtk: frames for ParaView every `every` steps, with the VTK library:
//   OUT/vtk/particles_<step>.vtp  one polygon cell per particle (discs as 24-gons), cell data
//                                 id, velocity, omega, force, pour_time, size_class, area
//   OUT/vtk/contacts_<step>.vtp   the contact network as line cells (centre to centre, or centre
//                                 to the contact point for walls), cell data fn, ft, force
//   OUT/particles.pvd, OUT/contacts.pvd   the time series, so ParaView opens the run as one
// Binary (raw appended), zlib-compressed. Every file is written under a temporary name and
// renamed, and the .pvd lists only finished frames, so a run killed half-way leaves every
// listed file whole.
#include <string>
#include <vector>

#include "core/stages.hpp"

namespace polydem {

class VtkOutput final : public Output {
 public:
  explicit VtkOutput(long long every) : every_(every) {}
  void observe(const World& world) override;
  bool observes_at(long long step) const override { return step % every_ == 0; }
  void finish(const World& world) override;
  std::vector<std::string> files() const override { return {"particles.pvd", "contacts.pvd", "vtk"}; }
  // The frames listed so far; a resumed run rewrites the .pvd files to list just those.
  void save_state(StateWriter& out) const override;
  void load_state(StateReader& in, const World& world) override;

 private:
  void write_frame(const World& world);
  long long every_;
  std::int64_t last_written_ = -1;
  std::vector<std::pair<double, std::string>> particle_frames_, contact_frames_;
};

// The two writers on their own, for tests and other outputs.
void write_particles_vtp(const World& world, const std::string& path);
void write_contacts_vtp(const World& world, const std::string& path);

}  // namespace polydem
