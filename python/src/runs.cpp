/// gnplab._gnplab: runs and evolutions into a folder, trained controllers and GNP individuals that
/// act on an observation, traces read back.
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "controllers/gnp/gnp_controller.hpp"
#include "python/src/bindings.hpp"
#include <pybind11/stl/filesystem.h>
#include "sim/trace.hpp"
#include "tools/experiment/run_folder.hpp"
#include "tools/experiment/step_env.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/gnp_individual_file.hpp"

namespace gnplab::python {

namespace {

/// A controller that acts on the flat observation an Env returns.
struct PyController {
  ScenarioHandle scenario;
  std::shared_ptr<Controller> controller;
};

/// A GNP individual of a scenario's node list.
struct PyIndividual {
  ScenarioHandle scenario;
  gnp::Individual individual;
  std::optional<double> fitness;
};

const gnp::NodeLibrary& libraryOf(const Scenario& scenario) {
  if (!scenario.controller.gnp) throw std::invalid_argument("the scenario " + scenario.name + " has no GNP controller (its controller is " + scenario.controller.type + ")");
  return *scenario.controller.gnp->library;
}

PyController controllerOf(const PyIndividual& i, const LearnedState* learned = nullptr) {
  auto c = std::make_shared<gnp::GnpController>(controllerFor(*i.scenario, i.individual));
  if (learned && !learned->values.empty()) c->restoreLearnedState(*learned);
  return {i.scenario, std::move(c)};
}

py::dict metricsDict(const MetricValues& values) {
  py::dict d;
  for (std::size_t i = 0; i < kSpanMetrics.size(); ++i) d[py::str(std::string(kSpanMetrics[i].name))] = values[i];
  return d;
}

py::array_t<double> traceArray(const Trace& trace) {
  constexpr py::ssize_t kColumns = 9;
  py::array_t<double> out({static_cast<py::ssize_t>(trace.rows.size()), kColumns});
  double* p = out.mutable_data();
  for (const TraceRow& r : trace.rows) {
    for (double v : {static_cast<double>(r.step), r.robotX, r.robotY, r.headingDeg, r.speed, r.leftWheel, r.rightWheel, r.ballX, r.ballY}) *p++ = v;
  }
  return out;
}

py::dict generationDict(const evolution::GenerationStats& g) {
  py::dict d;
  d["generation"] = g.generation;
  d["best"] = g.best;
  d["mean"] = g.mean;
  d["worst"] = g.worst;
  d["top"] = py::make_tuple(g.top[0], g.top[1], g.top[2]);
  d["hill_climbed"] = g.hillClimbed;
  d["best_before_hill_climbing"] = g.bestBeforeHillClimbing;
  d["hill_climb_evaluations"] = g.hillClimbEvaluations;
  d["skipped"] = g.skipped;
  d["cache_hits"] = g.cacheHits;
  d["wall_time_s"] = g.wallTimeS;
  return d;
}

py::list episodesList(const RunResult& run) {
  py::list out;
  for (const EpisodeResult& e : run.episodes) {
    py::dict d;
    d["environment"] = e.environment;
    d["test"] = e.test;
    d["steps"] = e.end.steps;
    d["terminated"] = e.end.terminated;
    d["metrics"] = metricsDict(metricValues(e.total));
    d["trace"] = traceArray(e.trace);
    d["trace_stride"] = e.trace.stride;
    out.append(d);
  }
  return out;
}

/// Reports each generation to a Python callable and turns a Python exception raised there (or a
/// KeyboardInterrupt) into the clean stop a signal asks of `gnplab run`: checkpoint, then the
/// outputs of what was done. The run itself runs without the GIL.
class PythonObserver final : public RunObserver {
 public:
  explicit PythonObserver(py::object onGeneration) : m_onGeneration(std::move(onGeneration)) {}

  void warning(const std::string& text) override {
    py::gil_scoped_acquire gil;
    if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 2) != 0) keepError();  // 2: at the caller of gnplab.run
  }
  void started(const Scenario& scenario, const std::filesystem::path&, const std::filesystem::path&, const Checkpoint*) override {
    if (scenario.evolution) m_generations = scenario.evolution->generation.generations;
  }
  void generationDone(const evolution::GenerationStats& g, double elapsedS) override {
    if (m_error || m_onGeneration.is_none()) return;
    py::gil_scoped_acquire gil;
    try {
      py::dict d = generationDict(g);
      d["generations"] = m_generations;
      d["elapsed_s"] = elapsedS;
      m_onGeneration(d);
    } catch (py::error_already_set& e) {
      m_error = std::move(e);
    }
  }
  bool stopRequested() override {
    if (m_error) return true;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) keepError();
    return m_error.has_value();
  }
  /// The Python exception that stopped the run, if one did.
  std::optional<py::error_already_set>& error() { return m_error; }

 private:
  void keepError() { m_error.emplace(); }  // fetches the pending Python error

  py::object m_onGeneration;
  int m_generations = 0;
  std::optional<py::error_already_set> m_error;
};

const char* outcomeName(FolderRun::Outcome o) {
  switch (o) {
    case FolderRun::Outcome::Complete: return "complete";
    case FolderRun::Outcome::Interrupted: return "interrupted";
    case FolderRun::Outcome::Uncommitted: return "uncommitted";
  }
  return "complete";
}

py::dict folderRunDict(const FolderRun& r) {
  const auto scenario = std::make_shared<const Scenario>(r.scenario);
  py::dict d;
  d["outcome"] = outcomeName(r.outcome);
  d["folder"] = r.target.string();
  py::list written;
  for (const auto& f : r.outputs.written) written.append(f.string());
  d["written"] = written;
  d["picture_error"] = r.outputs.pictureError;
  d["scenario"] = std::const_pointer_cast<Scenario>(scenario);
  const RunResult* run = r.run ? &*r.run : r.evolution ? &r.evolution->chosenRun : nullptr;
  if (run) {
    d["episodes"] = episodesList(*run);
    d["training_metrics"] = metricsDict(run->meanTotal(false));
    d["test_metrics"] = metricsDict(run->meanTotal(true));
    d["interrupted"] = run->interrupted;
  }
  if (r.run) {
    const std::shared_ptr<Controller> c = scenario->controller.make();
    c->restoreLearnedState(r.run->learned);
    d["controller"] = PyController{scenario, c};
  }
  if (const auto& e = r.evolution) {
    py::list generations, tested;
    for (const auto& g : e->generations) generations.append(generationDict(g));
    for (const TestedIndividual& t : e->tested) {
      py::dict td;
      td["fitness_rank"] = t.fitnessRank;
      td["index"] = t.index;
      td["fitness"] = t.fitness;
      td["test_metrics"] = metricsDict(t.test);
      td["score"] = t.score;
      td["individual"] = PyIndividual{scenario, t.individual, t.fitness};
      tested.append(td);
    }
    d["generations"] = generations;
    d["tested"] = tested;
    d["evolution_wall_time_s"] = e->evolutionWallTimeS;
    d["world_steps"] = e->worldSteps;
    d["interrupted"] = e->interrupted;
    if (!e->tested.empty()) {
      const PyIndividual chosen{scenario, e->tested.front().individual, e->tested.front().fitness};
      d["individual"] = chosen;
      d["controller"] = controllerOf(chosen, &e->chosenRun.learned);
    }
  }
  return d;
}

/// Runs `run` without the GIL, then raises the Python exception that stopped it, if one did.
template <class Run>
py::dict runWithObserver(const py::object& onGeneration, Run&& run) {
  PythonObserver observer(onGeneration);
  std::optional<FolderRun> result;
  {
    py::gil_scoped_release release;
    result.emplace(run(observer));
  }
  if (observer.error()) throw *observer.error();
  return folderRunDict(*result);
}

}  // namespace

void bindRuns(py::module_& m) {
  py::class_<PyController>(m, "Controller", "A controller that acts on an Env's observation: a trained one, an evolved individual's, or a scenario's.")
      .def_static("from_scenario", [](const ScenarioHandle& s) { return PyController{s, std::shared_ptr<Controller>(s->controller.make())}; },
                  py::arg("scenario"), "A fresh controller of the scenario's type, in its initial state (trained tables the scenario names loaded).")
      .def("act",
           [](PyController& c, const py::handle& observation) {
             const auto o = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(observation);
             if (!o || o.ndim() != 1 || o.shape(0) != static_cast<py::ssize_t>(kObservationSize)) {
               PyErr_Clear();
               throw std::invalid_argument("an observation is an Env's: " + std::to_string(kObservationSize) + " numbers");
             }
             for (py::ssize_t i = 0; i < o.shape(0); ++i) {
               if (!std::isfinite(o.data()[i])) throw std::invalid_argument("the observation's " + std::string(kObservationNames[static_cast<std::size_t>(i)]) + " is not a finite number");
             }
             const WheelCommand w = c.controller->act(unflattenObservation(std::span<const double, kObservationSize>(o.data(), kObservationSize)));
             py::array_t<double> out(2);
             out.mutable_data()[0] = w.left;
             out.mutable_data()[1] = w.right;
             return out;
           },
           py::arg("observation"), "The wheel pair (left, right), cm/step, for an observation: an action of an Env with action='wheels'.")
      .def("reset", [](PyController& c, std::uint64_t seed) { c.controller->reset(seed); }, py::arg("seed") = 0,
           "Start an episode: its randomness (an ε-greedy choice) derives from the seed.")
      .def("testing", [](PyController& c, bool testing) { c.controller->setTesting(testing); }, py::arg("testing") = true,
           "Act as in the held-out tests (a trained Fuzzy-RL node's test policy).")
      .def_property_readonly("name", [](const PyController& c) { return std::string(c.controller->name()); })
      .def_property_readonly("learned_values", [](const PyController& c) { return c.controller->learnedState().values; },
                             "what it learned (a Q-table row by row, a GNP-RL individual's Q); empty if nothing")
      .def("__repr__", [](const PyController& c) { return "<gnplab.Controller " + std::string(c.controller->name()) + " of " + c.scenario->name + ">"; });

  py::class_<PyIndividual>(m, "Individual", "A GNP individual of a scenario's node list.")
      .def("controller", [](const PyIndividual& i) { return controllerOf(i); }, "The scenario's GNP controller running this individual.")
      .def("to_yaml", [](const PyIndividual& i) { return gnpIndividualYaml(i.individual, libraryOf(*i.scenario), i.fitness); })
      .def("save", [](const PyIndividual& i, const std::filesystem::path& path) { writeFileAtomically(path, gnpIndividualYaml(i.individual, libraryOf(*i.scenario), i.fitness)); },
           py::arg("path"), "Write it as an individual file (scenarios can run it: a gnp controller's `individual` key).")
      .def_property_readonly("fitness", [](const PyIndividual& i) { return i.fitness; })
      .def_property_readonly("connections", [](const PyIndividual& i) { return i.individual.connections; })
      .def_property_readonly("q", [](const PyIndividual& i) { return i.individual.q; })
      .def_property_readonly("nodes", [](const PyIndividual& i) { return libraryOf(*i.scenario).size(); })
      .def("__repr__", [](const PyIndividual& i) {
        return "<gnplab.Individual of " + i.scenario->name + ", " + std::to_string(libraryOf(*i.scenario).size()) + " nodes" +
               (i.fitness ? ", fitness " + std::to_string(*i.fitness) : std::string()) + ">";
      });
  m.def("_load_individual",
        [](const std::filesystem::path& path, const ScenarioHandle& s) {
          return PyIndividual{s, readGnpIndividual(path.string(), libraryOf(*s)), std::nullopt};
        },
        py::arg("path"), py::arg("scenario"));

  m.def("_run",
        [](const ScenarioHandle& scenario, const std::string& out, const py::object& onGeneration) {
          return runWithObserver(onGeneration, [&](RunObserver& o) { return runIntoFolder(*scenario, out, o); });
        },
        py::arg("scenario"), py::arg("out"), py::arg("on_generation"));
  m.def("_resume",
        [](const std::string& out, std::optional<int> threads, const py::object& onGeneration) {
          if (threads && *threads < 0) throw std::invalid_argument("threads must be 0 (all cores) or more");
          return runWithObserver(onGeneration, [&](RunObserver& o) { return resumeIntoFolder(out, o, {}, threads); });
        },
        py::arg("out"), py::arg("threads"), py::arg("on_generation"));

  m.def("_parse_trace",
        [](const std::string& text, const std::string& source) {
          std::istringstream in(text);
          try {
            return traceArray(parseTraceCsv(in, source));
          } catch (const std::runtime_error& e) {
            throw std::invalid_argument(e.what());  // bad content: a ValueError
          }
        },
        py::arg("text"), py::arg("source"));
}

}  // namespace gnplab::python
