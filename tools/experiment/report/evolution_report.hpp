#pragma once
/// What an evolution run leaves in its folder: generations.csv's lines, Table 3.5's file, the
/// nodes in charge by wall, the chosen individual, summary.json — and its pictures.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tools/experiment/evolution_run.hpp"

namespace gnplab {

/// The title of the chosen individual's graph: "NAME | chosen individual I (fitness rank R, fitness F)".
std::string individualTitle(const Scenario& scenario, const TestedIndividual& t);
/// The title of a re-tested front point's graph picture (front/individual_N.png).
std::string frontTitle(const Scenario& scenario, const TestedIndividual& t);

/// nodes_by_wall.csv: per node, the steps it was in charge with the robot near no wall and
/// within metrics.in_charge_near_wall_cm of each wall, in the held-out tests and in training; a
/// last row (node −1, judgment_cycle) counts the steps in which no node acted.
std::string nodesByWallCsv(const RunResult& run, const gnp::NodeLibrary& library);
/// Table 3.5's file: the re-tested individuals, ranked.
std::string testedIndividualsCsv(const EvolutionResult& result, const gnp::NodeLibrary& run);
/// Where the node list evolves: every individual of the last population with its size, fitness,
/// front (0: non-dominated) and, if it was re-tested, its held-out score.
std::string frontCsv(const EvolutionResult& result);
/// One line of generations.csv, newline included (the header: kGenerationsCsvHeader).
std::string generationCsvLine(const evolution::GenerationStats& stats);
inline constexpr std::string_view kGenerationsCsvHeader =
    "generation,best,mean,worst,second,third,best_before_hill_climbing,hill_climbed,hill_climb_evaluations,hill_climb_skipped,"
    "skipped,cache_hits,wall_time_s";

/// Write what the run leaves besides the streamed files and the pictures: scenario.resolved.yaml,
/// individual.yaml/.dot, tested_individuals.csv, nodes_by_wall.csv, summary.json.
std::vector<std::filesystem::path> writeEvolutionOutputs(const Scenario& scenario, const EvolutionResult& result,
                                                         const std::filesystem::path& outDir);
/// fitness.png (Figure 3.20) with its data, fitness.csv (the same numbers as generations.csv),
/// individual.png, and the chosen individual's run pictures (writeRunPictures). Throws RenderError.
std::vector<std::filesystem::path> writeEvolutionPictures(const Scenario& scenario, const EvolutionResult& result,
                                                          const std::filesystem::path& outDir);

}  // namespace gnplab
