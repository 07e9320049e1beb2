// libFuzzer target: the GNP individual reader, for the main job's node list (chapter 5).
#include "controllers/gnp/gnp_controller.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/scenario/gnp_individual_file.hpp"
#include "tools/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const gnplab::Scenario scenario = gnplab::loadScenario(GNPLAB_SOURCE_DIR "/scenarios/default.yaml");
  const std::string& path = gnplab::fuzz::writeInput(data, size, ".yaml");
  gnplab::fuzz::acceptReaderErrors([&] {
    const gnplab::gnp::Individual ind = gnplab::readGnpIndividual(path, *scenario.controller.gnp->library);
    gnplab::gnp::checkIndividual(ind, *scenario.controller.gnp->library);  // what it read must fit
  });
  return 0;
}
