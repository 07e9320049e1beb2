#include "tools/scenario/fuzzy_config.hpp"

#include <gtest/gtest.h>

#include "tools/scenario/scenario.hpp"

namespace gnplab {

namespace {

const char* kSystem = R"(and: min
inputs:
  - name: ball_angle_deg
    range: [-180, 180]
    terms:
      - {name: L, shape: left_shoulder, points: [-90, 0]}
      - {name: Z, shape: triangle, points: [-90, 0, 90]}
      - {name: R, shape: right_shoulder, points: [0, 90]}
  - name: ball_distance_cm
    range: [0, 300]
    terms:
      - {name: NEAR, shape: left_shoulder, points: [10, 50]}
      - {name: FAR, shape: right_shoulder, points: [10, 50]}
output:
  name: turn_deg
  terms: {Hard Left: 20, Left: 10, Zero: 0, Right: -10, Hard Right: -20}
table:
  L: [Hard Left, Left]
  Z: [Zero, Zero]
  R: [Hard Right, Right]
)";

FuzzySystem read(const std::string& text) { return readFuzzySystem(ConfigNode::loadString(text, "f.yaml"), "steering"); }

std::string errorOf(const std::string& text) {
  try {
    (void)read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(FuzzyConfig, ReadsATableWithMultiWordTerms) {
  const FuzzySystem s = read(kSystem);
  EXPECT_EQ(s.inputs().size(), 2u);
  EXPECT_EQ(s.rules().size(), 6u);
  EXPECT_EQ(s.evaluate({-180.0, 0.0}), 20.0);
  EXPECT_EQ(s.evaluate({180.0, 100.0}), -10.0);
  EXPECT_EQ(s.evaluate({0.0, 5.0}), 0.0);
}

TEST(FuzzyConfig, TextRulesAddToTheTable) {
  const FuzzySystem s = read(std::string(kSystem) +
                             "rules:\n  - if ball_angle_deg is L and ball_distance_cm is NEAR then turn_deg is Zero with 0.5\n"
                             "  - if ball_distance_cm is FAR then turn_deg is Right\n");
  ASSERT_EQ(s.rules().size(), 8u);
  EXPECT_EQ(s.rules()[6].weight, 0.5);
  EXPECT_EQ(s.rules()[7].terms[0], FuzzyRule::kAny);
  // angle −180 (L = 1), distance 0 (NEAR = 1): Hard Left (20) at 1 and Zero at 0.5 → 20/1.5.
  EXPECT_DOUBLE_EQ(s.evaluate({-180.0, 0.0}), 20.0 / 1.5);
}

TEST(FuzzyConfig, TableSizeMismatchesAreLocated) {
  EXPECT_NE(errorOf(replace(kSystem, "Z: [Zero, Zero]", "Z: [Zero]")).find("f.yaml:19:6: error: table.Z: expected 2 cells, one per term of ball_distance_cm, got 1"),
            std::string::npos)
      << errorOf(replace(kSystem, "Z: [Zero, Zero]", "Z: [Zero]"));
  EXPECT_NE(errorOf(replace(kSystem, "  Z: [Zero, Zero]\n", "")).find("table: the table has no row for term 'Z'"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kSystem, "Z: [Zero, Zero]", "Q: [Zero, Zero]")).find("table.Q: 'Q' is not a term of ball_angle_deg"),
            std::string::npos);
}

TEST(FuzzyConfig, UnknownTermNamesAreLocated) {
  const std::string e = errorOf(replace(kSystem, "R: [Hard Right, Right]", "R: [Hard Right, Rihgt]"));
  EXPECT_NE(e.find("f.yaml:20:19: error: table.R[1]: 'Rihgt' is not a term of the output turn_deg"), std::string::npos) << e;
  const std::string rule = errorOf(std::string(kSystem) + "rules:\n  - if ball_angle_deg is X then turn_deg is Zero\n");
  EXPECT_NE(rule.find("rules[0]: rule 'if ball_angle_deg is X then turn_deg is Zero': 'X' is not a term of ball_angle_deg"),
            std::string::npos)
      << rule;
  EXPECT_NE(errorOf(std::string(kSystem) + "rules:\n  - when it rains\n").find("expected 'if <input> is <term>"), std::string::npos);
}

TEST(FuzzyConfig, UncoveredRangesAndBadShapesAreErrors) {
  const std::string gap = errorOf(replace(kSystem, "{name: FAR, shape: right_shoulder, points: [10, 50]}",
                                          "{name: FAR, shape: right_shoulder, points: [60, 90]}"));
  EXPECT_NE(gap.find("inputs[1].terms: the terms leave part of the range uncovered"), std::string::npos) << gap;
  EXPECT_NE(errorOf(replace(kSystem, "points: [-90, 0, 90]", "points: [-90, 0]")).find("a triangle takes 3 points"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kSystem, "points: [-90, 0, 90]", "points: [0, -90, 90]")).find("a triangle needs a <= b <= c"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kSystem, "shape: triangle", "shape: blob")).find("expected triangle, trapezoid, left_shoulder, right_shoulder or gaussian"),
            std::string::npos);
  EXPECT_NE(errorOf(replace(kSystem, "range: [0, 300]", "range: [300, 0]")).find("inputs[1].range: expected min < max"),
            std::string::npos);
}

TEST(FuzzyConfig, AFuzzyControllerInputMustBeAnObservation) {
  std::string scenario = "version: 1\ncontroller:\n  type: fuzzy\n  steering:\n";
  std::string system = replace(kSystem, "name: ball_distance_cm", "name: pressure");
  for (std::size_t at = 0; (at = system.find('\n', at)) != std::string::npos && at + 1 < system.size(); at += 5) {
    system.insert(at + 1, "    ");
  }
  scenario += "    " + system;
  try {
    (void)parseScenario(scenario, "s.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.steering.inputs: input 'pressure' is not an observation quantity"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace gnplab
