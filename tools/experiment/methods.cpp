#include "tools/experiment/methods.hpp"

#include <algorithm>

#include "sim/csv.hpp"

namespace gnplab {

SweepConfig methodsSweep(const MethodsFile& methods, SweepConfig base, const std::optional<std::string>& testsFrom) {
  std::vector<std::string> paths;
  for (const MethodEntry& m : methods.methods) paths.push_back(m.scenario);
  base.scenarios = loadSweepScenarios(paths);
  if (const std::optional<std::string> suite = testsFrom ? testsFrom : methods.testsFrom) base.testsFrom = loadScenario(*suite);
  return base;
}

}  // namespace gnplab
