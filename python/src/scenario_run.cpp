// Scenarios from Python: loaded with --set-style overrides, run with the GIL released, their
// signals recorded in memory by a RunHook (the run loop's own sampling, as the CSV log's) and
// handed over as numpy arrays that own the recorded vectors (no copy).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/sim/run_hook.hpp"
#include "freefloat/sim/sample_clock.hpp"

#include "bindings.hpp"

namespace freefloat::python {

namespace {

/// Chosen signals of a run at a period, a column each, in memory.
class SignalRecorder final : public RunHook {
 public:
  /// `tree` is the run's, complete; every glob must match something (as the CSV log's).
  SignalRecorder(const PropertyTree& tree, const std::vector<std::string>& globs, double period,
                 long expected_rows)
      : clock_(period) {
    for (const std::string& glob : globs) {
      const std::vector<Property> matched = tree.match(glob);
      if (matched.empty())
        throw std::invalid_argument("signals: '" + glob + "' matches no signal; see docs/properties.md");
      for (const Property p : matched)
        if (std::find(columns_.begin(), columns_.end(), p) == columns_.end()) columns_.push_back(p);
    }
    const auto rows = static_cast<std::size_t>(std::max(0L, expected_rows));
    time_.reserve(rows);
    values_.resize(columns_.size());
    for (auto& column : values_) column.reserve(rows);
  }

  void afterTick(double t, const PropertyTree& tree) override {
    if (!clock_.due(t)) return;  // the CSV log's rows
    time_.push_back(t);
    for (std::size_t k = 0; k < columns_.size(); ++k) values_[k].push_back(tree.value(columns_[k]));
  }

  [[nodiscard]] const std::vector<Property>& columns() const { return columns_; }
  [[nodiscard]] std::vector<double>& time() { return time_; }
  [[nodiscard]] std::vector<double>& column(std::size_t k) { return values_[k]; }

 private:
  SampleClock clock_;
  std::vector<Property> columns_;
  std::vector<double> time_;
  std::vector<std::vector<double>> values_;
};

// A numpy array that owns the vector moved into it: the capsule deletes it with the array.
py::array_t<double> ownedArray(std::vector<double>&& values) {
  auto owned = std::make_unique<std::vector<double>>(std::move(values));
  const py::capsule owner(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
  const std::vector<double>& column = *owned.release();  // the capsule's from here
  return py::array_t<double>(static_cast<py::ssize_t>(column.size()), column.data(), owner);
}

py::dict runScenario(const Scenario& scenario, const std::optional<std::vector<std::string>>& signals,
                     std::optional<double> period, const std::function<void(double)>& progress) {
  const SimulationSpec& sim_spec = scenario.run.simulation;
  std::vector<std::string> globs = signals ? *signals : scenario.run.log.signals;
  if (globs.empty()) globs = {"/**"};
  const double every = period ? *period : scenario.run.log.period;
  if (!(every >= 0.0) || !std::isfinite(every))
    throw std::invalid_argument("period: " + std::to_string(every) +
                                " s; expected a finite period >= 0 (0: every control tick)");
  const double ticks_per_row = every > 0.0 ? std::max(1.0, every / sim_spec.control_period) : 1.0;
  const auto rows =
      static_cast<long>(std::ceil(sim_spec.duration / sim_spec.control_period / ticks_per_row)) + 1;

  std::unique_ptr<Simulation> sim = makeSimulation(scenario);
  auto hook = std::make_unique<SignalRecorder>(sim->properties(), globs, every, rows);
  SignalRecorder& recorder = *hook;
  sim->addHook(std::move(hook));
  // progress(t) runs Python: it takes the GIL back for each call, at each recorded row.
  std::function<void(double)> report;
  if (progress) {
    report = [&progress, &recorder, done = std::size_t{0}](double) mutable {
      if (recorder.time().size() == done) return;
      done = recorder.time().size();
      const py::gil_scoped_acquire gil;
      progress(recorder.time().back());
    };
  }
  RunSummary summary;
  {
    const py::gil_scoped_release release;
    summary = sim->run(report);
  }
  // on_limit: warn: complete, but not a valid emulation where it crossed (the CLI's WARNING lines).
  for (const LimitEvent& e : summary.limit_events)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, e.summary().c_str(), 1) != 0) throw py::error_already_set();

  py::dict out;
  out["time"] = ownedArray(std::move(recorder.time()));
  const PropertyTree& tree = sim->properties();
  for (std::size_t k = 0; k < recorder.columns().size(); ++k)
    out[py::str(tree.path(recorder.columns()[k]))] = ownedArray(std::move(recorder.column(k)));
  return out;
}

py::dict signalUnits(const Scenario& scenario) {
  const std::unique_ptr<Simulation> sim = makeSimulation(scenario);
  const PropertyTree& tree = sim->properties();
  py::dict units;
  for (int k = 0; k < tree.size(); ++k) units[py::str(tree.path({k}))] = tree.unit({k});
  return units;
}

}  // namespace

void bindScenarioRuns(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A scenario file, loaded and checked (docs/scenario.md)")
      .def_readonly("name", &Scenario::name)
      .def_readonly("file", &Scenario::file)
      .def_readonly("urdf", &Scenario::urdf)
      .def_property_readonly("root", [](const Scenario& s) { return toString(s.root); })
      .def_property_readonly(
          "model", [](const Scenario& s) { return s.plant.model; }, "the plant's model (a copy)")
      .def_property_readonly("duration", [](const Scenario& s) { return s.run.simulation.duration; })
      .def_property_readonly("control_period",
                             [](const Scenario& s) { return s.run.simulation.control_period; })
      .def_property_readonly("log_period", [](const Scenario& s) { return s.run.log.period; })
      .def_property_readonly("log_signals", [](const Scenario& s) { return s.run.log.signals; })
      .def_property_readonly("inputs",
                             [](const Scenario& s) {
                               std::vector<std::string> names;
                               names.reserve(s.run.inputs.size());
                               for (const InputSpec& in : s.run.inputs) names.push_back(in.name);
                               return names;
                             })
      .def("__repr__", [](const Scenario& s) {
        return "<freefloat.Scenario '" + (s.name.empty() ? s.file.string() : s.name) + "'>";
      });

  m.def(
      "_load_scenario",
      [](const std::filesystem::path& path, const std::vector<std::string>& overrides) {
        return loadScenario(path, overrides);
      },
      py::arg("path"), py::arg("overrides"));
  m.def("_run", &runScenario, py::arg("scenario"), py::arg("signals"), py::arg("period"),
        py::arg("progress"));
  m.def("signal_units", &signalUnits, py::arg("scenario"),
        "every signal path of the scenario's run (docs/properties.md) -> its unit");
}

}  // namespace freefloat::python
