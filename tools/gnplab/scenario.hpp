#pragma once
/// A scenario: one experiment described in YAML (format version 1). Every number the
/// thesis leaves open has its default here and in the README's table of keys.
#include <cstdint>
#include <memory>
#include <string>

#include "controllers/chase_controller.hpp"
#include "controllers/constant_controller.hpp"
#include "controllers/fuzzy_controller.hpp"
#include "controllers/fuzzy_rl_controller.hpp"
#include "render/plot.hpp"
#include "render/trace_image.hpp"
#include "sim/metrics.hpp"
#include "sim/reward.hpp"
#include "sim/world_factory.hpp"

namespace gnplab {

inline constexpr int kScenarioFormatVersion = 1;

enum class ControllerType { Constant, Chase, Fuzzy, FuzzyRl };

/// Which controller drives the robot, and the parameters of each kind.
struct ControllerSpec {
  ControllerType type = ControllerType::Chase;
  ConstantParams constant;
  ChaseParams chase;
  FuzzyControllerParams fuzzy;
  FuzzyRlParams fuzzyRl;
  std::string qTablePath;  ///< the trained table fuzzyRl started from ("" = none)
};

/// What a run writes into its output folder.
struct OutputSpec {
  bool summaryJson = true;  ///< summary.json
  bool traceCsv = true;     ///< trace.csv
  bool tracePng = true;     ///< trace.png
  bool windowPlot = true;   ///< windows_ball_angle.png and .csv, when windows are on
};

/// How pictures are drawn.
struct RenderSpec {
  TraceImageOptions trace;  ///< trace.png (the caption is filled in by the run)
  PlotOptions plot;         ///< every plot's size
};

struct Scenario {
  std::string sourcePath;   ///< the file it was read from
  std::string name;         ///< defaults to the file's stem
  std::string description;
  WorldConfig world;
  StartState start;
  ControllerSpec controller;
  RewardFunction reward;    ///< task.reward: what online learners learn from
  long steps = 1000;
  std::uint64_t seed = 1;
  MetricsOptions metrics;
  OutputSpec output;
  RenderSpec render;
};

/// Read and validate a scenario file; throws ConfigError (file:line:column, key, expectation).
Scenario loadScenario(const std::string& path);
/// The same from text, under a display name (tests).
Scenario parseScenario(const std::string& text, const std::string& displayName);

/// A fresh controller as the scenario describes it.
std::unique_ptr<Controller> makeController(const Scenario& scenario);
/// "constant", "chase", "fuzzy" or "fuzzy_rl".
std::string_view controllerTypeName(ControllerType type);

}  // namespace gnplab
