#pragma once
/// `gnplab compare`: the same episodes on the kinematic model and on Box2D — with the same
/// controller (closed loop) or the same recorded wheel commands (open loop) — and how far
/// they are apart, step by step and in their behaviour metrics.
#include <array>
#include <functional>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/trace_deviation.hpp"
#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/run.hpp"

namespace gnplab {

/// The two backends in the order every comparison lists them.
inline constexpr std::array<Backend, 2> kComparedBackends{Backend::Kinematic, Backend::Box2D};

struct CompareConfig {
  double apartCm = 5.0;  ///< robots further apart than this have diverged (firstStepRobotApart) [ours]
  /// Asked between generations and every 256 steps: true ends the comparison (RunStopped).
  std::function<bool()> stopRequested;
};

struct CompareResult {
  bool replay = false;       ///< open loop (recorded commands) rather than a controller
  Backend source = Backend::Kinematic;  ///< where the controller learned or evolved
  /// What ran: "the controller trained on kinematic, frozen, on the held-out tests", …
  std::string basis;
  /// [0] kinematic, [1] Box2D: the compared episodes only, in the same order on both.
  std::array<RunResult, 2> runs;
  /// Per compared episode: kinematic against Box2D.
  std::vector<std::vector<StepDeviation>> deviations;
  std::vector<DeviationSummary> summaries;
  /// A replay: the recording, and each backend's replay against it.
  std::optional<Trace> recording;
  std::array<DeviationSummary, 2> fromRecording{};
};

/// Closed loop. A scenario with held-out tests: its controller learns (or evolves, choosing as
/// `gnplab run` does) on the scenario's backend, then runs the tests, unchanged, on both. A
/// scenario without tests: both backends run its environments from the same fresh controller
/// (a learner learns on each). `onGeneration` reports an evolution's progress.
CompareResult compareController(const Scenario& scenario, const CompareConfig& config, const GenerationCallback& onGeneration = {});

/// Open loop: the recording's wheel commands from its first row's state, on both backends,
/// with the scenario's world. Throws std::invalid_argument for a trace that skips steps.
CompareResult compareReplay(const Scenario& scenario, const Trace& recording, const std::string& name, const CompareConfig& config);

}  // namespace gnplab
