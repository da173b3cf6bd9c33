#pragma once
// The mutable state of one simulation: bodies, their shapes, the contact table and the clock.
// Every stage reads and writes the world; none keeps a private copy of particle state.
#include <functional>
#include <string>

#include "contact_table.hpp"
#include "particle_store.hpp"
#include "posed_corners.hpp"
#include "shape_library.hpp"

namespace polydem {

struct World {
  ShapeLibrary shapes;
  ParticleStore bodies;
  ContactTable contacts;
  PosedCorners corners;  // world-frame polygon corners, refreshed before each broadphase
  Vec2 gravity{0, 0};
  double dt = 0;             // s; 0 until the case sets `timestep`
  double time = 0;           // s
  std::int64_t step = 0;
  std::string output_dir;    // where probes and outputs write
  // True while forces are evaluated at the start of a run without advancing time: force laws
  // must then leave their history (tangential springs, old areas) untouched, as LAMMPS does.
  bool setup_pass = false;
  // The active force law, for observers that report the energy stored in contacts.
  const class ForceLaw* force_law = nullptr;
  // Where a stage writes a line for the run's log (log.polydem: thermo's rows); with `screen`,
  // the line is for the terminal as well. Empty where there is no log (tests, tools): a stage
  // then prints a screen line itself.
  std::function<void(const std::string& line, bool screen)> log;

  // Removes bodies (particles that left the domain, say) from the store and the contact table.
  // Stages that keep per-body state notice through ParticleStore::renumber_version(), as they
  // do after reorder_bodies.
  void remove_bodies(const std::vector<char>& doomed) {
    for (std::size_t i = 0; i < doomed.size(); ++i) removed_particles += doomed[i] && !bodies.fixed(i);
    contacts.remap(bodies.remove(doomed));
  }
  // Puts the bodies in a new order (new body k is old body order[k]), records and all.
  void reorder_bodies(const std::vector<std::uint32_t>& order) { contacts.remap(bodies.permute(order)); }
  std::size_t removed_particles = 0;  // mobile particles removed so far
};

}  // namespace polydem
