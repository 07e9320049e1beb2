#pragma once
/// A run's checkpoint (versioned YAML, written atomically), from which `gnplab run --resume`
/// goes on and ends exactly as the same run uninterrupted:
/// - an evolution's: the resolved scenario, the generations done with their figures, and the
///   population bred for the next generation (breeding and evaluation draw from (seed,
///   generation) only);
/// - a training run's, between two training episodes: what the controller learned and the
///   episodes done (every episode starts from a reset world and draws from (seed, episode)).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/controller.hpp"
#include "evolution/gnp_evaluator.hpp"
#include "evolution/gnp_evolution.hpp"
#include "sim/episode_result.hpp"
#include "tools/scenario/input_file.hpp"

namespace gnplab {

struct Scenario;

/// 2: every chapter 5 step scored, hill climbing on Appendix B's schedule; a version 1 checkpoint
/// would resume under other rules than it ran, so it is refused.
inline constexpr int kCheckpointFormatVersion = 2;

/// Where a training run (a scenario without `evolution`) stands after some training episodes.
struct TrainingProgress {
  LearnedState learned;                 ///< the controller's, after those episodes
  std::vector<EpisodeResult> episodes;  ///< the training episodes done, in order
  /// Per episode done, the file in the checkpoint's files folder its picture trace is read back
  /// from ("": the run keeps no traces).
  std::vector<std::string> pictureTraces;
  /// The files of those episodes kept in the checkpoint's files folder (streamed traces, node
  /// logs, picture traces): a resumed run puts them back into its output folder.
  std::vector<std::string> files;
  /// The size of every file of the files folder the checkpoint relies on: a resumed run refuses
  /// a file of another size (one cut short by a power cut: only the checkpoint is fsync'ed).
  std::map<std::string, std::uintmax_t> fileBytes;
};

struct Checkpoint {
  std::string scenarioSource;  ///< the scenario file the run started from
  std::string scenarioYaml;    ///< its scenario.resolved.yaml: what the run is resumed from
  evolution::EvolutionState state;
  std::vector<evolution::GenerationStats> generations;  ///< one per generation done
  std::vector<evolution::EvaluationFault> faults;       ///< the evaluations skipped so far
  long worldSteps = 0;
  double wallTimeS = 0.0;  ///< evolving (or training) time before the checkpoint, s
  std::optional<TrainingProgress> training;  ///< set: a training run's checkpoint (the evolution fields above unused)
  /// The files the run read besides its scenario, as they were when it started: a checkpoint
  /// whose scenario now reads a file of other content is refused.
  std::vector<InputFile> inputs;
};

/// Where an evolution checkpoint's generations are: a file beside it, one line per generation,
/// appended to as the run goes, of which the checkpoint holds the first `bytes`.
struct GenerationsFile {
  std::string name;  ///< a plain file name in the checkpoint's folder
  std::uintmax_t bytes = 0;
};

/// The checkpoint as YAML text. An evolution's generations are listed inline, or, when
/// `generations` is given, only named by it. A training checkpoint's episodes are written as `episodeLines`
/// says, as far as it goes (one trainingEpisodeYaml per episode, in order), and rendered here
/// beyond: a writer of many checkpoints renders each episode once.
std::string checkpointYaml(const Checkpoint& checkpoint, std::span<const std::string> episodeLines = {},
                           const std::optional<GenerationsFile>& generations = std::nullopt, const std::string* head = nullptr);
/// The part of checkpointYaml that does not change as a run goes on (format, scenario, inputs):
/// what a writer of many checkpoints passes back to it as `head`.
std::string checkpointHeadYaml(const Checkpoint& checkpoint);
/// One training episode's entry in the checkpoint (a line), with the file of its picture trace.
std::string trainingEpisodeYaml(const EpisodeResult& episode, const std::string& pictureTrace);
/// Read a checkpoint; throws ConfigError (file:line:column, key) when the file is not one, or
/// does not fit its own scenario (its node list, population, environments, learned table, and
/// the files it read, by digest). `scenario`, when given, is set to that scenario as it was read
/// for the checks: a resumed run goes on with it, so its files are read (and checked) once.
Checkpoint readCheckpoint(const std::string& path, Scenario* scenario = nullptr);
/// Where a run into output folder DIR keeps its checkpoint: DIR.checkpoint.yaml beside DIR
/// (never inside: DIR is replaced as a whole only when the run ends).
std::filesystem::path checkpointPathFor(const std::filesystem::path& outDir);
/// Where a training run's checkpoint keeps the files of its episodes: DIR.checkpoint.files/.
std::filesystem::path checkpointFilesFor(const std::filesystem::path& outDir);
/// Where an evolution's checkpoint keeps its generations: DIR.checkpoint.generations.csv.
std::filesystem::path checkpointGenerationsFor(const std::filesystem::path& outDir);
/// The first line of every generations file gnplab writes.
inline constexpr std::string_view kGenerationsFileHeader =
    "generation,best,mean,worst,top1,top2,top3,best_before_hill_climbing,wall_time_s,hill_climbed,hill_climb_evaluations,"
    "hill_climb_skipped,skipped,cache_hits\n";
/// The same before the cache_hits column (such checkpoints are read as 0 hits).
inline constexpr std::string_view kGenerationsFileHeaderWithoutHits =
    "generation,best,mean,worst,top1,top2,top3,best_before_hill_climbing,wall_time_s,hill_climbed,hill_climb_evaluations,"
    "hill_climb_skipped,skipped\n";

/// Writes an evolution's checkpoints into DIR.checkpoint.yaml with their generations appended
/// to DIR.checkpoint.generations.csv, so a checkpoint costs the same at generation 20 000 as at
/// generation 5 (rewriting every generation done made a run's checkpoints quadratic in its
/// length). Each write appends the new generations, fsyncs them, then replaces the checkpoint
/// atomically: a kill at any moment leaves the last checkpoint whole, naming a prefix of the file.
class EvolutionCheckpointWriter {
 public:
  explicit EvolutionCheckpointWriter(const std::filesystem::path& outDir);
  ~EvolutionCheckpointWriter();
  EvolutionCheckpointWriter(const EvolutionCheckpointWriter&) = delete;
  EvolutionCheckpointWriter& operator=(const EvolutionCheckpointWriter&) = delete;
  void write(const Checkpoint& checkpoint);

 private:
  std::filesystem::path m_checkpoint, m_generations;
  int m_fd = -1;             ///< the generations file, open for appending after the first write
  std::size_t m_lines = 0;   ///< generations in it
  std::uintmax_t m_bytes = 0;
  std::string m_head;        ///< checkpointHeadYaml, rendered once
};

}  // namespace gnplab
