#pragma once
// A small GNP node list for the evolution tests: ball angle and distance judgments, turns and
// speeds, shared by the evolution tests and the parallel evaluator test.
#include <memory>

#include "controllers/gnp/node_library.hpp"

namespace gnplab::test {

inline std::shared_ptr<const gnp::NodeLibrary> pursuitLibrary(int subNodes) {
  using namespace gnp;
  JudgmentFunction angle{"ball_angle", ObservationSource::BallAngle, {-10, 10}, std::nullopt, {"left", "ahead", "right"}, std::nullopt};
  JudgmentFunction distance{"ball_distance", ObservationSource::BallDistance, {20, 50}, std::nullopt, {"near", "mid", "far"}, std::nullopt};
  std::vector<ProcessingFunction> p{{"turn_left", ActionKind::Turn, 10, 0, {}, {}, 1},
                                    {"turn_right", ActionKind::Turn, -10, 0, {}, {}, 1},
                                    {"high_speed", ActionKind::SetSpeed, 0, 2.0, {}, {}, 1},
                                    {"low_speed", ActionKind::SetSpeed, 0, 1.0, {}, {}, 1}};
  return std::make_shared<const NodeLibrary>(std::vector<JudgmentFunction>{angle, distance}, std::vector<int>{3, 3}, p,
                                             std::vector<int>{3, 3, 3, 3}, subNodes, TimeConfig{});
}

}  // namespace gnplab::test
