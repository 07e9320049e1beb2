// The picture writers of a gnplab built without its renderer (GNPLAB_WITH_RENDER=OFF): each
// says so, and whoever asked writes the numbers only (runIntoFolder, the commands).
#include "tools/experiment/report/calibration_report.hpp"
#include "tools/experiment/report/compare_report.hpp"
#include "tools/experiment/report/evolution_report.hpp"
#include "tools/experiment/report/methods_report.hpp"
#include "tools/experiment/report/replay_report.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/experiment/report/sweep_report.hpp"

namespace gnplab {

using Paths = std::vector<std::filesystem::path>;

Paths writeRunPictures(const Scenario&, const RunResult&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
Paths writeEvolutionPictures(const Scenario&, const EvolutionResult&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
Paths writeSweepPictures(const SweepResult&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
Paths writeComparePictures(const Scenario&, const CompareResult&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
Paths writeMethodsPictures(const MethodsFile&, const SweepResult&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
void writeReplayPage(const std::filesystem::path&, ReplayInputs) { throw PicturesNotBuilt(); }
Paths writeRunReplay(const Scenario&, const std::filesystem::path&) { throw PicturesNotBuilt(); }
Paths writeCalibrationPictures(const CalibrationReport&, const TraceImageConfig&, const std::filesystem::path&) { throw PicturesNotBuilt(); }

}  // namespace gnplab
