#include "controllers/fuzzy/fuzzy_system.hpp"

#include <gtest/gtest.h>

namespace gnplab {

namespace {

LinguisticVariable distance() {
  return LinguisticVariable("distance", 0, 100,
                            {{"NEAR", Membership::leftShoulder(10, 20)},
                             {"MEDIUM", Membership::triangle(10, 20, 30)},
                             {"FAR", Membership::rightShoulder(20, 30)}});
}

LinguisticVariable angle() {
  return LinguisticVariable("angle", -90, 90,
                            {{"L", Membership::leftShoulder(-45, 0)}, {"Z", Membership::triangle(-45, 0, 45)}, {"R", Membership::rightShoulder(0, 45)}});
}

}  // namespace

TEST(FuzzySystem, WorkedExampleOfTheThesisGivesExactly7Point5) {
  // thesis §2.1.2, Fig. 2.2: distance 25 → NEAR 0, MEDIUM 0.5, FAR 0.5;
  // rules NEAR→1, MEDIUM→5, FAR→10: (0·1 + 0.5·5 + 0.5·10) / (0 + 0.5 + 0.5) = 7.5.
  const SingletonOutput out{"speed", {{"one", 1}, {"five", 5}, {"ten", 10}}, 0.0};
  const FuzzySystem s("example", {distance()}, out, rulesFromTable({distance()}, std::vector<int>{0, 1, 2}));
  EXPECT_EQ(s.evaluate({25.0}), 7.5);
  EXPECT_EQ(s.evaluate({5.0}), 1.0);
  EXPECT_EQ(s.evaluate({15.0}), 3.0);  // NEAR 0.5, MEDIUM 0.5
}

TEST(FuzzySystem, TwoInputTableWithMinimumAndProduct) {
  const SingletonOutput out{"turn", {{"left", 20}, {"zero", 0}, {"right", -20}, {"hard", 40}}, 0.0};
  // rows angle L Z R, columns distance NEAR MEDIUM FAR
  const std::vector<int> cells{3, 0, 0, 1, 1, 1, 2, 2, 2};
  const std::vector<LinguisticVariable> inputs{angle(), distance()};
  const FuzzySystem minimum("t", inputs, out, rulesFromTable(inputs, cells), FuzzyAnd::Minimum);
  const FuzzySystem product("t", inputs, out, rulesFromTable(inputs, cells), FuzzyAnd::Product);
  EXPECT_EQ(minimum.rules().size(), 9u);
  // angle −22.5: L 0.5, Z 0.5; distance 15: NEAR 0.5, MEDIUM 0.5.
  // Minimum: L∧NEAR 0.5→40, L∧MED 0.5→20, Z∧NEAR 0.5→0, Z∧MED 0.5→0 → (20 + 10) / 2 = 15.
  EXPECT_DOUBLE_EQ(minimum.evaluate({-22.5, 15.0}), 15.0);
  // Product: every firing 0.25 → (40 + 20 + 0 + 0)·0.25 / 1.0 = 15.
  EXPECT_DOUBLE_EQ(product.evaluate({-22.5, 15.0}), 15.0);
  // angle −33.75: L 0.75, Z 0.25; distance 5: NEAR 1.
  EXPECT_DOUBLE_EQ(minimum.evaluate({-33.75, 5.0}), (0.75 * 40 + 0.25 * 0) / 1.0);
  EXPECT_DOUBLE_EQ(product.evaluate({-33.75, 12.5}), (0.75 * 0.75 * 40 + 0.75 * 0.25 * 20) / (0.75 * 0.75 + 0.75 * 0.25 + 0.25 * 0.75 + 0.25 * 0.25));
}

TEST(FuzzySystem, PartialRulesWeightsAndTheDefault) {
  const SingletonOutput out{"y", {{"a", 10}, {"b", 20}}, -1.0};
  FuzzyRule r1;
  r1.terms = {0, FuzzyRule::kAny, FuzzyRule::kAny};  // distance NEAR → a
  r1.output = 0;
  FuzzyRule r2;
  r2.terms = {1, FuzzyRule::kAny, FuzzyRule::kAny};  // distance MEDIUM → b, weight 0.5
  r2.output = 1;
  r2.weight = 0.5;
  const FuzzySystem s("w", {distance()}, out, {r1, r2});
  EXPECT_DOUBLE_EQ(s.evaluate({15.0}), (0.5 * 10 + 0.25 * 20) / 0.75);
  EXPECT_EQ(s.evaluate({80.0}), -1.0);  // only FAR is true and no rule uses it
  FuzzyRule empty;
  EXPECT_THROW(FuzzySystem("bad", {distance()}, out, {empty}), std::invalid_argument);
  FuzzyRule missing = r1;
  missing.output = 7;
  EXPECT_THROW(FuzzySystem("bad", {distance()}, out, {missing}), std::invalid_argument);
  EXPECT_THROW(rulesFromTable({distance()}, std::vector<int>{0, 1}), std::invalid_argument);
}

TEST(FuzzySystem, ThreeInputTableIsRowMajor) {
  const LinguisticVariable a("a", 0, 1, {{"lo", Membership::leftShoulder(0, 1)}, {"hi", Membership::rightShoulder(0, 1)}});
  const std::vector<LinguisticVariable> inputs{a, a, a};
  std::vector<int> cells(8);
  for (int i = 0; i < 8; ++i) cells[static_cast<std::size_t>(i)] = i;
  const auto rules = rulesFromTable(inputs, cells);
  ASSERT_EQ(rules.size(), 8u);
  EXPECT_EQ(rules[5].terms, (std::array<int, 3>{1, 0, 1}));  // 5 = 1·4 + 0·2 + 1
  std::vector<Singleton> terms;
  for (int i = 0; i < 8; ++i) {
    std::string name = "v";  // (built in steps: GCC 12 warns falsely on "v" + std::string&&)
    name += std::to_string(i);
    terms.push_back({name, static_cast<double>(i)});
  }
  const FuzzySystem s("cube", inputs, {"y", terms, 0.0}, rules);
  EXPECT_EQ(s.evaluate({1.0, 0.0, 1.0}), 5.0);
}

}  // namespace gnplab

namespace gnplab {

TEST(FuzzySystem, TheTableFastPathEqualsTheGeneralRuleLoop) {
  // A full table is evaluated by visiting only the cells whose terms fire; adding one rule
  // that leaves an input out forces the general loop over every rule. Both must agree exactly.
  const std::vector<LinguisticVariable> inputs{angle(), distance()};
  const SingletonOutput out{"y", {{"a", 3}, {"b", -7}, {"c", 11}}, 0.0};
  std::vector<int> cells;
  for (int i = 0; i < 9; ++i) cells.push_back(i % 3);
  const std::vector<FuzzyRule> table = rulesFromTable(inputs, cells);
  std::vector<FuzzyRule> general = table;
  FuzzyRule partial;
  partial.terms = {0, FuzzyRule::kAny, FuzzyRule::kAny};
  partial.weight = 0.0;
  general.push_back(partial);
  for (const FuzzyAnd op : {FuzzyAnd::Minimum, FuzzyAnd::Product}) {
    const FuzzySystem fast("t", inputs, out, table, op);
    const FuzzySystem slow("t", inputs, out, general, op);
    for (double a = -90; a <= 90; a += 1.25) {
      for (double d = 0; d <= 100; d += 0.75) EXPECT_EQ(fast.evaluate({a, d}), slow.evaluate({a, d})) << a << "," << d;
    }
  }
}

}  // namespace gnplab
