// The two backends against each other in open-loop calibration cases (gnplab calibrate).
#include "sim/calibration.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gnplab {
namespace {

TEST(Calibration, TheKinematicModelIsTheIdealModelOfEveryCase) {
  const WorldConfig world;
  for (const CalibrationCase& c : calibrationCases(world.field)) {
    const CalibrationOutcome o = runCalibrationCase(c, world);
    EXPECT_NEAR(o.kinematicValue, c.expected, 0.02 * std::abs(c.expected) + 1e-9) << c.name;
  }
}

TEST(Calibration, Box2DAgreesWithTheKinematicModelWithinEachCasesToleranceAtTheDefaults) {
  const WorldConfig world;
  for (const CalibrationCase& c : calibrationCases(world.field)) {
    const CalibrationOutcome o = runCalibrationCase(c, world);
    std::printf("%-12s kinematic %8.3f  box2d %8.3f  gap %6.3f (tolerance %.2f)  robot RMS %.2f cm\n", c.name.c_str(), o.kinematicValue,
                o.box2dValue, o.relativeGap(), c.tolerance, o.deviation.robotRmsCm);
    EXPECT_TRUE(o.withinTolerance(c)) << c.name << ": kinematic " << o.kinematicValue << ", Box2D " << o.box2dValue;
  }
}

TEST(Calibration, TheDriveForceLimitSetsBox2DsAccelerationAndTheBallsRestitutionItsBounce) {
  WorldConfig world;
  const std::vector<CalibrationCase> cases = calibrationCases(world.field);
  const auto find = [&](const std::string& name) {
    for (const CalibrationCase& c : cases) {
      if (c.name == name) return c;
    }
    throw std::logic_error("no case " + name);
  };
  const double steps = runCalibrationCase(find("accelerate"), world).box2dValue;
  const double bounce = runCalibrationCase(find("bounce"), world).box2dValue;
  world.box2d.wheelMaxForceN *= 2.0;
  world.box2d.ballRestitution = 0.3;
  EXPECT_LE(runCalibrationCase(find("accelerate"), world).box2dValue, 0.6 * steps);
  EXPECT_LT(runCalibrationCase(find("bounce"), world).box2dValue, 0.6 * bounce);
  EXPECT_EQ(runCalibrationCase(find("accelerate"), world).kinematicValue, 1.0);  // the kinematic model does not read them
}

TEST(Calibration, AKinematicAccelerationLimitClosesTheGapToBox2DsDrive) {
  WorldConfig world;
  world.kinematic.speedAccelerationLimit = 1.0 / 6.0;  // Box2D's default: 1.5 N a wheel on 0.5 kg
  world.kinematic.turnAccelerationLimitDeg = 3.46;     // and on a 7.5 cm square's inertia
  for (const CalibrationCase& c : calibrationCases(world.field)) {
    const CalibrationOutcome o = runCalibrationCase(c, world);
    if (c.name == "accelerate") {
      EXPECT_NEAR(o.kinematicValue, o.box2dValue, 1.0);
    } else if (c.name == "straight" || c.name == "spin") {
      EXPECT_LT(o.relativeGap(), 0.01) << c.name;  // from 2.4 % (straight) and 1.8 % (spin) without the limits
      EXPECT_LT(o.deviation.robotMaxCm, 0.5) << c.name;
    }
  }
}

}  // namespace
}  // namespace gnplab
