#include "tools/experiment/report/evolution_report.hpp"

#include <algorithm>
#include <cmath>

#include "controllers/gnp/dot.hpp"
#include "render/graph_image.hpp"
#include "render/offscreen_context.hpp"
#include "tools/experiment/report/pictures.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

std::vector<std::filesystem::path> writeEvolutionPictures(const Scenario& scenario, const EvolutionResult& result,
                                                          const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = writeRunPictures(scenario, result.chosenRun, outDir);
  OffscreenContext context;
  LinePlot plot;
  plot.title = "fitness per generation (" + std::to_string(scenario.evolution->generation.populationSize()) + " individuals, " +
               std::string(backendName(scenario.world.backend)) + ")";
  plot.xLabel = "generation";
  plot.yLabel = "fitness";
  if (scenario.output.fitnessTop3) {
    // Figures 5.12, 5.13: the three fittest, the hill-climbing generations marked. The
    // population's worst would squash them: it is in fitness.csv's twin, generations.csv.
    PlotSeries top[3];
    for (std::size_t k = 0; k < 3; ++k) top[k].name = std::array{"1st", "2nd", "3rd"}[k];
    for (const evolution::GenerationStats& g : result.generations) {
      for (std::size_t k = 0; k < 3; ++k) {
        top[k].x.push_back(g.generation);
        top[k].y.push_back(g.top[k]);
      }
      if (g.hillClimbed) plot.markers.push_back({static_cast<double>(g.generation), g.generation == 1 ? "hill climbing" : ""});
    }
    plot.series = {top[0], top[1], top[2]};
    plot.title = "top 3 fitness per generation" + std::string(scenario.evolution->generation.hillClimbEvery > 0 ? ", hill climbing marked" : "") +
                 " (" + std::string(backendName(scenario.world.backend)) + ")";
  } else {
    PlotSeries best{.name = "best"}, mean{.name = "mean"}, worst{.name = "worst"};
    for (const evolution::GenerationStats& g : result.generations) {
      for (PlotSeries* s : {&best, &mean, &worst}) s->x.push_back(g.generation);
      best.y.push_back(g.best);
      mean.y.push_back(g.mean);
      worst.y.push_back(g.worst);
    }
    plot.series = {best, mean, worst};
  }
  if (result.interrupted) {
    plot.xLabel += " (interrupted after " + std::to_string(result.generations.size()) + " of " +
                   std::to_string(scenario.evolution->generation.generations) + ")";
  }
  const PictureFormat format = scenario.render.format;
  writeFigure(context, outDir / "fitness.png", drawPlot(plot, scenario.render.plot), format, written);
  writeFileAtomically(outDir / "fitness.csv", plotCsv(plot));
  written.push_back(outDir / "fitness.csv");
  if (!result.finalSizes.empty()) {
    // Size against fitness, the last population: every individual, and its non-dominated front.
    LinePlot front;
    front.title = "nodes against fitness, generation " + std::to_string(result.generations.size()) + " (" +
                  std::string(backendName(scenario.world.backend)) + ")";
    front.xLabel = "nodes reachable from the start node (it included)";
    front.yLabel = "fitness";
    PlotSeries all{.name = "population", .points = true, .lines = false}, best{.name = "non-dominated front", .points = true};
    std::vector<std::pair<int, double>> points;
    for (std::size_t i = 0; i < result.finalSizes.size(); ++i) {
      if (!std::isfinite(result.finalFitness[i])) continue;
      all.x.push_back(result.finalSizes[i]);
      all.y.push_back(result.finalFitness[i]);
      if (result.finalFront[i] == 0) points.emplace_back(result.finalSizes[i], result.finalFitness[i]);
    }
    std::sort(points.begin(), points.end());
    for (const auto& [x, y] : points) {
      best.x.push_back(x);
      best.y.push_back(y);
    }
    front.series = {all, best};
    writeFigure(context, outDir / "front.png", drawPlot(front, scenario.render.plot), format, written);
    for (const TestedIndividual& t : result.tested) {
      if (gnp::nodesOf(t.individual, *scenario.controller.gnp->library).connectionCount() > kMaxDrawnEdges) continue;
      writeGraph(outDir / "front" / ("individual_" + std::to_string(t.index) + ".png"),
                 gnp::toDot(t.individual, *scenario.controller.gnp->library, frontTitle(scenario, t)), format, written);
    }
  }
  const gnp::NodeLibrary& library = *scenario.controller.gnp->library;
  if (gnp::nodesOf(result.tested.front().individual, library).connectionCount() > kMaxDrawnEdges) return written;  // too large to lay out in bounded time (validate warns)
  writeGraph(outDir / "individual.png", gnp::toDot(result.tested.front().individual, library, individualTitle(scenario, result.tested.front())),
             format, written);
  return written;
}

}  // namespace gnplab
