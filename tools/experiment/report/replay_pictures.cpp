#include "render/graph_image.hpp"
#include "render/render_error.hpp"
#include "render/picture_config.hpp"
#include "tools/experiment/report/replay_report.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

void writeReplayPage(const std::filesystem::path& path, ReplayInputs inputs) {
  // A graph too large to lay out in bounded time is left out (as individual.png is).
  if (inputs.page.graphSvg.empty() && !inputs.graphDot.empty() && dotEdgeCount(inputs.graphDot) <= kMaxDrawnEdges) inputs.page.graphSvg = renderDotSvg(inputs.graphDot);
  writeFileAtomically(path, replayHtml(inputs.page));
}

std::vector<std::filesystem::path> writeRunReplay(const Scenario& scenario, const std::filesystem::path& outDir) {
  const std::vector<ReplayTraceFile> files = runTraceFiles(scenario, outDir);
  if (!scenario.output.replay || files.empty()) return {};
  try {
    // The page of the traces the run wrote: what `gnplab replay` of them draws.
    writeReplayPage(outDir / "replay.html", replayOfFiles(files, scenario.world.field, scenario.render.trace, replayTitle(scenario)));
  } catch (const RenderError&) {
    throw;
  } catch (const std::exception& e) {
    throw RenderError(std::string("replay.html: ") + e.what());  // a picture that failed: the numbers stay
  }
  return {outDir / "replay.html"};
}

}  // namespace gnplab
