#pragma once
// The state as numpy arrays. Every array is a copy, in particle-id order, made when asked for:
// the store reorders its bodies in space as a run goes (`sort every`), so no view into it could
// keep id order, and a copy stays as it was whatever the simulation does next.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "core/world.hpp"
#include "core/stages.hpp"

namespace polydem::python {

// One per-particle array of the mobile particles, by name: ids, positions (n, 2), angles,
// velocities (n, 2), angular_velocities, forces (n, 2), torques, radii, masses, inertias,
// size_classes, pour_times.
pybind11::array particle_array(const World& world, const std::string& name);
pybind11::array_t<std::int64_t> wall_ids(const World& world);
// Each particle's world-frame corners, an (k, 2) array ((0, 2) for a disc), in id order.
pybind11::list particle_corners(const World& world);
// The touching contacts (core/contact_rows.hpp) as a structured array: i, j, point (2),
// normal (2), fn, ft, force (2).
void register_contact_dtype();
pybind11::array contact_array(const World& world);
// {name: {column: array}} of every probe that has a result (Observer::results).
pybind11::dict probe_results(const std::vector<std::pair<std::string, const Observer*>>& observers);

}  // namespace polydem::python
