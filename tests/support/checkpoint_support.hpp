#pragma once
/// What the checkpoint and resume tests share (tests/experiment/checkpoint_test.cpp in process,
/// tests/cli/resume_test.cpp through the gnplab command).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/cli_support.hpp"

#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/run.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include <optional>
#include "evolution/gnp_evolution.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::test {

inline const std::string kShippedScenarios = GNPLAB_SOURCE_DIR "/scenarios/";

/// A scenario's text with `key: value` replaced at its first occurrence.
inline std::string withValue(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find(key + ": ");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t from = at + key.size() + 2;
  return text.replace(from, text.find('\n', from) - from, value);
}

inline const RunRecording kNoFiles{.keepTraces = false, .traceFolder = {}};

/// Everything of two generations' figures but their wall time.
inline void expectSameGeneration(const evolution::GenerationStats& a, const evolution::GenerationStats& b) {
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.best, b.best) << a.generation;
  EXPECT_EQ(a.mean, b.mean) << a.generation;
  EXPECT_EQ(a.worst, b.worst) << a.generation;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(a.top[k] == b.top[k] || (std::isnan(a.top[k]) && std::isnan(b.top[k])));
  EXPECT_EQ(a.hillClimbed, b.hillClimbed);
  EXPECT_EQ(a.bestBeforeHillClimbing, b.bestBeforeHillClimbing);
  EXPECT_EQ(a.hillClimbEvaluations, b.hillClimbEvaluations);
  EXPECT_EQ(a.hillClimbSkipped, b.hillClimbSkipped);
  EXPECT_EQ(a.skipped, b.skipped);
}

/// Chapter 5's scenario cut to `generations` (hill climbing at 1, 6, ...), with `threads`.
inline Scenario shortEvolution(int generations, int threads) {
  const std::string text = withValue(readFile(kShippedScenarios + "ch5_gnp_fuzzy_rl.yaml"), "  generations", std::to_string(generations));
  ScenarioOverrides o;
  o.threads = threads;
  return parseScenario(text, kShippedScenarios + "ch5_gnp_fuzzy_rl.yaml", o);
}

/// Stop after `after` generations; keep the checkpoint written then.
inline EvolutionResult interruptedAfter(const Scenario& s, int after, std::optional<Checkpoint>& written) {
  int done = 0;
  EvolutionControl control;
  control.stopRequested = [&] { return done >= after; };
  control.writeCheckpoint = [&](const Checkpoint& c) { written = c; };
  return runEvolution(s, kNoFiles, [&](const evolution::GenerationStats&) { ++done; }, control);
}

/// Chapter 4's training cut to `episodes` random episodes of 500 steps (resolved: absolute
/// paths), on `backend`, with `output` for its output section's flags.
inline std::string shortTrainingText(int episodes, const std::string& backend, const std::string& traceCsv = "true") {
  std::string text = loadScenario(kShippedScenarios + "ch4_fuzzy_rl_walls.yaml").resolvedYaml;
  text = withValue(text, "  backend", backend);
  text = withValue(text, "  random_environments", "{count: " + std::to_string(episodes) + ", seed: 11, steps: 500, robot_speed: 0}");
  text = withValue(text, "  trace_csv", traceCsv);
  for (const char* key : {"  test_trace_images", "  window_plot"}) text = withValue(text, key, "false");
  return text;
}

/// An output folder's files, each as text, with how the run ran taken out: the last two columns
/// of generations.csv (the evaluations the cache answered, which a resumed run's empty cache
/// changes, and each generation's wall time) and summary.json's `execution` (wall times, rates,
/// threads, cache: a run may be resumed on another thread count). Nothing else may differ.
inline std::map<std::string, std::string> outputsWithoutTimes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_directory()) continue;  // front/: its files by their relative names
    const std::string name = fs::relative(e.path(), dir).string();
    std::string text = readFile(e.path());
    if (name == "generations.csv") {
      std::string cut;
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);) {
        const std::string withoutTime = line.substr(0, line.rfind(','));
        cut += withoutTime.substr(0, withoutTime.rfind(',')) + "\n";
      }
      text = cut;
    } else if (name == "summary.json") {
      nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
      EXPECT_EQ(j.erase("execution"), 1u);
      text = j.dump(1);
    }
    files[name] = text;
  }
  return files;
}

inline void expectSameOutputs(const fs::path& a, const fs::path& b) {
  const auto x = outputsWithoutTimes(a), y = outputsWithoutTimes(b);
  ASSERT_GE(x.size(), 5u);
  EXPECT_EQ(x.size(), y.size());
  for (const auto& [name, text] : x) {
    const auto other = y.find(name);
    if (other == y.end()) {
      ADD_FAILURE() << name << " is missing from " << b;
    } else {
      const auto at = std::mismatch(text.begin(), text.end(), other->second.begin(), other->second.end());
      EXPECT_TRUE(text == other->second) << name << " differs between " << a << " and " << b << " at byte "
                                         << (at.first - text.begin()) << ": "
                                         << text.substr(static_cast<std::size_t>(std::max<long>(0, at.first - text.begin() - 80)), 160);
    }
  }
}

}  // namespace gnplab::test
