#pragma once
/// Test helpers: a scenario's controller, typed, and its first environment.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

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

}  // namespace gnplab::test
