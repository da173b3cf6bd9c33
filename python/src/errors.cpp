#include "errors.hpp"

namespace py = pybind11;

namespace polydem::python {
namespace {

// Owned by the module for the interpreter's life (never released: the interpreter may be
// finalising when a static destructor would run).
PyObject* error_type = nullptr;
PyObject* case_error_type = nullptr;
PyObject* run_error_type = nullptr;
PyObject* checkpoint_error_type = nullptr;
PyObject* output_error_type = nullptr;
PyObject* warning_type = nullptr;

PyObject* make_type(py::module_& m, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string("polydem.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

[[noreturn]] void raise(PyObject* type, const std::string& message, const py::dict& attributes) {
  py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", message.c_str()));
  if (!error) throw py::error_already_set();
  for (auto item : attributes) error.attr(item.first) = item.second;
  PyErr_SetObject(type, error.ptr());
  throw py::error_already_set();
}

}  // namespace

void add_errors(py::module_& m) {
  error_type = make_type(m, "Error", PyExc_RuntimeError, "Every error polydem raises.");
  case_error_type = make_type(m, "CaseError", error_type,
                              "An error in the case: file, line, column (1-based; 0 for the line as a whole), word "
                              "and message say where and what.");
  run_error_type = make_type(m, "RunError", error_type,
                             "A run that cannot go on: step and particle (the particle's id) say where, -1 where "
                             "there is none. The run's outputs say it failed (summary.json, failed_state.csv).");
  checkpoint_error_type = make_type(m, "CheckpointError", error_type,
                                    "resume=True found no whole checkpoint, or one of another version of the case.");
  output_error_type = make_type(m, "OutputError", error_type,
                                "The output directory cannot be made or written, or another run holds it.");
  warning_type = make_type(m, "Warning", PyExc_UserWarning, "The engine's warnings (a time step above the stable "
                                                            "estimate, a run that did not settle, an unused variable).");
}

void raise_case_error(const CaseError& e) {
  py::dict a;
  a["file"] = e.where().file;
  a["line"] = e.where().line;
  a["column"] = e.where().column;
  a["word"] = e.where().word;
  a["message"] = e.message();
  raise(case_error_type, e.what(), a);
}

void raise_run_error(const std::string& message, long long step, long long particle) {
  py::dict a;
  a["step"] = step;
  a["particle"] = particle;
  raise(run_error_type, message, a);
}

void raise_checkpoint_error(const std::string& message) { raise(checkpoint_error_type, message, py::dict()); }

void raise_output_error(const std::string& message) { raise(output_error_type, message, py::dict()); }

void warn(const std::string& message) {
  if (PyErr_WarnEx(warning_type, message.c_str(), 2) != 0) throw py::error_already_set();
}

}  // namespace polydem::python
