#pragma once
/// A run into an output folder, as `gnplab run` does it: the scenario's numbers and pictures
/// written into a staging folder beside DIR and swapped into place at the end (DIR holds one
/// run's complete outputs, never a mixture), checkpoints while it runs (DIR.checkpoint.yaml),
/// a clean stop on request, and the resume of an interrupted run that ends exactly as the
/// uninterrupted one would have. One writer at a time: a second run into DIR waits.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tools/experiment/evolution_run.hpp"
#include "tools/experiment/run.hpp"
#include "tools/scenario/checkpoint_file.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab {

inline constexpr int kDefaultCheckpointEvery = 5;  ///< [ours] generations between checkpoints: results never depend on it
inline constexpr long kDefaultCheckpointSteps = 100'000;  ///< [ours] training steps between checkpoints (about 0.3 s of kinematic training)

/// What a run into a folder tells the program that started it, and asks it. Every hook has a
/// default that does nothing; the library itself prints nothing.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Another process (pid, 0 if unknown) writes into the folder: this run waits for it.
  virtual void waitingForFolder(long /*pid*/) {}
  /// The folder is this run's; nothing has been written yet. From here on a stop is handled
  /// cleanly (a program installs its signal handlers here).
  virtual void folderTaken() {}
  /// A scenario warning, or a checkpoint of an interrupted run that this new run replaces.
  virtual void warning(const std::string& /*text*/) {}
  /// The run into `target` starts (or, with `resumedFrom`, goes on); its files grow in `staging`.
  virtual void started(const Scenario& /*scenario*/, const std::filesystem::path& /*target*/, const std::filesystem::path& /*staging*/,
                       const Checkpoint* /*resumedFrom*/) {}
  /// An evolution finished a generation; `elapsedS` is the evolution's wall time so far
  /// (the resumed part included).
  virtual void generationDone(const evolution::GenerationStats& /*stats*/, double /*elapsedS*/) {}
  /// Asked between generations, between training episodes and every 256 steps of one: true
  /// stops the run cleanly (checkpoint, then the outputs of what was done).
  virtual bool stopRequested() { return false; }
};

struct FolderRunOptions {
  int checkpointEvery = kDefaultCheckpointEvery;    ///< an evolution checkpoints after every N generations (0: only when stopped)
  long checkpointSteps = kDefaultCheckpointSteps;  ///< a training run after the first episode past every N training steps (0: only when stopped)
};

/// What a folder of outputs holds once it is in place, and what became of its pictures.
struct FolderOutputs {
  std::vector<std::filesystem::path> written;  ///< the files now in the folder
  std::string pictureError;       ///< the pictures could not be drawn (the numbers were written): why
  bool picturesNotBuilt = false;  ///< no pictures: this gnplab is built without them (GNPLAB_WITH_RENDER=OFF)
};

/// How a run into a folder ended.
struct FolderRun {
  enum class Outcome {
    Complete,     ///< the folder holds the run's complete outputs; its checkpoint is removed
    Interrupted,  ///< stopped on request: the folder holds what was done, the checkpoint what a resume needs
    Uncommitted,  ///< stopped while finishing (tests, pictures): the folder is as it was
  };
  Outcome outcome = Outcome::Complete;
  Scenario scenario;                          ///< as it ran (a resume: the checkpoint's)
  std::filesystem::path target;               ///< the output folder, absolute
  FolderOutputs outputs;                      ///< the files now in the folder (none when Uncommitted), the pictures
  std::optional<RunResult> run;               ///< a scenario that does not evolve
  std::optional<EvolutionResult> evolution;   ///< one that does
  std::string stoppedWhile;  ///< Uncommitted: what the stop cut short
  bool resumable = false;    ///< Uncommitted: a checkpoint is there to resume from
  bool interruptedInLastGeneration = false;  ///< Interrupted during an evolution's last generation: the run is complete
};

/// Run `scenario` into `out` (a new run: an old checkpoint there is replaced). Throws
/// OutputRefused when `out` is not a folder gnplab may replace, ConfigError and std::exception
/// for a failure (the folder is then as it was).
FolderRun runIntoFolder(const Scenario& scenario, const std::filesystem::path& out, RunObserver& observer,
                        const FolderRunOptions& options = {});

/// Go on with the interrupted run whose output folder is `out`, from out's checkpoint.
/// `threads`: evaluator threads (results do not depend on them). `scenarioPath`, if given, must
/// be the scenario the run was started with (ConfigError otherwise).
FolderRun resumeIntoFolder(const std::filesystem::path& out, RunObserver& observer, const FolderRunOptions& options = {},
                           std::optional<int> threads = std::nullopt, const std::string& scenarioPath = {});

/// The outputs of an experiment other than a run (a sweep, a comparison, a calibration), written
/// into a folder as a set: the same staging folder and atomic swap as runIntoFolder, without
/// checkpoints.
/// Check that `out` may be replaced (OutputRefused, before anything runs), then call
/// `numbers(staging)` — it runs the experiment and writes its numeric outputs into the staging
/// folder, returning their paths — and `pictures(staging)`, and put the folder in place. A stop
/// (`stopRequested` true before the commit) commits nothing: RunStopped, the folder as it was.
FolderOutputs writeIntoFolder(const std::filesystem::path& out,
                              const std::function<std::vector<std::filesystem::path>(const std::filesystem::path&)>& numbers,
                              const std::function<std::vector<std::filesystem::path>(const std::filesystem::path&)>& pictures = {},
                              const std::function<bool()>& stopRequested = {});

}  // namespace gnplab
