/// gnplab._gnplab: the module, its exceptions and the scenario.
#include <exception>
#include <stdexcept>

#include "python/src/bindings.hpp"
#include "sim/physics_guard.hpp"
#include "tools/experiment/run.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab::python {

namespace {

/// Raise gnplab.errors.NAME(message): the exception classes live in Python, where they parse the
/// location out of the message and subclass the built-in a user expects (ValueError, RuntimeError).
void raisePython(const char* name, const char* message) {
  const py::object type = py::module_::import("gnplab.errors").attr(name);
  const py::object error = type(message);
  PyErr_SetObject(type.ptr(), error.ptr());
}

ScenarioOverrides overridesFrom(std::optional<std::uint64_t> seed, std::optional<std::string> backend, std::optional<long> steps,
                                std::optional<int> threads) {
  ScenarioOverrides o;
  o.seed = seed;
  if (backend) {
    o.backend = parseBackend(*backend);
    if (!o.backend) throw std::invalid_argument("backend must be 'kinematic' or 'box2d', not '" + *backend + "'");
  }
  if (steps && (*steps < 1 || *steps > kMaxSteps)) throw std::invalid_argument("steps must be 1 to " + std::to_string(kMaxSteps));
  o.steps = steps;
  if (threads && *threads < 0) throw std::invalid_argument("threads must be 0 (all cores) or more");
  o.threads = threads;
  if (seed && *seed > kMaxSeed) throw std::invalid_argument("seed must be 0 to " + std::to_string(kMaxSeed));
  return o;
}

std::vector<std::string> names(const std::vector<Environment>& environments) {
  std::vector<std::string> out;
  for (const Environment& e : environments) out.push_back(e.name);
  return out;
}

}  // namespace

void bindScenario(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario", "A loaded, validated scenario (gnplab.load_scenario).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.description; })
      .def_property_readonly("path", [](const Scenario& s) { return s.sourcePath; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def_property_readonly("backend", [](const Scenario& s) { return std::string(backendName(s.world.backend)); })
      .def_property_readonly("controller", [](const Scenario& s) { return s.controller.type; })
      .def_property_readonly("evolves", [](const Scenario& s) { return s.evolution.has_value(); })
      .def_property_readonly("environments", [](const Scenario& s) { return names(s.task.environments); })
      .def_property_readonly("test_environments", [](const Scenario& s) { return names(s.task.testEnvironments); })
      .def_property_readonly("reward", [](const Scenario& s) { return std::string(rewardName(s.task.reward.kind)); })
      .def_property_readonly("steps", [](const Scenario& s) { return totalSteps(s.task); }, "the training environments' steps in all")
      .def_property_readonly("resolved_yaml", [](const Scenario& s) { return s.resolvedYaml; }, "the file with every default filled in")
      .def_property_readonly("warnings", [](const Scenario& s) { return s.warnings; })
      .def("with_overrides",
           [](const Scenario& s, std::optional<std::uint64_t> seed, std::optional<std::string> backend, std::optional<long> steps,
              std::optional<int> threads) {
             return std::make_shared<Scenario>(withOverrides(s, overridesFrom(seed, backend, steps, threads)));
           },
           py::kw_only(), py::arg("seed") = py::none(), py::arg("backend") = py::none(), py::arg("steps") = py::none(),
           py::arg("threads") = py::none(), "The scenario with the command line's overrides (--seed, --backend, --steps, --threads).")
      .def("__repr__", [](const Scenario& s) {
        return "<gnplab.Scenario " + s.name + " (" + std::string(backendName(s.world.backend)) + ", " + s.controller.type + ")>";
      });

  m.def("_load_scenario",
        [](const std::string& path, std::optional<std::uint64_t> seed, std::optional<std::string> backend, std::optional<long> steps,
           std::optional<int> threads) { return std::make_shared<Scenario>(loadScenario(path, overridesFrom(seed, backend, steps, threads))); },
        py::arg("path"), py::arg("seed"), py::arg("backend"), py::arg("steps"), py::arg("threads"));
  m.def("_parse_scenario",
        [](const std::string& text, const std::string& name, std::optional<std::uint64_t> seed, std::optional<std::string> backend,
           std::optional<long> steps, std::optional<int> threads) {
          return std::make_shared<Scenario>(parseScenario(text, name, overridesFrom(seed, backend, steps, threads)));
        },
        py::arg("text"), py::arg("name"), py::arg("seed"), py::arg("backend"), py::arg("steps"), py::arg("threads"));
}

}  // namespace gnplab::python

PYBIND11_MODULE(_gnplab, m) {
  namespace py = pybind11;
  using namespace gnplab;
  m.doc() = "gnplab's C++ core; use the gnplab package, not this module.";
  m.attr("__version__") = std::string(GNPLAB_VERSION);
  m.attr("with_render") = static_cast<bool>(GNPLAB_WITH_RENDER);
  // No C++ exception reaches the interpreter as anything but a Python exception with its message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      python::raisePython("ScenarioError", e.what());
    } catch (const PhysicsFault& e) {
      python::raisePython("PhysicsFault", e.what());
    } catch (const OutputRefused& e) {
      python::raisePython("OutputRefused", e.what());
    } catch (const RunStopped& e) {
      python::raisePython("RunStopped", e.what());
    }
  });
  python::bindScenario(m);
  python::bindEnvs(m);
  python::bindRuns(m);
}
