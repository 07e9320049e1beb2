// The FLL round trip: fuzzylite (Debian's libfuzzylite, a test-only dependency) loads our
// exported systems and must compute the same outputs to 1e-9 on a grid of inputs.
#include "controllers/fuzzy/fll_export.hpp"

#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <memory>

#include "tools/scenario/scenario.hpp"

namespace gnplab {

namespace {

void expectFuzzyliteAgrees(const FuzzySystem& system, int gridPerInput) {
  const std::string fll = toFll(system);
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
  ASSERT_TRUE(engine) << fll;
  std::string status;
  ASSERT_TRUE(engine->isReady(&status)) << status << "\n" << fll;
  const std::size_t n = system.inputs().size();
  std::vector<int> index(n, 0);
  long checked = 0;
  while (true) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      const LinguisticVariable& v = system.inputs()[i];
      x[i] = v.min() + (v.max() - v.min()) * index[i] / gridPerInput;
      engine->getInputVariable(i)->setValue(x[i]);
    }
    engine->process();
    const double theirs = engine->getOutputVariable(0)->getValue();
    const double ours = system.evaluate(x);
    ASSERT_NEAR(ours, theirs, 1e-9) << "at input " << x[0] << (n > 1 ? ", " + std::to_string(x[1]) : "");
    ++checked;
    std::size_t i = 0;
    while (i < n && ++index[i] > gridPerInput) index[i++] = 0;
    if (i == n) break;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace

TEST(FllExport, FuzzyliteComputesTheSameAsAlgorithm1sSystems) {
  const Scenario s = loadScenario(GNPLAB_SOURCE_DIR "/scenarios/fig3_6_fuzzy_pursuit.yaml");
  const std::unique_ptr<Controller> c = s.controller.make();
  const std::vector<const FuzzySystem*> systems = c->fuzzySystems();
  ASSERT_EQ(systems.size(), 2u) << "steering and speed";
  expectFuzzyliteAgrees(*systems[0], 120);
  expectFuzzyliteAgrees(*systems[1], 120);
  const std::string fll = toFll(*systems[0]);
  EXPECT_NE(fll.find("term: Very_Sharp_Left Constant 25"), std::string::npos) << fll;
  EXPECT_NE(fll.find("rule: if ball_angle_deg is NL and ball_distance_cm is NEAR then turn_deg is Very_Sharp_Left"),
            std::string::npos);
}

TEST(FllExport, EveryShapeProductAndWeightsAgreeWithFuzzylite) {
  const LinguisticVariable a("a", -10, 10,
                             {{"neg", Membership::leftShoulder(-6, 0)}, {"mid", Membership::trapezoid(-6, -2, 2, 6)},
                              {"pos", Membership::rightShoulder(0, 6)}});
  // fuzzylite ignores rule activations below its tolerance of 1e-6; the gaussians are wide
  // enough that no activation on the grid is that small, so both must agree to 1e-9.
  const LinguisticVariable b("b", 0, 1, {{"g1", Membership::gaussian(0.2, 0.3)}, {"g2", Membership::gaussian(0.8, 0.35)}});
  const LinguisticVariable c("c", 0, 5, {{"t1", Membership::triangle(-1, 0, 3)}, {"t2", Membership::triangle(2, 5, 6)}});
  const std::vector<LinguisticVariable> inputs{a, b, c};
  std::vector<Singleton> terms;
  std::vector<int> cells;
  for (int i = 0; i < 12; ++i) {
    terms.push_back({"out " + std::to_string(i), 1.5 * i - 4});
    cells.push_back(i);
  }
  std::vector<FuzzyRule> rules = rulesFromTable(inputs, cells);
  rules[3].weight = 0.25;
  const FuzzySystem product("three inputs", inputs, {"y", terms, 0.0}, rules, FuzzyAnd::Product);
  expectFuzzyliteAgrees(product, 16);
  const FuzzySystem minimum("three inputs", inputs, {"y", terms, 0.0}, rules, FuzzyAnd::Minimum);
  expectFuzzyliteAgrees(minimum, 16);
}

}  // namespace gnplab
