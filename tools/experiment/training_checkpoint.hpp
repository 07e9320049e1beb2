#pragma once
/// A training run's checkpoint on disk: DIR.checkpoint.yaml (written atomically) and the
/// folder DIR.checkpoint.files/ with the files of the episodes it holds — their streamed traces
/// and node logs (hard links to the files in the staging folder: no copy) and, where no
/// streamed trace holds an episode's picture trace exactly, that trace as CSV.
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "tools/experiment/run.hpp"

namespace gnplab {

class TrainingCheckpointFiles {
 public:
  /// For a run of `scenario` into `target` that writes into `staging`.
  TrainingCheckpointFiles(const Scenario& scenario, const std::filesystem::path& target, std::filesystem::path staging);

  /// The episodes' files first, then the checkpoint that names them: a run killed in between
  /// leaves the previous checkpoint whole (a file it names is never replaced by another run's).
  void write(const TrainingProgress& progress, std::span<const EpisodeResult> episodes, double wallTimeS);
  /// Put `checkpoint`'s files back into the staging folder and load its episodes' picture
  /// traces; throws ConfigError naming a file that is missing or malformed.
  void restore(Checkpoint& checkpoint);

 private:
  const Scenario& m_scenario;
  std::filesystem::path m_checkpoint, m_files, m_staging;
  std::map<std::string, std::uintmax_t> m_bytes;  ///< the files in m_files that belong to this run, and their sizes
  std::vector<std::string> m_episodeLines;  ///< the episodes done, as the checkpoint writes them (each rendered once)
  std::string m_head;  ///< checkpointHeadYaml, rendered once
};

/// The file that marks DIR.checkpoint.files/ as gnplab's.
inline constexpr const char* kCheckpointFilesMarker = ".gnplab-checkpoint-files";

/// Remove a run's checkpoint and its files folder (the run is complete, or a new run replaces
/// it), but only what gnplab can prove it wrote: a checkpoint file that opens with the
/// checkpoint format's header, a files folder that holds kCheckpointFilesMarker. Anything else
/// by those names is left as it is and named in the OutputRefused thrown (exit 2). `ownRun`: the
/// checkpoint of the run that ends now, removed without that proof.
void removeCheckpoint(const std::filesystem::path& target, bool ownRun = false);

}  // namespace gnplab
