#include "tools/experiment/calibration_run.hpp"

#include <cmath>

#include "tools/experiment/run.hpp"

namespace gnplab {

bool CalibrationReport::allWithinTolerance() const {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!outcomes[i].withinTolerance(cases[i])) return false;
  }
  return true;
}

CalibrationReport runCalibration(const WorldConfig& world, std::string source, const std::function<bool()>& stopRequested) {
  const auto throwIfStopped = [&] {
    if (stopRequested && stopRequested()) throw RunStopped("before the outputs were complete");
  };
  CalibrationReport r;
  r.source = std::move(source);
  r.world = world;
  r.cases = calibrationCases(world.field);
  r.variants = box2dVariants();
  r.sensitivity.resize(r.cases.size());
  for (std::size_t i = 0; i < r.cases.size(); ++i) {
    throwIfStopped();
    r.outcomes.push_back(runCalibrationCase(r.cases[i], world));
    for (const Box2DVariant& v : r.variants) {
      throwIfStopped();
      WorldConfig changed = world;
      v.apply(changed.box2d);
      r.sensitivity[i].push_back(runCalibrationCase(r.cases[i], changed).box2dValue);
    }
  }
  return r;
}

}  // namespace gnplab
