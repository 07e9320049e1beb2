#pragma once
/// An evolution's checkpoint (versioned YAML, written atomically): the resolved scenario, the
/// generations done with their figures, and the population bred for the next generation.
/// Breeding and evaluation draw from (seed, generation) only, so a run resumed from it ends
/// exactly as the same run uninterrupted.
#include <filesystem>
#include <string>
#include <vector>

#include "evolution/gnp_evaluator.hpp"
#include "evolution/gnp_evolution.hpp"

namespace gnplab {

inline constexpr int kCheckpointFormatVersion = 1;

struct Checkpoint {
  std::string scenarioSource;  ///< the scenario file the run started from
  std::string scenarioYaml;    ///< its scenario.resolved.yaml: what the run is resumed from
  evolution::EvolutionState state;
  std::vector<evolution::GenerationStats> generations;  ///< one per generation done
  std::vector<evolution::EvaluationFault> faults;       ///< the evaluations skipped so far
  long worldSteps = 0;
  double wallTimeS = 0.0;  ///< evolving time before the checkpoint, s
};

/// The checkpoint as YAML text.
std::string checkpointYaml(const Checkpoint& checkpoint);
/// Read a checkpoint; throws ConfigError (file:line:column, key) when the file is not one. Its
/// individuals are checked against the scenario's node list when the run restores them.
Checkpoint readCheckpoint(const std::string& path);
/// Where a run into output folder DIR keeps its checkpoint: DIR.checkpoint.yaml beside DIR
/// (never inside: DIR is replaced as a whole only when the run ends).
std::filesystem::path checkpointPathFor(const std::filesystem::path& outDir);

}  // namespace gnplab
