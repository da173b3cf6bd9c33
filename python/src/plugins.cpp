// polydem.plugins(): every built-in plugin with its parameters, as `polydem plugins` lists them,
// but as data.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "builtin_plugins.hpp"
#include "core/registry.hpp"

namespace py = pybind11;

namespace polydem::python {

py::list plugin_list(const Registry& registry) {
  py::list plugins;
  for (StageKind kind : kAllStageKinds)
    for (const PluginInfo* p : registry.of_kind(kind)) {
      py::list params;
      for (const ParamSpec& s : p->params) {
        py::dict d;
        d["name"] = s.name;
        d["type"] = to_string(s.type);
        d["required"] = !s.default_value.has_value();
        // The default as the case file writes it; None when required or when there is none.
        d["default"] = s.default_value && !s.default_value->empty() ? py::object(py::str(*s.default_value)) : py::none();
        d["unit"] = s.unit;
        d["help"] = s.help;
        d["choices"] = s.choices;
        d["min"] = s.min ? py::object(py::float_(*s.min)) : py::none();
        d["max"] = s.max ? py::object(py::float_(*s.max)) : py::none();
        d["min_exclusive"] = s.min_exclusive;
        params.append(d);
      }
      py::dict plugin;
      plugin["kind"] = to_string(kind);
      plugin["name"] = p->name;
      plugin["summary"] = p->summary;
      plugin["origin"] = p->origin;
      plugin["params"] = params;
      plugins.append(plugin);
    }
  return plugins;
}

void add_plugins(py::module_& m) {
  m.def(
      "plugins",
      [] {
        Registry registry;
        register_builtin_plugins(registry);
        return plugin_list(registry);
      },
      "Every built-in plugin, kind by kind, as a list of dicts: kind, name, summary, origin and params, each "
      "param a dict of name, type, required, default (as the case file writes it; None if none), unit, help, "
      "choices, min, max, min_exclusive.");
}

}  // namespace polydem::python
