#include "tools/experiment/report/calibration_report.hpp"

#include <cmath>
#include <cstdio>

#include "sim/csv.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

std::string calibrationNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::vector<std::filesystem::path> writeCalibrationOutputs(const CalibrationReport& report, const std::filesystem::path& outDir) {
  const std::vector<CalibrationCase>& cases = report.cases;
  const std::vector<CalibrationOutcome>& outcomes = report.outcomes;
  const std::vector<Box2DVariant>& variants = report.variants;
  const std::vector<std::vector<double>>& sensitivity = report.sensitivity;
  const std::string& source = report.source;
  std::string md = "# Calibration: the kinematic model against Box2D, open loop\n\n";
  md += "Fixed wheel commands on " + source + ". *gap* is |Box2D − kinematic| / |kinematic|; *ideal* is thesis §3.1's model.\n\n";
  md += "| case | quantity | ideal | kinematic | Box2D | gap | tolerance | robot RMS (cm) | agrees |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string csv = "case,quantity,ideal,kinematic,box2d,gap,tolerance,robot_rms_cm,robot_max_cm,ball_rms_cm,within_tolerance\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CalibrationCase& c = cases[i];
    const CalibrationOutcome& r = outcomes[i];
    const bool ok = r.withinTolerance(c);
    md += "| " + c.name + " | " + c.quantity + " | " + calibrationNumber(c.expected) + " | " + calibrationNumber(r.kinematicValue) + " | " + calibrationNumber(r.box2dValue) + " | " +
          calibrationNumber(r.relativeGap()) + " | " + calibrationNumber(c.tolerance) + " | " + calibrationNumber(r.deviation.robotRmsCm) + " | " + (ok ? "yes" : "**no**") + " |\n";
    csv += csvField(c.name) + ',' + csvField(c.quantity);
    for (double x : {c.expected, r.kinematicValue, r.box2dValue, r.relativeGap(), c.tolerance, r.deviation.robotRmsCm, r.deviation.robotMaxCm,
                     r.deviation.ballRmsCm}) {
      appendCsvNumber(csv, x);
    }
    csv += ok ? ",1\n" : ",0\n";
  }
  md += "\n## Which Box2D parameters move it\n\nBox2D's value of each case with one parameter changed (the default in the first row).\n\n| Box2D parameter |";
  std::string sens = "variant";
  for (const CalibrationCase& c : cases) {
    md.append(" ").append(c.name).append(" |");
    sens.append(",").append(csvField(c.name));
  }
  md += "\n|---|";
  for (std::size_t i = 0; i < cases.size(); ++i) md += "---|";
  md += "\n| default |";
  sens += "\ndefault";
  for (const CalibrationOutcome& r : outcomes) {
    md.append(" ").append(calibrationNumber(r.box2dValue)).append(" |");
    appendCsvNumber(sens, r.box2dValue);
  }
  for (std::size_t v = 0; v < variants.size(); ++v) {
    md.append("\n| ").append(variants[v].name).append(" |");
    sens.append("\n").append(csvField(variants[v].name));
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const bool moved = std::abs(sensitivity[i][v] - outcomes[i].box2dValue) > 0.02 * std::abs(outcomes[i].box2dValue);
      md.append(" ").append(moved ? "**" : "").append(calibrationNumber(sensitivity[i][v])).append(moved ? "**" : "").append(" |");
      appendCsvNumber(sens, sensitivity[i][v]);
    }
  }
  md += "\n\nBold: more than 2 % from the default.\n";
  sens += "\n";

  std::vector<std::filesystem::path> written;
  for (const auto& [name, text] : {std::pair{"calibration.md", &md}, std::pair{"calibration.csv", &csv}, std::pair{"sensitivity.csv", &sens}}) {
    writeFileAtomically(outDir / name, *text);
    written.push_back(outDir / name);
  }
  return written;
}

}  // namespace gnplab
