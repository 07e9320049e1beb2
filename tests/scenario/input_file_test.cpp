// Reading what a user hands gnplab: a trace for a picture is read in bounded memory whatever its
// length (render held every row: 125 bytes a row, 1.2 GB for 10^7 rows).
#include <gtest/gtest.h>

#include <fstream>

#include "sim/trace.hpp"
#include "tests/support/cli_support.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/input_file.hpp"

using namespace gnplab;
using namespace gnplab::test;

TEST_F(Cli, ATracePictureKeepsEveryKthStepAndTheLastInBoundedRows) {
  Trace full;
  for (long s = 0; s <= 120'000; ++s) full.rows.push_back({s, 1.0 + static_cast<double>(s % 7), 2.0, 90.0, 1.0, 1.0, 1.0, 3.0, 4.0});
  const fs::path path = dir / "long.csv";
  std::ofstream(path) << traceToCsv(full);
  // 120 001 rows at most 50 000: every 3rd step, as a run draws an episode of 120 000 steps.
  const Trace picture = readTracePicture(path.string(), 0, 1'000'000, 50'000);
  EXPECT_EQ(picture.stride, TraceRecorder(120'000).trace().stride);
  EXPECT_EQ(picture.stride, 3);
  ASSERT_EQ(picture.rows.size(), 40'001u);
  for (std::size_t i = 0; i < picture.rows.size(); ++i) EXPECT_EQ(picture.rows[i].step, static_cast<long>(3 * i)) << i;
  // A range: its own steps, every k-th of them from its first, and its last.
  const Trace range = readTracePicture(path.string(), 1000, 1009, 4);
  EXPECT_EQ(range.stride, 3);
  std::vector<long> steps;
  for (const TraceRow& r : range.rows) steps.push_back(r.step);
  EXPECT_EQ(steps, (std::vector<long>{1000, 1003, 1006, 1009}));
  // A short trace is read whole; a bad row is still found, wherever it is.
  EXPECT_EQ(readTracePicture(path.string(), 0, 10, 50'000).rows.size(), 11u);
  std::ofstream(path, std::ios::app) << "120001,1,x,3,4,5,6,7,8\n";
  try {
    (void)readTracePicture(path.string(), 0, 10, 50'000);
    ADD_FAILURE() << "a bad row past the range was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("long.csv:120003:"), std::string::npos) << e.what();
  }
}
