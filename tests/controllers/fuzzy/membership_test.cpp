#include "controllers/fuzzy/membership.hpp"

#include <gtest/gtest.h>

#include "controllers/fuzzy/linguistic_variable.hpp"

namespace gnplab {

TEST(Membership, TriangleAtItsBreakpoints) {
  const Membership m = Membership::triangle(-10, 0, 20);
  EXPECT_EQ(m.degree(-11), 0.0);
  EXPECT_EQ(m.degree(-10), 0.0);
  EXPECT_EQ(m.degree(-5), 0.5);
  EXPECT_EQ(m.degree(0), 1.0);
  EXPECT_EQ(m.degree(10), 0.5);
  EXPECT_EQ(m.degree(20), 0.0);
  EXPECT_EQ(m.degree(21), 0.0);
  // A vertical edge (a == b) is full membership at the edge.
  EXPECT_EQ(Membership::triangle(0, 0, 10).degree(0), 1.0);
}

TEST(Membership, TrapezoidAtItsBreakpoints) {
  const Membership m = Membership::trapezoid(0, 10, 20, 40);
  EXPECT_EQ(m.degree(0), 0.0);
  EXPECT_EQ(m.degree(5), 0.5);
  EXPECT_EQ(m.degree(10), 1.0);
  EXPECT_EQ(m.degree(15), 1.0);
  EXPECT_EQ(m.degree(20), 1.0);
  EXPECT_EQ(m.degree(30), 0.5);
  EXPECT_EQ(m.degree(40), 0.0);
}

TEST(Membership, ShouldersAtTheirBreakpoints) {
  const Membership left = Membership::leftShoulder(10, 20);
  EXPECT_EQ(left.degree(-1e9), 1.0);
  EXPECT_EQ(left.degree(10), 1.0);
  EXPECT_EQ(left.degree(15), 0.5);
  EXPECT_EQ(left.degree(20), 0.0);
  EXPECT_EQ(left.degree(1e9), 0.0);
  const Membership right = Membership::rightShoulder(10, 20);
  EXPECT_EQ(right.degree(10), 0.0);
  EXPECT_EQ(right.degree(12.5), 0.25);
  EXPECT_EQ(right.degree(20), 1.0);
  EXPECT_EQ(right.degree(1e9), 1.0);
}

TEST(Membership, GaussianAtMeanAndOneSigma) {
  const Membership g = Membership::gaussian(5, 2);
  EXPECT_EQ(g.degree(5), 1.0);
  EXPECT_DOUBLE_EQ(g.degree(7), std::exp(-0.5));
  EXPECT_DOUBLE_EQ(g.degree(3), std::exp(-0.5));
}

TEST(Membership, InvalidParametersAreNamed) {
  EXPECT_TRUE(Membership::triangle(0, 5, 10).problem().empty());
  EXPECT_FALSE(Membership::triangle(0, 15, 10).problem().empty());
  EXPECT_FALSE(Membership::trapezoid(0, 5, 4, 10).problem().empty());
  EXPECT_FALSE(Membership::leftShoulder(5, 5).problem().empty());
  EXPECT_FALSE(Membership::gaussian(0, 0).problem().empty());
  EXPECT_FALSE(Membership::triangle(0, NAN, 1).problem().empty());
}

TEST(LinguisticVariable, FuzzifiesAndFindsTheStrongestTerm) {
  const LinguisticVariable v("d", 0, 100,
                             {{"NEAR", Membership::leftShoulder(10, 20)},
                              {"MEDIUM", Membership::triangle(10, 20, 30)},
                              {"FAR", Membership::rightShoulder(20, 30)}});
  double degrees[3];
  v.fuzzify(25, degrees);
  EXPECT_EQ(degrees[0], 0.0);
  EXPECT_EQ(degrees[1], 0.5);
  EXPECT_EQ(degrees[2], 0.5);
  EXPECT_EQ(v.strongestTerm(25), 1);  // a tie goes to the first
  EXPECT_EQ(v.strongestTerm(5), 0);
  EXPECT_EQ(v.strongestTerm(90), 2);
  EXPECT_EQ(v.termIndex("FAR"), 2);
  EXPECT_FALSE(v.termIndex("far"));
  EXPECT_FALSE(v.uncoveredPoint());
}

TEST(LinguisticVariable, FindsAGapInTheCoverage) {
  // Two triangles that only touch at 20: degree 0 there.
  const LinguisticVariable touching("x", 0, 40, {{"A", Membership::triangle(-1, 0, 20)}, {"B", Membership::triangle(20, 40, 41)}});
  ASSERT_TRUE(touching.uncoveredPoint());
  EXPECT_EQ(*touching.uncoveredPoint(), 20.0);
  const LinguisticVariable gap("x", 0, 40, {{"A", Membership::leftShoulder(5, 10)}, {"B", Membership::rightShoulder(30, 35)}});
  ASSERT_TRUE(gap.uncoveredPoint());
  EXPECT_GE(*gap.uncoveredPoint(), 10.0);
  EXPECT_LE(*gap.uncoveredPoint(), 30.0);
  EXPECT_THROW(LinguisticVariable("x", 1, 0, {{"A", Membership::leftShoulder(0, 1)}}), std::invalid_argument);
  EXPECT_THROW(LinguisticVariable("x", 0, 1, {{"A", Membership::leftShoulder(0, 1)}, {"A", Membership::rightShoulder(0, 1)}}),
               std::invalid_argument);
}

}  // namespace gnplab
