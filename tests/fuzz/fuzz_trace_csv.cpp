// libFuzzer target: the trace CSV reader (gnplab render, gnplab compare --replay).
#include "tests/fuzz/fuzz_support.hpp"
#include "tools/scenario/input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = gnplab::fuzz::writeInput(data, size, ".csv");
  gnplab::fuzz::acceptReaderErrors([&] { (void)gnplab::readTraceFile(path); });
  return 0;
}
