// libFuzzer target: the scenario loader (YAML text → a validated Scenario).
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = gnplab::fuzz::writeInput(data, size, ".yaml");
  gnplab::fuzz::acceptReaderErrors([&] { (void)gnplab::loadScenario(path); });
  return 0;
}
