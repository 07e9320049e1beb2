#include "tools/gnplab/evolution_run.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>

#include "controllers/gnp/dot.hpp"
#include "render/graph_image.hpp"
#include "render/offscreen_context.hpp"
#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "tools/gnplab/pictures.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/gnp_individual_file.hpp"

namespace gnplab {

gnp::GnpController controllerFor(const Scenario& scenario, const gnp::Individual& individual) {
  gnp::GnpConfig config = *scenario.controller.gnp;
  config.individual = individual;
  return gnp::GnpController(std::move(config));
}

double choiceScore(ChoiceMeasure measure, const MetricValues& test) {
  const double angle = test[kBallAngleMetric], speed = test[kDesiredSpeedMetric];
  switch (measure) {
    case ChoiceMeasure::PursuitScore: return speed + (1.0 - angle / 180.0);
    case ChoiceMeasure::BallAngle: return -angle;
    case ChoiceMeasure::DesiredSpeed: return speed;
    case ChoiceMeasure::WallsPursuitScore: return speed + (1.0 - angle / 180.0) - test[metricIndex("wall_contact_steps")] / 100.0;
  }
  return 0.0;
}

EvolutionResult runEvolution(const Scenario& scenario, const RunRecording& recording, const GenerationCallback& onGeneration,
                             const EvolutionControl& control) {
  const EvolutionSettings& settings = *scenario.evolution;
  const gnp::GnpConfig& prototype = *scenario.controller.gnp;
  evolution::Problem problem{scenario.world, scenario.task, settings.fitness};
  evolution::GnpEvaluator evaluator(problem, prototype, settings.threads);
  evolution::GnpEvolution evolution(settings.generation, prototype.library, evaluator, scenario.seed);
  EvolutionResult result;
  result.threads = evaluator.threads();
  double before = 0.0;  // evolving time before the resume
  std::vector<evolution::EvaluationFault> earlierFaults;
  if (const Checkpoint* c = control.resumeFrom) {
    evolution.restore(c->state);
    evaluator.restoreWorldSteps(c->worldSteps);
    result.generations = c->generations;
    earlierFaults = c->faults;
    before = c->wallTimeS;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const auto allFaults = [&] {
    std::vector<evolution::EvaluationFault> all = earlierFaults;
    all.insert(all.end(), evaluator.faults().begin(), evaluator.faults().end());
    return all;
  };
  while (!evolution.done()) {
    result.generations.push_back(evolution.runGeneration());
    if (onGeneration) onGeneration(result.generations.back());
    const bool stop = control.stopRequested && control.stopRequested();
    const int g = evolution.generation();
    if (control.writeCheckpoint && !evolution.done() &&
        (stop || (control.checkpointEvery > 0 && g % control.checkpointEvery == 0))) {
      control.writeCheckpoint(Checkpoint{scenario.sourcePath, scenario.resolvedYaml, evolution.state(), result.generations,
                                         allFaults(), evaluator.worldSteps(), elapsed(), std::nullopt, scenario.inputs});
    }
    if (stop && !evolution.done()) {
      result.interrupted = true;
      break;
    }
  }
  // A stop asked during the last generation is one asked during the evolution: the run ends as
  // an interrupted one does, with its re-tests and outputs (it has done every generation).
  if (!result.interrupted && control.stopRequested && control.stopRequested()) result.interrupted = true;
  result.evolutionWallTimeS = elapsed();
  result.worldSteps = evaluator.worldSteps();
  result.faults = allFaults();

  // Re-test the fittest on the held-out tests, all on the same episode seeds, and rank them by
  // the measurement (ties: the fitter first).
  const std::vector<std::size_t> order = evolution.ranking();
  const std::size_t top = std::min(order.size(), static_cast<std::size_t>(settings.top));
  result.tested.resize(top);
  // A stop asked for while the fittest of a finished evolution are re-tested ends the run
  // (RunStopped); after an interrupted evolution the re-tests are part of what it hands out.
  RunRecording measureOnly{.keepTraces = false, .traceFolder = {}};
  if (!result.interrupted) measureOnly.stopRequested = control.stopRequested;
  for (std::size_t r = 0; r < top; ++r) {
    TestedIndividual& t = result.tested[r];
    t.fitnessRank = static_cast<int>(r + 1);
    t.index = order[r];
    t.fitness = evolution.fitness()[t.index];
    t.individual = evolution.population()[t.index];
    gnp::GnpController controller = controllerFor(scenario, t.individual);
    try {
      t.test = runController(scenario, controller, measureOnly, false).meanTotal(true);
      t.score = choiceScore(settings.choose, t.test);
    } catch (const PhysicsFault& fault) {  // never chosen; reported with the evolution's skips
      t.test.fill(std::numeric_limits<double>::quiet_NaN());
      t.score = evolution::kSkippedFitness;
      result.faults.push_back({static_cast<std::uint64_t>(evolution.generation()), t.index, false,
                               std::string("re-testing: ") + fault.what()});
    }
  }
  std::stable_sort(result.tested.begin(), result.tested.end(),
                   [](const TestedIndividual& a, const TestedIndividual& b) { return a.score > b.score; });
  gnp::GnpController chosen = controllerFor(scenario, result.tested.front().individual);
  RunRecording chosenRecording = recording;
  // The chosen individual's run is part of what was done after an interrupted evolution; after a
  // finished one, a stop anywhere in it ends the run.
  chosenRecording.stopRequested = result.interrupted ? std::function<bool()>{} : control.stopRequested;
  chosenRecording.stopEndsRun = true;
  result.chosenRun = runController(scenario, chosen, chosenRecording, true);
  return result;
}

ScenarioController scenarioController(const Scenario& scenario, const GenerationCallback& onGeneration,
                                      const std::function<bool()>& stopRequested) {
  if (!scenario.evolution) return {scenario.controller.make()};
  EvolutionControl control;
  control.stopRequested = stopRequested;
  const EvolutionResult evolved = runEvolution(scenario, RunRecording{.keepTraces = false, .traceFolder = {}}, onGeneration, control);
  if (evolved.interrupted) throw RunStopped("during an evolution");
  return {std::make_unique<gnp::GnpController>(controllerFor(scenario, evolved.tested.front().individual)), evolved.evolutionWallTimeS,
          evolved.worldSteps};
}

TransferredRun runAndTransfer(const Scenario& scenario, std::optional<Backend> other, const RunRecording& recording,
                              const GenerationCallback& onGeneration, const std::vector<Environment>* measuredOn) {
  const ScenarioController made = scenarioController(scenario, onGeneration, recording.stopEndsRun ? recording.stopRequested : std::function<bool()>{});
  Controller& controller = *made.controller;
  Scenario measured = scenario;
  if (measuredOn) measured.task.testEnvironments = *measuredOn;
  TransferredRun out;
  out.source = runController(measured, controller, recording, true);
  out.trainingWallTimeS = made.evolutionWallTimeS + out.source.trainingWallTimeS;
  out.trainingSteps = made.evolutionSteps + out.source.trainingSteps();
  if (!other) return out;
  Scenario elsewhere = measured;
  elsewhere.world.backend = *other;
  out.transferred = runController(elsewhere, controller, recording, false);
  return out;
}

std::string generationCsvLine(const evolution::GenerationStats& s) {
  std::string line = std::to_string(s.generation);
  for (double v : {s.best, s.mean, s.worst, s.top[1], s.top[2], s.bestBeforeHillClimbing}) appendCsvNumber(line, v);
  line += s.hillClimbed ? ",yes," : ",no,";
  line += std::to_string(s.hillClimbEvaluations) + "," + std::to_string(s.hillClimbSkipped) + "," + std::to_string(s.skipped);
  appendCsvNumber(line, s.wallTimeS);
  return line + "\n";
}

std::string nodesByWallCsv(const RunResult& run, const gnp::NodeLibrary& library) {
  std::string out = "node,function";
  for (const char* span : {"tests", "training"}) {
    out.append(",").append(span).append("_none");
    for (int w = 1; w <= kWallCount; ++w) out.append(",").append(span).append("_wall").append(std::to_string(w));
  }
  out += "\n";
  const auto tests = run.partStepsByWall(true), training = run.partStepsByWall(false);
  for (int n = 0; n < library.size(); ++n) {
    out += std::to_string(n) + "," + csvField(library.functionName(n, 0));
    for (const auto* counts : {&tests, &training}) {
      for (int w = 0; w <= kWallCount; ++w) {
        const auto p = static_cast<std::size_t>(n);
        out.append(",").append(std::to_string(p < counts->size() ? (*counts)[p][static_cast<std::size_t>(w)] : 0));
      }
    }
    out += "\n";
  }
  return out;
}

std::string testedIndividualsCsv(const EvolutionResult& result) {
  std::string out = "rank,fitness_rank,individual,fitness,score";
  for (const SpanMetricInfo& m : kSpanMetrics) out.append(",test_").append(m.name);
  out += ",chosen\n";
  for (std::size_t r = 0; r < result.tested.size(); ++r) {
    const TestedIndividual& t = result.tested[r];
    out += std::to_string(r + 1) + "," + std::to_string(t.fitnessRank) + "," + std::to_string(t.index);
    appendCsvNumber(out, t.fitness);
    appendCsvNumber(out, t.score);
    for (double v : t.test) appendCsvNumber(out, v);
    out += r == 0 ? ",yes\n" : ",no\n";
  }
  return out;
}

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kFaultsListed = 20;  ///< summary.json lists the first skipped evaluations (all are counted)

std::string individualTitle(const Scenario& scenario, const TestedIndividual& t) {
  return scenario.name + " | chosen individual " + std::to_string(t.index) + " (fitness rank " + std::to_string(t.fitnessRank) +
         ", fitness " + numberText(std::round(t.fitness * 100) / 100) + ")";
}

}  // namespace

std::vector<std::filesystem::path> writeEvolutionOutputs(const Scenario& scenario, const EvolutionResult& result,
                                                         const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = result.chosenRun.traceFiles;
  const auto write = [&](const std::string& name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  const gnp::NodeLibrary& library = *scenario.controller.gnp->library;
  const TestedIndividual& chosen = result.tested.front();
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  write("individual.yaml", gnpIndividualYaml(chosen.individual, library, chosen.fitness));
  write("individual.dot", gnp::toDot(chosen.individual, library, individualTitle(scenario, chosen)));
  write("tested_individuals.csv", testedIndividualsCsv(result));
  write("nodes_by_wall.csv", nodesByWallCsv(result.chosenRun, library));
  if (scenario.metrics.windowSteps > 0) write("windows.csv", windowsCsv(result.chosenRun));
  Json j = summaryJsonHead(scenario);
  j["seed"] = scenario.seed;
  const EvolutionSettings& e = *scenario.evolution;
  Json faults = Json::array();
  for (const evolution::EvaluationFault& f : result.faults) {
    if (faults.size() == kFaultsListed) break;
    faults.push_back({{"generation", f.generation}, {"index", f.index}, {"hill_climbing", f.hillClimbing}, {"message", f.message}});
  }
  j["evolution"] = {{"generations", e.generation.generations},
                    {"generations_done", result.generations.size()},
                    {"interrupted", result.interrupted},
                    {"skipped_evaluations", result.faults.size()},
                    {"skipped_listed", std::move(faults)},
                    {"population", e.generation.populationSize()},
                    {"world_steps", result.worldSteps},
                    {"best_fitness", result.generations.back().best},
                    {"mean_fitness", result.generations.back().mean}};
  // How it ran, apart from what it computed: the one part of the file that differs between two
  // runs of the same scenario and seed (a resumed run: its last part's threads, all its time).
  j["execution"] = {{"threads", result.threads},
                    {"wall_time_s", result.evolutionWallTimeS},
                    {"generations_per_second", result.evolutionWallTimeS > 0 ? e.generation.generations / result.evolutionWallTimeS : 0.0}};
  j["choose_by"] = enumName(kChoiceMeasureNames, e.choose);
  j["chosen"] = {{"individual", chosen.index}, {"fitness_rank", chosen.fitnessRank}, {"fitness", chosen.fitness},
                 {"score", chosen.score}, {"test_metrics", metricsJson(chosen.test)}};
  // Which node was in charge near each wall in the held-out tests (the node log, summarised).
  const auto byWall = result.chosenRun.partStepsByWall(true);
  Json nearWalls = Json::object();
  for (int w = 1; w <= kWallCount; ++w) {
    std::size_t most = 0;
    long steps = 0;
    for (std::size_t p = 0; p < byWall.size(); ++p) {
      if (byWall[p][static_cast<std::size_t>(w)] > steps) {
        steps = byWall[p][static_cast<std::size_t>(w)];
        most = p;
      }
    }
    nearWalls["wall" + std::to_string(w)] = steps > 0 ? Json{{"node", library.nodeLabel(static_cast<int>(most))}, {"steps", steps}} : Json(nullptr);
  }
  j["in_charge_near_walls"] = std::move(nearWalls);
  j["in_charge_near_wall_cm"] = scenario.metrics.inChargeNearWallCm;
  j["metrics"] = metricsJson(result.chosenRun.meanTotal(false));
  j["test_metrics"] = metricsJson(result.chosenRun.meanTotal(true));
  j["episodes"] = episodesJson(scenario, result.chosenRun);  // the chosen individual's
  write("summary.json", j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  return written;
}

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
  writePng(outDir / "fitness.png", renderPlot(context, plot, scenario.render.plot));
  writeFileAtomically(outDir / "fitness.csv", plotCsv(plot));
  for (const char* name : {"fitness.png", "fitness.csv"}) written.push_back(outDir / name);
  const gnp::NodeLibrary& library = *scenario.controller.gnp->library;
  if (library.connectionCount() > kMaxDrawnEdges) return written;  // too large to lay out in bounded time (validate warns)
  const std::vector<std::uint8_t> graph =
      renderDotPng(gnp::toDot(result.tested.front().individual, library, individualTitle(scenario, result.tested.front())));
  writeFileAtomically(outDir / "individual.png", std::string_view(reinterpret_cast<const char*>(graph.data()), graph.size()));
  written.push_back(outDir / "individual.png");
  return written;
}

}  // namespace gnplab
