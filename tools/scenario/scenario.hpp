#pragma once
/// A scenario: one experiment described in YAML. Format version 2 adds the task (several
/// environments, a termination rule, held-out test environments); version 1 files load
/// unchanged. Every number the thesis leaves open has its default here and in docs/scenarios.md.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "render/picture_config.hpp"
#include "evolution/gnp_evolution.hpp"
#include "sim/task.hpp"
#include "sim/metrics.hpp"
#include "sim/reward.hpp"
#include "sim/termination.hpp"
#include "sim/world_factory.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/controller_registry.hpp"

namespace gnplab {

inline constexpr int kScenarioFormatVersion = 2;  ///< the newest format; 1 still loads

/// What a run writes into its output folder.
/// output.fitness_plot: what fitness.png draws.
inline constexpr std::array<EnumName<PictureFormat>, 3> kPictureFormatNames{
    {{PictureFormat::Png, "png"}, {PictureFormat::Svg, "svg"}, {PictureFormat::Both, "both"}}};
inline constexpr std::array<EnumName<bool>, 2> kFitnessPlotNames{{{false, "best_mean_worst"}, {true, "top3"}}};

struct OutputConfig {
  bool summaryJson = true;  ///< summary.json
  bool traceCsv = true;     ///< trace.csv (one per environment)
  bool tracePng = true;     ///< trace.png
  bool windowPlot = true;   ///< windows_ball_angle.png and .csv, when windows are on
  bool testTraceImages = false;  ///< one image per test environment and a contact sheet of them all
  bool fitnessTop3 = false;      ///< fitness.png: the three fittest (Figs. 5.12, 5.13) instead of best, mean, worst (Fig. 3.20)
  bool replay = true;            ///< replay.html: the traces animated (needs trace_csv)
};

/// How pictures are drawn.
struct RenderConfig {
  TraceImageConfig trace;  ///< trace.png (the caption is filled in by the run)
  PlotConfig plot;         ///< every plot's size
  PictureFormat format = PictureFormat::Both;  ///< every picture as PNG, SVG or both
};

/// How the individual an evolution run hands out is chosen among its fittest: by a
/// measurement on the held-out test environments, never by training fitness alone.
enum class ChoiceMeasure {
  PursuitScore,       ///< desired-speed fraction + (1 − mean |angle from ball| / 180), in [0, 2] [ours]
  BallAngle,          ///< the smallest mean |angle from ball|
  DesiredSpeed,       ///< the largest desired-speed fraction
  WallsPursuitScore,  ///< the pursuit score − steps touching a wall / 100 [ours]: 100 steps pinned cost a whole point
};
inline constexpr std::array<EnumName<ChoiceMeasure>, 4> kChoiceMeasureNames{{{ChoiceMeasure::PursuitScore, "pursuit_score"},
                                                                          {ChoiceMeasure::BallAngle, "mean_abs_ball_angle_deg"},
                                                                          {ChoiceMeasure::DesiredSpeed, "desired_speed_fraction"},
                                                                          {ChoiceMeasure::WallsPursuitScore, "walls_pursuit_score"}}};

/// An evolution run (the scenario key `evolution`; the controller is the GNP whose node list
/// the individuals share).
struct EvolutionSettings {
  evolution::EvolutionConfig generation;
  evolution::FitnessConfig fitness;
  int threads = 0;  ///< evaluator threads; 0: all cores (results do not depend on it)
  /// Answer offspring that agree with an earlier deterministic evaluation on everything it read
  /// from the cache (evolution/evaluation_cache.hpp): exact, so results do not depend on it.
  bool evaluationCache = true;
  int top = 5;      ///< the fittest individuals re-tested on the test environments (Table 3.5)
  ChoiceMeasure choose = ChoiceMeasure::PursuitScore;
};

struct Scenario {
  std::string sourcePath;   ///< the file it was read from
  int formatVersion = kScenarioFormatVersion;
  std::string name;         ///< defaults to the file's stem
  std::string description;
  WorldConfig world;
  ControllerConfig controller;
  TaskConfig task;
  std::uint64_t seed = 1;
  MetricsConfig metrics;
  OutputConfig output;
  RenderConfig render;
  std::optional<EvolutionSettings> evolution;  ///< present: `gnplab run` evolves the GNP controller
  std::string resolvedYaml;  ///< the file with every default filled in (scenario.resolved.yaml)
  std::vector<InputFile> inputs;  ///< the other files it read (trained tables, individuals), in order, with their digests
  std::vector<std::string> warnings;  ///< valid but will not do all it asks ("file:line:col: warning: ...")
};

/// The largest seed (run.seed, --seed, --first-seed): YAML integers are signed 64-bit.
inline constexpr std::uint64_t kMaxSeed = static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
/// The most steps an episode may have (run.steps, an environment's steps, --steps).
inline constexpr long kMaxSteps = 100'000'000;

/// Command-line settings that take precedence over the file. They are written into the
/// document before it is read, so they obey the same rules as the keys they replace.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed{};  ///< run.seed
  std::optional<Backend> backend{};     ///< world.backend
  std::optional<long> steps{};          ///< run.steps and every environment's steps
  std::optional<int> threads{};         ///< evolution.threads (scenarios that evolve)
  std::optional<PictureFormat> format{};  ///< render.format
};

/// Read and validate a scenario file; throws ConfigError (file:line:column, key, expectation).
Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides = {},
                      const ControllerRegistry& registry = builtinControllers());
/// The same from text, under a display name (tests).
Scenario parseScenario(const std::string& text, const std::string& displayName, const ScenarioOverrides& overrides = {},
                       const ControllerRegistry& registry = builtinControllers());

/// The scenario with `overrides` applied as loadScenario applies them: its resolved YAML
/// re-read with them, so that every field and scenario.resolved.yaml (which a checkpoint
/// stores, and a resume runs) describe one experiment. Change a loaded scenario this way, never
/// by assigning its fields. Threads not overridden stay as they were.
Scenario withOverrides(const Scenario& scenario, const ScenarioOverrides& overrides,
                       const ControllerRegistry& registry = builtinControllers());

/// The caption of a trace picture of `steps` steps that draws `drawn` of its `episodes`: "name |
/// backend | controller | seed S | N steps", then " | held-out tests" for the tests and " | D of
/// E episodes drawn" when it draws fewer than all (the run's pictures and validate's size check).
std::string traceCaption(const Scenario& scenario, long steps, std::size_t drawn, std::size_t episodes, bool test = false);

/// The total number of steps of the task's environments.
long totalSteps(const TaskConfig& task);

}  // namespace gnplab
