// Evolve a GNP controller from a scenario file with the installed gnplab library, and check
// what came back: consumer SCENARIO.yaml
#include <cmath>
#include <cstdio>

#include <gnplab/tools/experiment/evolution_run.hpp>
#include <gnplab/tools/scenario/scenario.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer SCENARIO.yaml\n");
    return 2;
  }
  const gnplab::Scenario scenario = gnplab::loadScenario(argv[1]);
  const gnplab::EvolutionResult result = gnplab::runEvolution(scenario, gnplab::RunRecording{.keepTraces = false}, {});

  const int generations = scenario.evolution->generation.generations;
  const bool ran = static_cast<int>(result.generations.size()) == generations && !result.interrupted;
  const bool chosen = !result.tested.empty() && std::isfinite(result.tested.front().score);
  const bool improved = result.generations.back().best >= result.generations.front().best;  // elites are kept
  std::printf("%d generations, best fitness %.3f -> %.3f, chosen individual %zu (test score %.3f)\n", generations,
              result.generations.front().best, result.generations.back().best, result.tested.front().index, result.tested.front().score);
  return ran && chosen && improved ? 0 : 1;
}
