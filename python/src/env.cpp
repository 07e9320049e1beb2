/// gnplab._gnplab: the step-at-a-time envs (tools/experiment/step_env.hpp) and their pictures.
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "python/src/bindings.hpp"
#include "tools/experiment/step_env.hpp"
#if GNPLAB_WITH_RENDER
#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#endif

namespace gnplab {
class OffscreenContext;  // render/offscreen_context.hpp, in a build with pictures
}

namespace gnplab::python {

namespace {

StepEnvOptions envOptions(const std::string& environment, std::optional<std::string> action, std::optional<std::string> reward,
                          std::optional<long> maxEpisodeSteps, bool recordTrace) {
  StepEnvOptions o;
  o.environment = environment;
  if (action) {
    o.action = parseEnum(kActionKindNames, *action);
    if (!o.action) throw std::invalid_argument("action must be 'wheels' or 'steering', not '" + *action + "'");
  }
  if (reward) {
    const std::optional<RewardKind> kind = parseEnum(kRewardNames, *reward);
    if (!kind) {
      std::string known;
      for (const auto& n : kRewardNames) known += (known.empty() ? "" : ", ") + std::string(n.name);
      throw std::invalid_argument("reward must be one of " + known + ", not '" + *reward + "'");
    }
    o.reward = RewardFunction{*kind};
  }
  if (maxEpisodeSteps && *maxEpisodeSteps < 1) throw std::invalid_argument("max_episode_steps must be at least 1");
  o.maxEpisodeSteps = maxEpisodeSteps;
  o.recordTrace = recordTrace;
  return o;
}

/// Bounds as a float32 space holds them, rounded outward so that every observation stays inside.
std::array<double, kObservationSize> floatBounds(std::array<double, kObservationSize> values, bool upper) {
  for (double& v : values) v = upper ? floatAbove(v) : floatBelow(v);
  return values;
}

template <class T>
py::array_t<T> arrayOf(const std::array<double, kObservationSize>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  T* p = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) p[i] = static_cast<T>(values[i]);
  return out;
}

py::array_t<float> observationArray(const Observation& o) {
  py::array_t<float> out(static_cast<py::ssize_t>(kObservationSize));
  flattenObservation(o, std::span<float, kObservationSize>(out.mutable_data(), kObservationSize));
  return out;
}

/// A seed as Gymnasium takes it: a non-negative integer (numpy's too).
std::uint64_t seedOf(const py::handle& seed) {
  const py::int_ index = py::reinterpret_steal<py::int_>(PyNumber_Index(seed.ptr()));
  if (!index) {
    PyErr_Clear();
    throw std::invalid_argument("a seed must be a non-negative integer, not " + std::string(py::str(py::type::of(seed).attr("__name__"))));
  }
  if (index < py::int_(0) || index >= py::int_(1).attr("__lshift__")(64)) throw std::invalid_argument("a seed must be 0 to 2**64 - 1");
  return index.cast<std::uint64_t>();
}

/// "(3,)", "(2, 2)": an array's shape as numpy writes it.
std::string shapeText(const py::array& a) {
  std::string shape = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
  return shape + (a.ndim() == 1 ? ",)" : ")");
}

/// One env's action from Python: the wheel pair (any sequence or array of two numbers) or a
/// steering index (an int, a numpy integer or a one-element integer array).
StepOutcome stepFromPython(StepEnv& env, const py::handle& action) {
  if (env.actionKind() == ActionKind::Steering) {
    if (py::isinstance<py::array>(action)) {
      const auto a = py::reinterpret_borrow<py::array>(action);
      if (a.ndim() > 1 || a.size() != 1 || (a.dtype().kind() != 'i' && a.dtype().kind() != 'u')) {
        throw std::invalid_argument("a steering action is one integer index, not an array of shape " + shapeText(a) + " of " +
                                    std::string(py::str(a.dtype())));
      }
      return env.stepAction(a.attr("item")().cast<long>());
    }
    if (PyFloat_Check(action.ptr())) throw std::invalid_argument("a steering action is an integer index, not a float");
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(action.ptr()));
    if (!index) {
      PyErr_Clear();
      throw std::invalid_argument("a steering action is an integer index, not " + std::string(py::str(py::type::of(action).attr("__name__"))));
    }
    const long long value = PyLong_AsLongLong(index.ptr());
    if (value == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      throw std::invalid_argument("the steering action is out of range");
    }
    return env.stepAction(static_cast<long>(value));
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
  if (!a) {
    PyErr_Clear();
    throw std::invalid_argument("a wheel action is two numbers (left, right), cm/step");
  }
  if (a.ndim() != 1 || a.shape(0) != 2) throw std::invalid_argument("a wheel action has shape (2,) (left, right), not " + shapeText(a));
  return env.stepWith(std::span<const double>(a.data(), 2));
}

/// A picture of the episode so far: the trace image of the run's pictures.
py::array_t<std::uint8_t> renderEpisode(const Scenario& scenario, const StepEnv& env, std::shared_ptr<OffscreenContext>& context) {
#if GNPLAB_WITH_RENDER
  if (!context) context = std::make_shared<OffscreenContext>();
  TraceImageConfig options = scenario.render.trace;
  options.caption = scenario.name + " | " + std::string(backendName(scenario.world.backend)) + " | " + env.startName() + " | step " +
                    std::to_string(env.episodeSteps()) + " of " + std::to_string(env.maxEpisodeSteps());
  const TraceLayer layer{&env.trace(), ""};
  const Image image = renderTraceImage(*context, env.field(), std::span<const TraceLayer>(&layer, 1), options);
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(image.height), static_cast<py::ssize_t>(image.width), py::ssize_t{3}});
  std::uint8_t* p = out.mutable_data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height); i < n; ++i) {
    p[3 * i] = image.rgba[4 * i];
    p[3 * i + 1] = image.rgba[4 * i + 1];
    p[3 * i + 2] = image.rgba[4 * i + 2];
  }
  return out;
#else
  (void)scenario, (void)env, (void)context;
  throw std::runtime_error("this gnplab is built without pictures (GNPLAB_WITH_RENDER=OFF): render() cannot draw");
#endif
}

/// An env with the scenario it reads and, once it has drawn, its OSMesa context.
struct PyStepEnv {
  ScenarioHandle scenario;
  StepEnv env;
  std::shared_ptr<OffscreenContext> context;  ///< made at the first render()
};

/// A batch and the lock that keeps a second thread out while one steps it without the GIL.
struct PyStepEnvBatch {
  ScenarioHandle scenario;
  StepEnvBatch batch;
  std::mutex busy{};

  std::unique_lock<std::mutex> take() {
    std::unique_lock<std::mutex> lock(busy, std::try_to_lock);
    if (!lock) throw std::runtime_error("this VectorEnv is being stepped by another thread: give each thread its own");
    return lock;
  }
};

}  // namespace

void bindEnvs(py::module_& m) {
  m.attr("observation_names") = py::cast(std::vector<std::string>(kObservationNames.begin(), kObservationNames.end()));

  py::class_<PyStepEnv>(m, "StepEnv")
      .def(py::init([](const ScenarioHandle& scenario, const std::string& environment, std::optional<std::string> action,
                       std::optional<std::string> reward, std::optional<long> maxEpisodeSteps, bool recordTrace) {
             return new PyStepEnv{scenario, StepEnv(*scenario, envOptions(environment, action, reward, maxEpisodeSteps, recordTrace)), {}};
           }),
           py::arg("scenario"), py::arg("environment"), py::arg("action"), py::arg("reward"), py::arg("max_episode_steps"),
           py::arg("record_trace"))
      .def("seed", [](PyStepEnv& e, const py::handle& seed) { e.env.seed(seedOf(seed)); })
      .def("reset", [](PyStepEnv& e) { return observationArray(e.env.reset()); })
      .def("step",
           [](PyStepEnv& e, const py::handle& action) {
             const StepOutcome o = stepFromPython(e.env, action);
             return py::make_tuple(observationArray(e.env.observation()), o.reward, o.terminated, o.truncated);
           })
      .def("render", [](PyStepEnv& e) {
        if (!e.env.started()) throw std::logic_error("render() before reset(): there is no episode to draw");
        return renderEpisode(*e.scenario, e.env, e.context);
      })
      .def_property_readonly("action_kind", [](const PyStepEnv& e) { return std::string(enumName(kActionKindNames, e.env.actionKind())); })
      .def_property_readonly("actions_deg", [](const PyStepEnv& e) { return e.env.actionsDeg(); })
      .def_property_readonly("steering_speed", [](const PyStepEnv& e) { return e.env.steeringSpeed(); })
      .def_property_readonly("max_wheel_speed", [](const PyStepEnv& e) { return e.env.field().maxWheelSpeed; })
      .def_property_readonly("max_episode_steps", [](const PyStepEnv& e) { return e.env.maxEpisodeSteps(); })
      .def_property_readonly("episode_steps", [](const PyStepEnv& e) { return e.env.episodeSteps(); })
      .def_property_readonly("start_name", [](const PyStepEnv& e) { return e.env.startName(); })
      .def_property_readonly("observation_low", [](const PyStepEnv& e) { return arrayOf<float>(floatBounds(observationLow(e.env.field()), false)); })
      .def_property_readonly("observation_high", [](const PyStepEnv& e) { return arrayOf<float>(floatBounds(observationHigh(e.env.field()), true)); })
      .def_property_readonly("state", [](const PyStepEnv& e) {
        const WorldState& s = e.env.state();
        py::dict d;
        d["step"] = s.step;
        d["robot_position"] = py::make_tuple(s.robot.position.x(), s.robot.position.y());
        d["robot_heading_deg"] = s.robot.headingDeg;
        d["robot_speed"] = s.robot.speed;
        d["ball_position"] = py::make_tuple(s.ball.position.x(), s.ball.position.y());
        d["ball_velocity"] = py::make_tuple(s.ball.velocity.x(), s.ball.velocity.y());
        return d;
      }, "the world after the last reset or step, in double precision");

  py::class_<PyStepEnvBatch>(m, "StepEnvBatch")
      .def(py::init([](const ScenarioHandle& scenario, std::size_t count, const std::string& environment, std::optional<std::string> action,
                       std::optional<std::string> reward, std::optional<long> maxEpisodeSteps) {
             return new PyStepEnvBatch{scenario, StepEnvBatch(*scenario, envOptions(environment, action, reward, maxEpisodeSteps, false), count)};
           }),
           py::arg("scenario"), py::arg("count"), py::arg("environment"), py::arg("action"), py::arg("reward"), py::arg("max_episode_steps"))
      .def("reset",
           [](PyStepEnvBatch& b, const py::object& seed) {
             // None: every env goes on drawing; an integer s: env i gets s + i; a list: one each (None: goes on).
             std::vector<std::optional<std::uint64_t>> seeds;
             if (py::isinstance<py::list>(seed) || py::isinstance<py::tuple>(seed)) {
               for (const py::handle s : seed) seeds.push_back(s.is_none() ? std::nullopt : std::optional(seedOf(s)));
             } else if (!seed.is_none()) {
               const std::uint64_t s = seedOf(seed);
               if (s > ~std::uint64_t{0} - b.batch.size()) throw std::invalid_argument("a seed must leave room for one per env below 2**64");
               for (std::size_t i = 0; i < b.batch.size(); ++i) seeds.push_back(s + i);
             }
             py::array_t<float> obs({static_cast<py::ssize_t>(b.batch.size()), static_cast<py::ssize_t>(kObservationSize)});
             const std::span<float> out(obs.mutable_data(), static_cast<std::size_t>(obs.size()));
             {
               const auto lock = b.take();
               py::gil_scoped_release release;
               b.batch.reset(seeds, out);
             }
             return obs;
           })
      .def("step",
           [](PyStepEnvBatch& b, const py::handle& actions) {
             const auto n = static_cast<py::ssize_t>(b.batch.size());
             const auto width = static_cast<py::ssize_t>(b.batch.actionWidth());
             const py::array given = py::module_::import("numpy").attr("asarray")(actions);
             if (width == 1 && given.dtype().kind() != 'i' && given.dtype().kind() != 'u') {
               throw std::invalid_argument("steering actions are integer indices, not " + std::string(py::str(given.dtype())));
             }
             const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(given);
             if (!a) {
               PyErr_Clear();
               throw std::invalid_argument("actions must be an array of numbers");
             }
             const bool shaped = width == 2 ? a.ndim() == 2 && a.shape(0) == n && a.shape(1) == 2 : a.ndim() == 1 && a.shape(0) == n;
             if (!shaped) {
               throw std::invalid_argument("actions have shape " + std::string(width == 2 ? "(" + std::to_string(n) + ", 2)" : "(" + std::to_string(n) + ",)") +
                                           ", not " + shapeText(a));
             }
             py::array_t<float> obs({n, static_cast<py::ssize_t>(kObservationSize)});
             py::array_t<double> rewards(n);
             py::array_t<bool> terminated(n), truncated(n);
             {
               const auto lock = b.take();
               py::gil_scoped_release release;
               b.batch.step(std::span<const double>(a.data(), static_cast<std::size_t>(a.size())),
                            std::span<float>(obs.mutable_data(), static_cast<std::size_t>(obs.size())),
                            std::span<double>(rewards.mutable_data(), b.batch.size()), std::span<bool>(terminated.mutable_data(), b.batch.size()),
                            std::span<bool>(truncated.mutable_data(), b.batch.size()));
             }
             return py::make_tuple(obs, rewards, terminated, truncated);
           })
      .def_property_readonly("size", [](const PyStepEnvBatch& b) { return b.batch.size(); })
      .def_property_readonly("action_width", [](const PyStepEnvBatch& b) { return b.batch.actionWidth(); })
      .def_property_readonly("action_kind", [](PyStepEnvBatch& b) { return std::string(enumName(kActionKindNames, b.batch.env(0).actionKind())); })
      .def_property_readonly("actions_deg", [](PyStepEnvBatch& b) { return b.batch.env(0).actionsDeg(); })
      .def_property_readonly("max_wheel_speed", [](PyStepEnvBatch& b) { return b.batch.env(0).field().maxWheelSpeed; })
      .def_property_readonly("observation_low", [](PyStepEnvBatch& b) { return arrayOf<float>(floatBounds(observationLow(b.batch.env(0).field()), false)); })
      .def_property_readonly("observation_high", [](PyStepEnvBatch& b) { return arrayOf<float>(floatBounds(observationHigh(b.batch.env(0).field()), true)); });
}

}  // namespace gnplab::python
