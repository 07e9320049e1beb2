#include "tools/experiment/report/calibration_report.hpp"

#include "render/offscreen_context.hpp"
#include "render/trace_image.hpp"
#include "tools/experiment/report/pictures.hpp"

namespace gnplab {

std::vector<std::filesystem::path> writeCalibrationPictures(const CalibrationReport& report, const TraceImageConfig& image,
                                                            const std::filesystem::path& outDir) {
  const std::vector<CalibrationCase>& cases = report.cases;
  const std::vector<CalibrationOutcome>& outcomes = report.outcomes;
  std::vector<std::filesystem::path> pictures;
  OffscreenContext context;
  std::vector<Drawing> images;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const TraceLayer layers[2] = {{&outcomes[i].kinematic, "kinematic"}, {&outcomes[i].box2d, "box2d"}};
    TraceImageConfig options = image;
    options.caption = cases[i].name + " | " + cases[i].quantity + " | kinematic " + calibrationNumber(outcomes[i].kinematicValue) + ", box2d " +
                      calibrationNumber(outcomes[i].box2dValue);
    images.push_back(drawTraceImage(report.world.field, layers, options));
    writeFigure(context, outDir / ("calibration_" + cases[i].name + ".png"), images.back(), PictureFormat::Both, pictures);
  }
  writeFigure(context, outDir / "calibration_sheet.png", drawingSheet(images, 3), PictureFormat::Both, pictures);
  return pictures;
}

}  // namespace gnplab
