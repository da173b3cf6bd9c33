// polydem.Simulation: a case run driven from Python. It is the command line's run (CaseRun),
// so a case run here ends in the same state, bit for bit, as `polydem run` of the same case.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <boost/thread/thread.hpp>
#include <chrono>
#include <cmath>
#include <deque>
#include <iterator>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"
#include "core/state_stream.hpp"
#include "errors.hpp"
#include "sim/run_report.hpp"
#include "sim/case_run.hpp"
#include "state_arrays.hpp"

namespace py = pybind11;

namespace polydem::python {
namespace {

// Stops a run at the end of a step once Python has a signal to deliver (Ctrl-C): the run holds
// no GIL, so the interpreter's handler waits until the check below runs it. At most every 20 ms.
class SignalMonitor final : public RunMonitor {
 public:
  void step_done(const World&, long long, long long) override {}
  bool stop_requested() const override {
    if (error_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(20)) return false;
    last_ = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) error_ = std::make_unique<py::error_already_set>();
    return error_ != nullptr;
  }
  // Raises what the signal handler raised (KeyboardInterrupt), if it did. Holding the GIL.
  void raise_if_stopped() {
    if (error_) {
      py::error_already_set e = std::move(*error_);
      error_.reset();
      throw e;
    }
  }

 private:
  mutable std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  mutable std::unique_ptr<py::error_already_set> error_;
};

std::string text_of(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "1" : "0";
  if (py::isinstance<py::float_>(value)) return py::repr(value).cast<std::string>();  // every digit
  return py::str(value).cast<std::string>();
}

Variables variables_of(const py::dict& vars) {
  Variables v;
  for (auto item : vars) v[py::str(item.first).cast<std::string>()] = text_of(item.second);
  return v;
}

constexpr const char* kParticleArrays[] = {"ids",    "positions", "angles", "velocities", "angular_velocities", "forces",
                                            "torques", "radii",    "masses", "inertias",   "size_classes",       "pour_times"};

}  // namespace

class PySimulation {
 public:
  // `text` set: the case's text, `name` standing for its file; else `name` is the case file.
  PySimulation(const std::optional<std::string>& text, const std::string& name, const py::dict& vars,
               std::optional<unsigned> threads, std::optional<std::string> out, std::optional<long long> checkpoint_every,
               bool resume, bool quiet)
      : quiet_(quiet) {
    registry_ = std::make_unique<Registry>();
    register_builtin_plugins(*registry_);
    CaseScript script;
    try {
      script = text ? read_case_text(*text, name, variables_of(vars), *registry_)
                    : read_case_file(name, variables_of(vars), *registry_);
    } catch (const CaseError& e) {
      raise_case_error(e);
    }
    for (const auto& w : registry_->take_warnings()) warn(w);
    for (const auto& w : script.warnings) warn(w);
    if (script.not_runnable) raise_case_error(*script.not_runnable);
    CaseRunOptions options;
    options.threads = threads.value_or(std::max(1u, boost::thread::hardware_concurrency()));
    if (options.threads < 1 || options.threads > 1024) throw py::value_error("threads: from 1 to 1024");
    options.out_dir = out.value_or(default_out_dir(name));
    options.resume = resume;
    options.checkpoint_every = checkpoint_every.value_or(-1);
    try {
      run_ = std::make_unique<CaseRun>(*registry_, std::move(script), options,
                                       [this](const std::string& m) { messages_.push_back(m); });
    } catch (const NoCheckpoint& e) {
      flush_messages();
      raise_checkpoint_error(std::string(e.what()) + "; make it without resume=True to start from the beginning");
    } catch (const StateError& e) {
      flush_messages();
      raise_checkpoint_error("cannot resume: " + std::string(e.what()));
    } catch (const std::exception& e) {
      raise_output_error(e.what());
    }
    Simulation& sim = run_->sim();
    sim.warn = [this](const std::string& m) { messages_.push_back(m); };
    sim.inform = [this](const std::string& m) {
      if (!quiet_) std::cerr << "polydem: " << m << "\n";
    };
    execute([&](RunMonitor* monitor) { run_->run_setup(monitor); });
  }

  void run_script() {
    usable_for_running();
    execute([&](RunMonitor* monitor) { run_->run_script(monitor); });
  }

  bool run(long long steps, const Simulation::SettleRule* settle) {
    usable_for_running();
    if (steps < 0) throw py::value_error("steps: a whole number of steps, 0 or more");
    if (run_->run_pending()) throw py::value_error(run_->pending_run());
    bool settled = false;
    execute([&](RunMonitor* monitor) { settled = run_->extra_steps(steps, monitor, settle); });
    return settled;
  }

  void command(const std::string& line) {
    usable_for_running();
    // The lines a command may not hold, by their first word (before the reader, which would
    // judge a 'run' by the text alone and ask for a 'timestep' line first).
    std::istringstream lines(line);
    for (std::string text; std::getline(lines, text);) {
      std::istringstream words(text.substr(0, text.find('#')));
      std::string first;
      words >> first;
      if (first == "run") throw py::value_error("command(): '" + text + "': run steps with run() or run_until_settled()");
      if (first == "checkpoint")
        throw py::value_error("command(): 'checkpoint every' is a setting of the whole run: give checkpoint_every= "
                              "when making the Simulation");
    }
    CaseScript s;
    try {
      s = read_case_text(line, "<command>", run_->script().variables, *registry_);
    } catch (const CaseError& e) {
      raise_case_error(e);
    }
    for (Command& c : s.commands) execute([&](RunMonitor*) { run_->extra_command(c); });
  }

  void finish() {
    usable();
    if (finished_) return;
    std::string error;
    try {
      run_->finish_observers();
    } catch (const std::exception& e) {
      error = e.what();
    }
    try {
      run_->write_results(wall_, error);
    } catch (const std::exception& e) {
      raise_output_error(e.what());
    }
    finished_ = true;
    if (!error.empty()) raise_run_error(error, run_->sim().world().step, -1);
  }

  void close() {
    run_.reset();
    registry_.reset();
  }

  // Moves (or turns, or sets moving) the particles with the given ids; `what` is the array.
  void set_vectors(const std::string& what, const py::array_t<std::int64_t>& ids, const py::array_t<double>& values) {
    usable_for_running();
    World& w = run_->sim().world();
    ParticleStore& b = w.bodies;
    const bool vector = what == "positions" || what == "velocities";
    const auto id = ids.unchecked<1>();
    const py::ssize_t n = id.shape(0);
    if (values.ndim() != (vector ? 2 : 1) || values.shape(0) != n || (vector && values.shape(1) != 2))
      throw py::value_error(what + ": one " + (vector ? "(x, y) pair" : "value") + " per id, " +
                            (vector ? "shape (n, 2)" : "shape (n,)"));
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (!b.fixed(i)) index[b.id[i]] = i;
    std::vector<std::size_t> at(static_cast<std::size_t>(n));
    for (py::ssize_t r = 0; r < n; ++r) {
      const auto found = index.find(id(r));
      if (found == index.end()) throw py::key_error("no particle with id " + std::to_string(id(r)) + " (walls cannot be set)");
      at[static_cast<std::size_t>(r)] = found->second;
    }
    const double* v = values.data();
    for (py::ssize_t k = 0; k < values.size(); ++k)
      if (!std::isfinite(v[k])) throw py::value_error(what + ": every value must be finite");
    for (py::ssize_t r = 0; r < n; ++r) {
      const std::size_t i = at[static_cast<std::size_t>(r)];
      if (what == "positions") b.position[i] = Vec2(v[2 * r], v[2 * r + 1]);
      else if (what == "velocities") b.velocity[i] = Vec2(v[2 * r], v[2 * r + 1]);
      else if (what == "angles") b.angle[i] = v[r];
      else b.omega[i] = v[r];
    }
    // Nothing else to tell: each run's setup pass poses every body again, and each broadphase
    // checks its boxes against those poses (tests/python: a moved particle is where it was put).
    run_->went_off_script();
    flush_messages();
  }

  const World& world() const {
    usable();
    return run_->sim().world();
  }
  const Simulation& sim() const {
    usable();
    return run_->sim();
  }
  const CaseRun& case_run() const {
    usable();
    return *run_;
  }
  bool finished() const { return finished_; }

 private:
  void usable() const {
    if (!run_) throw py::value_error("this Simulation is closed");
  }
  void usable_for_running() const {
    usable();
    if (failed_) throw py::value_error("the run failed (" + failure_ + "); its state is in failed_state.csv");
    if (finished_) throw py::value_error("finish() has written this run's files: make a new Simulation to run on");
  }

  // Runs `f` without the GIL; warnings become polydem.Warning, errors polydem's exceptions (a
  // run that cannot go on writes its outputs as failed first, as `polydem run` does).
  template <class F>
  void execute(F&& f) {
    SignalMonitor monitor;
    std::optional<CaseError> case_error;
    std::string error;
    long long step = -1, particle = -1;
    {
      py::gil_scoped_release release;
      const auto start = std::chrono::steady_clock::now();
      try {
        f(&monitor);
      } catch (const CaseError& e) {
        case_error = e;
        error = e.what();
      } catch (const SimulationError& e) {
        error = e.what();
        step = e.step;
        particle = e.particle;
      } catch (const std::exception& e) {
        error = e.what();
      }
      wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    flush_messages();
    if (!error.empty()) {
      failed_ = true;
      failure_ = error;
      try {
        run_->write_results(wall_, error);
      } catch (const std::exception& e) {
        warn(std::string("the failed run's outputs could not be written: ") + e.what());
      }
      if (case_error) raise_case_error(*case_error);
      raise_run_error(error, step >= 0 ? step : run_->sim().world().step, particle);
    }
    monitor.raise_if_stopped();
  }

  void flush_messages() {
    std::vector<std::string> messages;
    messages.swap(messages_);
    for (const auto& m : messages) warn(m);
  }

  std::unique_ptr<Registry> registry_;  // outlives the run, which refers to it
  std::unique_ptr<CaseRun> run_;
  std::vector<std::string> messages_;  // warnings heard without the GIL, issued after
  bool quiet_;
  bool failed_ = false, finished_ = false;
  std::string failure_;
  double wall_ = 0;
};

void add_simulation(py::module_& m) {
  register_contact_dtype();
  using S = PySimulation;
  py::class_<S> simulation(m, "Simulation", R"(A case run: polydem run's, driven from Python.

Simulation(case_file, vars={}, threads=None, out=None, checkpoint_every=None, resume=False, quiet=False)

The case is read and checked as `polydem run` does (a polydem.CaseError names file, line and
word), the output directory is made and locked, and the case's commands before its first `run`
line execute: the particles its sources place exist when this returns. Then:
  run_script()                    the case's remaining commands, its own `run` lines among them
  run(steps)                      steps of your own
  run_until_settled(max_steps)    the same, ending once the heap is at rest; returns whether it is
  command(line)                   a line of the case language now (a new force law, a probe)
  finish()                        the probes' and outputs' files, final.csv, summary.json
threads: default all cores; the result is the same bits for any count. out: default
out/<case name>. checkpoint_every, resume: as --checkpoint-every and --resume of polydem run.
Every array it returns is a copy in particle-id order.)");
  simulation
      .def(py::init([](const std::string& case_file, const py::dict& vars, std::optional<unsigned> threads,
                       std::optional<std::string> out, std::optional<long long> checkpoint_every, bool resume,
                       bool quiet) {
             return std::make_unique<S>(std::nullopt, case_file, vars, threads, out, checkpoint_every, resume, quiet);
           }),
           py::arg("case_file"), py::arg("vars") = py::dict(), py::arg("threads") = py::none(),
           py::arg("out") = py::none(), py::arg("checkpoint_every") = py::none(), py::arg("resume") = false,
           py::arg("quiet") = false)
      .def_static(
          "from_text",
          [](const std::string& text, const py::dict& vars, std::optional<unsigned> threads,
             std::optional<std::string> out, std::optional<long long> checkpoint_every, bool resume, bool quiet,
             const std::string& name) {
            return std::make_unique<S>(text, name, vars, threads, out, checkpoint_every, resume, quiet);
          },
          py::arg("text"), py::arg("vars") = py::dict(), py::arg("threads") = py::none(), py::arg("out") = py::none(),
          py::arg("checkpoint_every") = py::none(), py::arg("resume") = false, py::arg("quiet") = false,
          py::arg("name") = "case",
          "A Simulation of a case given as text in the case-file language; `name` stands for its file in messages "
          "(and out defaults to out/<name>).")
      .def("run_script", &S::run_script,
           "Executes the case's commands not yet executed, to its end (a run Ctrl-C stopped goes on where it "
           "stopped). Ctrl-C stops it after a whole step and raises KeyboardInterrupt; the state stays usable.")
      .def(
          "run", [](S& s, long long steps) { s.run(steps, nullptr); }, py::arg("steps"),
          "Runs `steps` steps of your own (stages the case has not declared yet get their defaults). After "
          "steps, commands or changes of your own no checkpoint is written: no resume of the case could repeat them.")
      .def(
          "run_until_settled",
          [](S& s, long long max_steps, double tolerance, double hold) {
            const Simulation::SettleRule rule{tolerance, hold};
            return s.run(max_steps, &rule);
          },
          py::arg("max_steps"), py::arg("tolerance") = 1e-5, py::arg("hold") = 0.1,
          "Runs at most `max_steps` steps, ending once the heap has been at rest for `hold` seconds (mean kinetic "
          "energy per heap particle below tolerance * m g d, as `run N until settled`); returns whether it settled.")
      .def("command", &S::command, py::arg("line"),
           "Executes lines of the case language now, with the case's variables: a stage line (a force law, an "
           "integrator or a broadphase replaces the one in use, with its new parameters; a source, boundary, "
           "probe or output is added), timestep, gravity, sort. 'run' and 'checkpoint every' are refused.")
      .def("finish", &S::finish,
           "Writes the probes' and outputs' files, final.csv and summary.json, as `polydem run` does at its end. "
           "Once: the run cannot go on after it.")
      .def("close", &S::close, "Releases the output directory (its lock) and the threads; nothing can be read after.")
      .def("__enter__", [](S& s) -> S& { return s; }, py::return_value_policy::reference)
      .def("__exit__", [](S& s, py::args) { s.close(); })
      .def_property_readonly("step", [](const S& s) { return s.world().step; }, "Steps since the start of the case.")
      .def_property_readonly("time", [](const S& s) { return s.world().time; }, "Simulated time, s.")
      .def_property_readonly("timestep", [](const S& s) { return s.world().dt; }, "s")
      .def_property_readonly("particle_count", [](const S& s) { return s.world().bodies.mobile_count(); })
      .def_property_readonly("state_hash", [](const S& s) { return hash_text(state_hash(s.world().bodies)); },
                             "The hash `polydem run` prints and writes to summary.json: equal for bit-identical states.")
      .def_property_readonly("out", [](const S& s) { return s.case_run().options().out_dir; })
      .def_property_readonly("threads", [](const S& s) { return s.case_run().options().threads; })
      .def_property_readonly("variables", [](const S& s) { return s.case_run().script().variables; })
      .def_property_readonly("script_done", [](const S& s) { return s.case_run().script_done(); },
                             "Whether every command of the case has executed.")
      .def_property_readonly("settled_time",
                             [](const S& s) { return s.sim().settled_time(); },
                             "When the last settle rule found the heap at rest (s), or None.")
      .def_property_readonly("resumed_from_step", [](const S& s) { return s.case_run().resumed_from_step(); })
      .def_property_readonly("finished", &S::finished)
      .def_property_readonly("pipeline", [](const S& s) { return s.sim().pipeline(); },
                             "(kind, plugin) of every stage in use, in the case's order.")
      .def("probe_results", [](const S& s) { return probe_results(s.sim().observers()); },
           "The current result of every probe that has one, {name: {column: array}} (a second probe of a kind "
           "as name:file): the columns of the file it writes at the end (base_pressure: x, p, contacts; "
           "stress_field: x, y, sxx, sxy, syy, s1, s2, angle, particles). Copies.")
      .def("contacts", [](const S& s) { return contact_array(s.world()); },
           "The touching contacts as a structured array in id order, each pair once (i < j): i, j, point (2), "
           "normal (2, from i to j), fn, ft (the force on j along the normal and perp(normal)), force (2, on j). "
           "A wall's contacts carry its id (see wall_ids).")
      .def("corners", [](const S& s) { return particle_corners(s.world()); },
           "Each particle's corners in the world frame, a list of (k, 2) arrays in id order ((0, 2) for a disc).")
      .def_property_readonly("wall_ids", [](const S& s) { return wall_ids(s.world()); },
                             "Ids of the fixed bodies (walls, floors).")
      .def("set_positions", [](S& s, const py::array_t<std::int64_t>& ids, const py::array_t<double>& v) {
             s.set_vectors("positions", ids, v);
           }, py::arg("ids"), py::arg("positions"))
      .def("set_angles", [](S& s, const py::array_t<std::int64_t>& ids, const py::array_t<double>& v) {
             s.set_vectors("angles", ids, v);
           }, py::arg("ids"), py::arg("angles"))
      .def("set_velocities", [](S& s, const py::array_t<std::int64_t>& ids, const py::array_t<double>& v) {
             s.set_vectors("velocities", ids, v);
           }, py::arg("ids"), py::arg("velocities"))
      .def("set_angular_velocities", [](S& s, const py::array_t<std::int64_t>& ids, const py::array_t<double>& v) {
             s.set_vectors("angular_velocities", ids, v);
           }, py::arg("ids"), py::arg("angular_velocities"));
  static const std::deque<std::string> docs = [] {
    std::deque<std::string> d;
    for (const char* name : kParticleArrays) d.push_back(std::string("The mobile particles' ") + name + ", a copy in id order.");
    return d;
  }();
  for (std::size_t k = 0; k < std::size(kParticleArrays); ++k) {
    const std::string name = kParticleArrays[k];
    simulation.def_property_readonly(kParticleArrays[k], [name](const S& s) { return particle_array(s.world(), name); },
                                     docs[k].c_str());
  }
}

}  // namespace polydem::python
