// libFuzzer target: the checkpoint reader, and restoring what it read into the main job's evolution
// (chapter 5) or, a training checkpoint, into chapter 4's Fuzzy-RL controller.
#include "evolution/gnp_evaluator.hpp"
#include "evolution/gnp_evolution.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gnplab::Scenario s = gnplab::loadScenario(GNPLAB_SOURCE_DIR "/scenarios/default.yaml");
  static gnplab::evolution::GnpEvaluator evaluator({s.world, s.task, s.evolution->fitness}, *s.controller.gnp, 1);
  static const gnplab::Scenario training = gnplab::loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
  const std::string& path = gnplab::fuzz::writeInput(data, size, ".yaml");
  gnplab::fuzz::acceptReaderErrors([&] {
    gnplab::Checkpoint c = gnplab::readCheckpoint(path);
    if (c.training) {
      try {
        training.controller.make()->restoreLearnedState(c.training->learned);
      } catch (const std::invalid_argument&) {
      }
      return;
    }
    gnplab::evolution::GnpEvolution evolution(s.evolution->generation, s.controller.gnp->library, evaluator, s.seed);
    try {
      evolution.restore(std::move(c.state));  // refuses what does not fit, with std::invalid_argument
    } catch (const std::invalid_argument&) {
    }
  });
  return 0;
}
