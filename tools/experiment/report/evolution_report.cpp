#include "tools/experiment/report/evolution_report.hpp"

#include <cmath>
#include <numeric>
#include <nlohmann/json.hpp>

#include "controllers/gnp/dot.hpp"
#include "sim/csv.hpp"
#include "sim/number_text.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/experiment/report/summary_json.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/gnp_individual_file.hpp"

namespace gnplab {

std::string generationCsvLine(const evolution::GenerationStats& s) {
  std::string line = std::to_string(s.generation);
  for (double v : {s.best, s.mean, s.worst, s.top[1], s.top[2], s.bestBeforeHillClimbing}) appendCsvNumber(line, v);
  line += s.hillClimbed ? ",yes," : ",no,";
  line += std::to_string(s.hillClimbEvaluations) + "," + std::to_string(s.hillClimbSkipped) + "," + std::to_string(s.skipped) + "," +
          std::to_string(s.cacheHits);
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
  // The steps in which no processing node acted (a judgment cycle): no node's.
  out += "-1,judgment_cycle";
  for (bool test : {true, false}) {
    for (long steps : run.passedStepsByWall(test)) out.append(",").append(std::to_string(steps));
  }
  return out + "\n";
}

std::string testedIndividualsCsv(const EvolutionResult& result, const gnp::NodeLibrary& run) {
  std::string out = "rank,fitness_rank,individual,fitness,score";
  for (const SpanMetricInfo& m : kSpanMetrics) out.append(",test_").append(m.name);
  out += ",reachable_nodes,chosen\n";
  for (std::size_t r = 0; r < result.tested.size(); ++r) {
    const TestedIndividual& t = result.tested[r];
    out += std::to_string(r + 1) + "," + std::to_string(t.fitnessRank) + "," + std::to_string(t.index);
    appendCsvNumber(out, t.fitness);
    appendCsvNumber(out, t.score);
    for (double v : t.test) appendCsvNumber(out, v);
    out.append(",").append(std::to_string(gnp::reachableCount(t.individual, run)));
    out += r == 0 ? ",yes\n" : ",no\n";
  }
  return out;
}

std::string frontCsv(const EvolutionResult& result) {
  std::string out = "individual,reachable_nodes,fitness,front,score\n";
  for (std::size_t i = 0; i < result.finalSizes.size(); ++i) {
    out.append(std::to_string(i)).append(",").append(std::to_string(result.finalSizes[i]));
    appendCsvNumber(out, result.finalFitness[i]);
    out.append(",").append(std::to_string(result.finalFront[i])).append(",");
    for (const TestedIndividual& t : result.tested) {
      if (t.index == i) {
        out.pop_back();
        appendCsvNumber(out, t.score);
        break;
      }
    }
    out += "\n";
  }
  return out;
}

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kFaultsListed = 20;  ///< summary.json lists the first skipped evaluations (all are counted)

}  // namespace

std::string frontTitle(const Scenario& scenario, const TestedIndividual& t) {
  return scenario.name + " | front: individual " + std::to_string(t.index) + " (fitness " + numberText(std::round(t.fitness * 100) / 100) +
         ", held-out score " + numberText(std::round(t.score * 1000) / 1000) + ")";
}

std::string individualTitle(const Scenario& scenario, const TestedIndividual& t) {
  return scenario.name + " | chosen individual " + std::to_string(t.index) + " (fitness rank " + std::to_string(t.fitnessRank) +
         ", fitness " + numberText(std::round(t.fitness * 100) / 100) + ")";
}

std::vector<std::filesystem::path> writeEvolutionOutputs(const Scenario& scenario, const EvolutionResult& result,
                                                         const std::filesystem::path& outDir) {
  std::vector<std::filesystem::path> written = result.chosenRun.traceFiles;
  const auto write = [&](const std::string& name, const std::string& content) {
    writeFileAtomically(outDir / name, content);
    written.push_back(outDir / name);
  };
  const gnp::NodeLibrary& run = *scenario.controller.gnp->library;
  const TestedIndividual& chosen = result.tested.front();
  const gnp::NodeLibrary& library = gnp::nodesOf(chosen.individual, run);  // the chosen one's nodes
  write("scenario.resolved.yaml", scenario.resolvedYaml);
  write("individual.yaml", gnpIndividualYaml(chosen.individual, run, chosen.fitness));
  write("individual.dot", gnp::toDot(chosen.individual, run, individualTitle(scenario, chosen)));
  write("tested_individuals.csv", testedIndividualsCsv(result, run));
  if (!result.finalSizes.empty()) {
    write("front.csv", frontCsv(result));
    // Every re-tested individual, to run or inspect: front/individual_<index in front.csv>.
    std::filesystem::create_directories(outDir / "front");
    for (const TestedIndividual& t : result.tested) {
      const std::string stem = "front/individual_" + std::to_string(t.index);
      write(stem + ".yaml", gnpIndividualYaml(t.individual, run, t.fitness));
      write(stem + ".dot", gnp::toDot(t.individual, run, frontTitle(scenario, t)));
    }
  }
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
  // runs of the same scenario and seed (a resumed run: its last part's threads and ranks, all its
  // time). threads are the evaluator's on each MPI rank; mpi_ranks 1: no MPI.
  j["execution"] = {{"threads", result.threads},
                    {"mpi_ranks", result.ranks},
                    {"wall_time_s", result.evolutionWallTimeS},
                    {"world_steps_simulated", result.simulatedSteps},
                    {"cache_hits", result.cacheHits},
                    {"cache_megabytes", static_cast<double>(result.cacheBytes) / (1024.0 * 1024.0)},
                    {"cache_restarts", result.cacheRestarts},
                    {"generations_per_second", result.evolutionWallTimeS > 0 ? e.generation.generations / result.evolutionWallTimeS : 0.0}};
  if (result.ranks > 1) {
    const distributed::Farm::Traffic& t = result.traffic;
    j["execution"]["mpi_traffic"] = {{"batches", t.batches},       {"packets", t.packets},      {"reclaimed", t.reclaimed},
                                     {"duplicated", t.duplicated}, {"bytes_sent", t.bytesSent}, {"bytes_received", t.bytesReceived}};
  }
  j["choose_by"] = enumName(kChoiceMeasureNames, e.choose);
  j["chosen"] = {{"individual", chosen.index}, {"fitness_rank", chosen.fitnessRank}, {"fitness", chosen.fitness},
                 {"score", chosen.score}, {"nodes", library.size()}, {"reachable_nodes", gnp::reachableCount(chosen.individual, run)},
                 {"test_metrics", metricsJson(chosen.test)}};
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
  // Steps in which no processing node acted (a judgment cycle; scored as the fitness says).
  const auto passedSteps = [&](bool test) {
    const auto passed = result.chosenRun.passedStepsByWall(test);
    return std::accumulate(passed.begin(), passed.end(), 0L);
  };
  j["judgment_cycle_steps"] = {{"training", passedSteps(false)}, {"tests", passedSteps(true)}};
  j["metrics"] = metricsJson(result.chosenRun.meanTotal(false));
  j["test_metrics"] = metricsJson(result.chosenRun.meanTotal(true));
  j["episodes"] = episodesJson(scenario, result.chosenRun);  // the chosen individual's
  write("summary.json", j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  return written;
}

}  // namespace gnplab
