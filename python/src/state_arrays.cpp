#include "state_arrays.hpp"

#include <pybind11/numpy.h>

#include "core/contact_rows.hpp"
#include "sim/run_report.hpp"

namespace py = pybind11;

namespace polydem::python {
namespace {

template <class T, class F>
py::array_t<T> column(const std::vector<std::size_t>& order, F value) {
  py::array_t<T> a(static_cast<py::ssize_t>(order.size()));
  auto out = a.template mutable_unchecked<1>();
  for (std::size_t r = 0; r < order.size(); ++r) out(r) = value(order[r]);
  return a;
}

template <class F>
py::array_t<double> pairs(const std::vector<std::size_t>& order, F value) {
  py::array_t<double> a({static_cast<py::ssize_t>(order.size()), py::ssize_t(2)});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t r = 0; r < order.size(); ++r) {
    const Vec2 v = value(order[r]);
    out(r, 0) = v.x();
    out(r, 1) = v.y();
  }
  return a;
}

}  // namespace

py::array particle_array(const World& w, const std::string& name) {
  const ParticleStore& b = w.bodies;
  const std::vector<std::size_t> order = mobile_in_id_order(b);
  if (name == "ids") return column<std::int64_t>(order, [&](std::size_t i) { return b.id[i]; });
  if (name == "positions") return pairs(order, [&](std::size_t i) { return b.position[i]; });
  if (name == "angles") return column<double>(order, [&](std::size_t i) { return b.angle[i]; });
  if (name == "velocities") return pairs(order, [&](std::size_t i) { return b.velocity[i]; });
  if (name == "angular_velocities") return column<double>(order, [&](std::size_t i) { return b.omega[i]; });
  if (name == "forces") return pairs(order, [&](std::size_t i) { return b.force[i]; });
  if (name == "torques") return column<double>(order, [&](std::size_t i) { return b.torque[i]; });
  if (name == "radii") return column<double>(order, [&](std::size_t i) { return b.radius[i]; });
  if (name == "masses") return column<double>(order, [&](std::size_t i) { return b.mass[i]; });
  if (name == "inertias") return column<double>(order, [&](std::size_t i) { return b.inertia[i]; });
  if (name == "size_classes") return column<std::uint8_t>(order, [&](std::size_t i) { return b.size_class[i]; });
  if (name == "pour_times") return column<double>(order, [&](std::size_t i) { return b.pour_time[i]; });
  throw std::logic_error("particle_array: no array '" + name + "'");
}

py::array_t<std::int64_t> wall_ids(const World& w) {
  const ParticleStore& b = w.bodies;
  std::vector<std::int64_t> ids;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.fixed(i)) ids.push_back(b.id[i]);
  std::sort(ids.begin(), ids.end());
  return py::array_t<std::int64_t>(static_cast<py::ssize_t>(ids.size()), ids.data());
}

py::list particle_corners(const World& w) {
  py::list corners;
  for (std::size_t i : mobile_in_id_order(w.bodies)) {
    const std::vector<Vec2> c = outline(w, i);
    py::array_t<double> a({static_cast<py::ssize_t>(c.size()), py::ssize_t(2)});
    auto out = a.mutable_unchecked<2>();
    for (std::size_t k = 0; k < c.size(); ++k) {
      out(k, 0) = c[k].x();
      out(k, 1) = c[k].y();
    }
    corners.append(a);
  }
  return corners;
}

struct ContactRecord {  // the structured array's layout
  std::int64_t i, j;
  double point[2], normal[2];
  double fn, ft;
  double force[2];
};

void register_contact_dtype() { PYBIND11_NUMPY_DTYPE(ContactRecord, i, j, point, normal, fn, ft, force); }

py::array contact_array(const World& w) {
  const std::vector<ContactRow> rows = touching_contacts_by_id(w);
  py::array_t<ContactRecord> a(static_cast<py::ssize_t>(rows.size()));
  auto out = a.mutable_unchecked<1>();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const ContactRow& c = rows[r];
    out(r) = ContactRecord{c.i, c.j, {c.point.x(), c.point.y()}, {c.normal.x(), c.normal.y()}, c.fn, c.ft,
                           {c.force.x(), c.force.y()}};
  }
  return a;
}

py::dict probe_results(const std::vector<std::pair<std::string, const Observer*>>& observers) {
  py::dict results;
  for (const auto& [name, observer] : observers) {
    const ResultTable t = observer->results();
    if (t.names.empty()) continue;
    // Keyed by the plugin's name; a second probe of a kind by its name and file as well.
    std::size_t same = 0;
    for (const auto& other : observers) same += other.first == name;
    const std::vector<std::string> files = observer->files();
    const std::string key = same > 1 && !files.empty() ? name + ":" + files[0] : name;
    py::dict table;
    for (std::size_t k = 0; k < t.names.size(); ++k)
      table[py::str(t.names[k])] = py::array_t<double>(static_cast<py::ssize_t>(t.columns[k].size()), t.columns[k].data());
    results[py::str(key)] = table;
  }
  return results;
}

}  // namespace polydem::python
