#include "tools/experiment/run_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tools/experiment/training_checkpoint.hpp"
#include "tools/scenario/output_folder.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/experiment/report/evolution_report.hpp"
#include "tools/experiment/report/replay_report.hpp"

namespace gnplab {

namespace {

namespace fs = std::filesystem;

/// Lines appended to a file, each with one write(2): a reader never sees a torn line.
class LineLog {
 public:
  explicit LineLog(const fs::path& path) : m_path(path), m_fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644)) {
    if (m_fd < 0) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
  }
  ~LineLog() { ::close(m_fd); }
  LineLog(const LineLog&) = delete;
  LineLog& operator=(const LineLog&) = delete;
  void append(std::string_view line) {
    if (::write(m_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
      throw std::runtime_error(m_path.string() + ": cannot write: " + std::strerror(errno));
    }
  }

 private:
  fs::path m_path;
  int m_fd;
};

/// Draw pictures after the numbers are written: a drawing failure keeps the numbers and is
/// reported in outputs.pictureError (a gnplab built without pictures: outputs.picturesNotBuilt).
void drawPictures(const std::function<std::vector<fs::path>()>& draw, std::vector<fs::path>& written, FolderOutputs& outputs) {
  try {
    const auto pictures = draw();
    written.insert(written.end(), pictures.begin(), pictures.end());
  } catch (const PicturesNotBuilt&) {
    outputs.picturesNotBuilt = true;
  } catch (const RenderError& e) {
    outputs.pictureError = e.what();
  }
}

void evolve(FolderRun& out, OutputFolder& folder, const RunRecording& recording, RunObserver& observer, const FolderRunOptions& o,
            const Checkpoint* resumeFrom) {
  const Scenario& scenario = out.scenario;
  observer.started(scenario, folder.target(), folder.staging(), resumeFrom);
  LineLog log(folder.staging() / "generations.csv");
  log.append(std::string(kGenerationsCsvHeader) + "\n");
  if (resumeFrom) {
    for (const evolution::GenerationStats& g : resumeFrom->generations) log.append(generationCsvLine(g));
  }
  double elapsed = resumeFrom ? resumeFrom->wallTimeS : 0.0;
  EvolutionControl control;
  control.resumeFrom = resumeFrom;
  control.checkpointEvery = o.checkpointEvery;
  EvolutionCheckpointWriter checkpoints(folder.target());
  control.writeCheckpoint = [&](const Checkpoint& c) { checkpoints.write(c); };
  control.stopRequested = [&] { return observer.stopRequested(); };
  out.evolution = runEvolution(
      scenario, recording,
      [&](const evolution::GenerationStats& g) {
        log.append(generationCsvLine(g));
        elapsed += g.wallTimeS;
        observer.generationDone(g, elapsed);
      },
      control);
  const EvolutionResult& result = *out.evolution;
  auto written = writeEvolutionOutputs(scenario, result, folder.staging());
  written.push_back(folder.staging() / "generations.csv");
  drawPictures([&] { return writeEvolutionPictures(scenario, result, folder.staging()); }, written, out.outputs);
  drawPictures([&] { return writeRunReplay(scenario, folder.staging()); }, written, out.outputs);
  if (!result.interrupted && observer.stopRequested()) throw RunStopped("while the pictures were drawn");
  out.outputs.written = folder.commit(written);
  if (result.interrupted) {
    out.outcome = FolderRun::Outcome::Interrupted;
    out.interruptedInLastGeneration = result.generations.size() == static_cast<std::size_t>(scenario.evolution->generation.generations);
    if (!out.interruptedInLastGeneration) return;
  }
  removeCheckpoint(folder.target(), true);  // the run is complete: nothing to resume
}

void train(FolderRun& out, OutputFolder& folder, const RunRecording& recording, RunObserver& observer, const FolderRunOptions& o,
           Checkpoint* resumeFrom) {
  const Scenario& scenario = out.scenario;
  TrainingCheckpointFiles files(scenario, folder.target(), folder.staging());
  TrainingControl control;
  control.checkpointSteps = o.checkpointSteps;
  control.writeCheckpoint = [&](const TrainingProgress& p, std::span<const EpisodeResult> episodes, double wallTimeS) {
    files.write(p, episodes, wallTimeS);
  };
  if (resumeFrom) {
    files.restore(*resumeFrom);
    control.resumeFrom = resumeFrom;
  }
  observer.started(scenario, folder.target(), folder.staging(), resumeFrom);
  out.run = runScenario(scenario, recording, control);
  const RunResult& result = *out.run;
  auto written = writeRunOutputs(scenario, result, folder.staging());
  drawPictures([&] { return writeRunPictures(scenario, result, folder.staging()); }, written, out.outputs);
  drawPictures([&] { return writeRunReplay(scenario, folder.staging()); }, written, out.outputs);
  if (!result.interrupted && observer.stopRequested()) throw RunStopped("while the pictures were drawn");
  out.outputs.written = folder.commit(written);
  if (result.interrupted) {
    out.outcome = FolderRun::Outcome::Interrupted;
    return;
  }
  removeCheckpoint(folder.target(), true);  // the run is complete: nothing to resume
}

/// The run itself, once the folder is this run's (its FolderLock held by the caller) and its scenario read.
FolderRun runLocked(Scenario scenario, const fs::path& out, RunObserver& observer, const FolderRunOptions& options,
                    Checkpoint* checkpoint) {
  FolderRun run;
  run.scenario = std::move(scenario);
  for (const std::string& w : run.scenario.warnings) observer.warning(w);
  observer.folderTaken();  // before the staging folder exists: a stop from here on removes it
  OutputFolder folder(out);  // refuses a folder it may not replace before anything runs
  run.target = folder.target();
  RunRecording recording;
  recording.keepTraces = run.scenario.output.tracePng;
  recording.onlyDrawnTraces = true;
  if (run.scenario.output.traceCsv) recording.traceFolder = folder.staging();
  recording.stopRequested = [&observer] { return observer.stopRequested(); };
  if (const fs::path old = checkpointPathFor(folder.target()); !checkpoint) {
    if (fs::exists(old)) {
      observer.warning("gnplab: warning: " + old.string() + " of an interrupted run is replaced by this new run (gnplab run --resume " +
                       folder.target().string() + " goes on with an interrupted one)");
    }
    removeCheckpoint(folder.target());
  }
  try {
    if (run.scenario.evolution) {
      evolve(run, folder, recording, observer, options, checkpoint);
    } else {
      train(run, folder, recording, observer, options, checkpoint);
    }
  } catch (const RunStopped& e) {
    // Stopped while finishing: nothing is committed, so the folder keeps the earlier outputs.
    run.outcome = FolderRun::Outcome::Uncommitted;
    run.outputs.written.clear();
    run.stoppedWhile = e.what();
    run.resumable = fs::exists(checkpointPathFor(folder.target()));
  }
  return run;
}

}  // namespace

FolderOutputs writeIntoFolder(const fs::path& out, const std::function<std::vector<fs::path>(const fs::path&)>& numbers,
                              const std::function<std::vector<fs::path>(const fs::path&)>& pictures,
                              const std::function<bool()>& stopRequested) {
  OutputFolder folder(out);  // refuses a folder it may not replace before anything runs
  FolderOutputs outputs;
  std::vector<fs::path> written = numbers(folder.staging());
  if (pictures) drawPictures([&] { return pictures(folder.staging()); }, written, outputs);
  if (stopRequested && stopRequested()) throw RunStopped("before the outputs were complete");  // never commit what a stop cut short
  outputs.written = folder.commit(written);
  return outputs;
}

FolderRun runIntoFolder(const Scenario& scenario, const fs::path& out, RunObserver& observer, const FolderRunOptions& options) {
  // One run at a time into the folder: a second run waits, so it never removes or resumes the
  // first one's checkpoint while that one writes it.
  const FolderLock lock(out, [&observer](long pid) { observer.waitingForFolder(pid); });
  return runLocked(scenario, out, observer, options, nullptr);
}

FolderRun resumeIntoFolder(const fs::path& out, RunObserver& observer, const FolderRunOptions& options, std::optional<int> threads,
                           const std::string& scenarioPath) {
  // The folder is taken before its checkpoint is read: the checkpoint is never read while
  // another run writes it.
  const FolderLock lock(out, [&observer](long pid) { observer.waitingForFolder(pid); });
  const std::string checkpointPath = checkpointPathFor(out).string();
  if (!fs::exists(checkpointPath)) {
    throw ConfigError(checkpointPath + ": error: no checkpoint to resume from (a run into " + out.string() +
                      " that was interrupted leaves one; a completed run removes it)");
  }
  Scenario s;  // the checkpoint's own, as readCheckpoint read and checked it
  Checkpoint checkpoint = readCheckpoint(checkpointPath, &s);
  if (threads && s.evolution) s.evolution->threads = *threads;  // as loadScenario applies it
  if (!scenarioPath.empty()) {
    // Compared as resolved under one name (the name does not change a result).
    const Scenario given = loadScenario(scenarioPath, {});
    if (parseScenario(given.resolvedYaml, scenarioPath).resolvedYaml != parseScenario(checkpoint.scenarioYaml, scenarioPath).resolvedYaml) {
      throw ConfigError(scenarioPath + ": error: this is not the scenario the run in " + out.string() + " was started with (" +
                        checkpoint.scenarioSource + " as it was then); resume without naming a scenario, or start a new run into another folder");
    }
  }
  s.sourcePath = checkpoint.scenarioSource;
  s.resolvedYaml = checkpoint.scenarioYaml;  // the outputs are those of the run that was started
  return runLocked(std::move(s), out, observer, options, &checkpoint);
}

}  // namespace gnplab
