#include "sim/trace.hpp"
#include "sim/csv.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

namespace gnplab {

TEST(TraceCsv, RoundTripsExactly) {
  Trace t;
  t.rows.push_back({0, 110, 90, 90, 0, 0, 0, 25, 90});
  t.rows.push_back({1, 109.57738173825931, 90.1 / 3, 115.000000001, 1e-300, -0.48352986419517996, 2.48, 41.2, 139.4});
  std::istringstream in(traceToCsv(t));
  const Trace back = parseTraceCsv(in, "t.csv");
  ASSERT_EQ(back.rows.size(), 2u);
  EXPECT_EQ(back.rows[1].step, 1);
  EXPECT_EQ(back.rows[1].robotX, t.rows[1].robotX);
  EXPECT_EQ(back.rows[1].robotY, t.rows[1].robotY);
  EXPECT_EQ(back.rows[1].headingDeg, t.rows[1].headingDeg);
  EXPECT_EQ(back.rows[1].speed, t.rows[1].speed);
  EXPECT_EQ(back.rows[1].leftWheel, t.rows[1].leftWheel);
  EXPECT_EQ(back.rows[1].ballY, t.rows[1].ballY);
}

TEST(TraceCsv, BadInputNamesTheLineAndColumn) {
  const auto error = [](const std::string& text) {
    std::istringstream in(text);
    try {
      (void)parseTraceCsv(in, "t.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string header = std::string(kTraceCsvHeader) + "\n";
  EXPECT_EQ(error(""), "t.csv:1: empty file, expected the trace header '" + std::string(kTraceCsvHeader) + "'");
  EXPECT_NE(error("a,b\n").find("t.csv:1: expected the trace header"), std::string::npos);
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,8\n1,1,x,3,4,5,6,7,8\n"), "t.csv:3: column 'robot_y': expected a number, got 'x'");
  EXPECT_EQ(error(header + "0,1,2\n"), "t.csv:2: expected 9 columns, found 3");
  EXPECT_EQ(error(header + "0,1,2,3,4,5,6,7,8,9\n"), "t.csv:2: expected 9 columns, found more");
}

TEST(Csv, FieldsThatNeedItAreQuoted) {
  EXPECT_EQ(csvField("plain_name"), "plain_name");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
}

}  // namespace gnplab
