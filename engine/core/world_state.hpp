#pragma once
// The world's part of a checkpoint: every body (all arrays, Gear's derivatives included, and
// the store's id counters and versions), the shape library, the contact table with every
// record's history, and the clock. Posed corners and per-body contact indexes are left out:
// the step loop rebuilds them from these before it reads them.
#include "state_stream.hpp"
#include "world.hpp"

namespace polydem {

void save_shape(const Shape& shape, StateWriter& out);
Shape load_shape(StateReader& in);

void save_shapes(const ShapeLibrary& shapes, StateWriter& out);
void load_shapes(StateReader& in, ShapeLibrary& shapes);  // into an empty library

void save_bodies(const ParticleStore& bodies, StateWriter& out);
void load_bodies(StateReader& in, ParticleStore& bodies);  // replaces everything

void save_contacts(const ContactTable& contacts, StateWriter& out);
void load_contacts(StateReader& in, ContactTable& contacts);

// All of the above plus gravity, time step, time, step and the removal count. The output
// directory is the run's, not the checkpoint's, and stays as it is.
void save_world(const World& world, StateWriter& out);
void load_world(StateReader& in, World& world);  // into a world without shapes

}  // namespace polydem
