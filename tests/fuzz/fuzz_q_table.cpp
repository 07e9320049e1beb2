// libFuzzer target: the Q-table reader, for the chapter 4 controller (three state variables, 105 states).
#include <memory>

#include "controllers/fuzzy_rl_controller.hpp"
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/scenario/q_table_file.hpp"
#include "tools/scenario/scenario.hpp"

namespace {

const gnplab::FuzzyRlConfig& params() {
  static const gnplab::FuzzyRlConfig p = [] {
    const gnplab::Scenario s = gnplab::loadScenario(GNPLAB_SOURCE_DIR "/scenarios/ch4_fuzzy_rl_walls.yaml");
    const std::unique_ptr<gnplab::Controller> c = s.controller.make();
    return dynamic_cast<const gnplab::FuzzyRlController&>(*c).params();
  }();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const gnplab::FuzzyRlConfig& p = params();
  const std::string& path = gnplab::fuzz::writeInput(data, size, ".yaml");
  gnplab::fuzz::acceptReaderErrors([&] { (void)gnplab::readQTable(path, p); });
  return 0;
}
