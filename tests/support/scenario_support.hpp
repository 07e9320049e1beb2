#pragma once
/// Test helpers: a scenario's controller, typed, and its first environment.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/metrics.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::test {

/// The scenario's controller as its concrete type; throws if it is another kind.
template <class C>
std::unique_ptr<C> makeControllerAs(const Scenario& s) {
  std::unique_ptr<Controller> c = s.controller.make();
  auto* typed = dynamic_cast<C*>(c.get());
  if (typed == nullptr) throw std::logic_error("the scenario's controller is a " + s.controller.type);
  c.release();
  return std::unique_ptr<C>(typed);
}

/// The start state of the scenario's first environment.
inline const StartState& firstStart(const Scenario& s) { return s.task.environments.front().start; }
inline long firstSteps(const Scenario& s) { return s.task.environments.front().steps; }

/// Equal metric by metric, a metric without a value (NaN) equal to itself.
inline bool sameMetrics(const MetricValues& a, const MetricValues& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  }
  return true;
}

/// A shipped scenario file's settings, to compare a variant with the scenario it varies: its
/// lines without comments, blank lines and the lines that start with one of `skip`.
inline std::string scenarioSettings(const std::string& file, const std::vector<std::string>& skip) {
  std::ifstream in(std::string(GNPLAB_SOURCE_DIR "/scenarios/") + file);
  if (!in) throw std::runtime_error("cannot read scenarios/" + file);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line[first] == '#') continue;
    bool skipped = false;
    for (const std::string& s : skip) skipped = skipped || line.rfind(s, 0) == 0;
    if (!skipped) out += line + "\n";
  }
  return out;
}

}  // namespace gnplab::test
