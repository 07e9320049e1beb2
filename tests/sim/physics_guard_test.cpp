// The physics guard: a NaN or a body off the pitch is named with the step and the state, and
// the episode loop stops at the step where it happens.
#include "sim/physics_guard.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "controllers/constant_controller.hpp"
#include "sim/episode.hpp"
#include "sim/world_factory.hpp"
#include "tests/support/faulty_world.hpp"

namespace gnplab {
namespace {

TEST(PhysicsGuard, NamesWhatIsWrongWithAState) {
  const Field f;
  WorldState s;
  EXPECT_EQ(physicsViolation(s, f), "");
  EXPECT_NO_THROW(checkPhysics(s, f));
  s.robot.position = {0.0, f.heightCm};  // on the boundary is on the pitch
  EXPECT_NO_THROW(checkPhysics(s, f));
  const auto says = [&](WorldState bad, const std::string& what) {
    bad.step = 42;
    EXPECT_EQ(physicsViolation(bad, f), what);
    try {
      checkPhysics(bad, f);
      ADD_FAILURE() << "not detected: " << what;
    } catch (const PhysicsFault& e) {
      EXPECT_EQ(e.step(), 42);
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("physics fault at step 42: " + what + "; state: robot at (", 0), 0u) << m;
      EXPECT_NE(m.find("; ball at ("), std::string::npos) << m;
    }
  };
  WorldState nan = s;
  nan.robot.headingDeg = std::numeric_limits<double>::quiet_NaN();
  says(nan, "robot heading is nan");
  WorldState inf = s;
  inf.ball.velocity.y() = -std::numeric_limits<double>::infinity();
  says(inf, "ball velocity y is -inf");
  WorldState nanX = s;
  nanX.robot.position.x() = std::numeric_limits<double>::quiet_NaN();
  says(nanX, "robot x is nan");
  WorldState out = s;
  out.robot.position = {-0.5, 40.0};
  says(out, "robot centre (-0.5, 40) is outside the 220 x 180 cm pitch");
  WorldState ball = s;
  ball.ball.position = {100.0, 180.25};
  says(ball, "ball centre (100, 180.25) is outside the 220 x 180 cm pitch");
}

TEST(PhysicsGuard, TheEpisodeLoopStopsAtTheStepWhereAWorldBreaks) {
  for (const Backend backend : {Backend::Kinematic, Backend::Box2D}) {
    WorldConfig config;
    config.backend = backend;
    test::TunnellingWorld world(makeWorld(config), 100.0);
    StartState start;
    start.robotPosition = {110, 90};
    start.robotHeadingDeg = 90;  // straight up: above y = 100 after about 5 steps at 2 cm/step
    world.reset(start);
    ConstantController forward(ConstantConfig{2.0, 2.0});
    long lastSeen = 0;
    try {
      (void)runEpisode(world, forward, 100, [&](const StepView& v) { lastSeen = v.state.step; });
      ADD_FAILURE() << backendName(backend) << ": not detected";
    } catch (const PhysicsFault& e) {
      EXPECT_EQ(e.step(), lastSeen + 1) << "the step where it happened, and no step after it reached the sink";
      EXPECT_GT(e.step(), 3);
      EXPECT_LT(e.step(), 20);
      EXPECT_NE(std::string(e.what()).find(", 182.5) is outside the 220 x 180 cm pitch"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gnplab
