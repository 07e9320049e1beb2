#include "tools/experiment/training_checkpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/config_node.hpp"

namespace gnplab {

namespace fs = std::filesystem;

namespace {

/// `to` becomes another name of `from` (replacing what `to` was).
void linkReplacing(const fs::path& from, const fs::path& to) {
  std::error_code ignored;
  fs::remove(to, ignored);
  if (::link(from.c_str(), to.c_str()) != 0) {
    throw std::runtime_error(to.string() + ": cannot link to " + from.string() + ": " + std::strerror(errno));
  }
}

}  // namespace

TrainingCheckpointFiles::TrainingCheckpointFiles(const Scenario& scenario, const fs::path& target, fs::path staging)
    : m_scenario(scenario), m_checkpoint(checkpointPathFor(target)), m_files(checkpointFilesFor(target)), m_staging(std::move(staging)) {}

void TrainingCheckpointFiles::write(const TrainingProgress& progress, std::span<const EpisodeResult> episodes, double wallTimeS) {
  std::error_code ec;
  fs::create_directories(m_files, ec);
  if (ec) throw std::runtime_error(m_files.string() + ": cannot create the folder: " + ec.message());
  if (!fs::exists(m_files / kCheckpointFilesMarker, ec)) {  // also into a folder a kill or an older gnplab left without it
    writeFileAtomically(m_files / kCheckpointFilesMarker, "gnplab: the files of the training checkpoint beside this folder\n");
  }
  Checkpoint c{m_scenario.sourcePath, m_scenario.resolvedYaml, {}, {}, {}, 0, wallTimeS, progress, m_scenario.inputs};
  for (const std::string& f : progress.files) {
    if (!m_bytes.contains(f)) {
      linkReplacing(m_staging / f, m_files / f);
      m_bytes[f] = fs::file_size(m_files / f);
    }
  }
  std::vector<std::string>& pictures = c.training->pictureTraces;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    if (episodes[i].trace.rows.empty()) {  // no trace kept (RunRecording::onlyDrawnTraces)
      pictures.emplace_back();
      continue;
    }
    // A streamed trace of every step is the picture trace itself (TraceRecorder keeps every
    // step when its stride is 1); any other is written out.
    const std::string streamed = episodeTraceFileName(m_scenario, m_scenario.task.environments[i], false);
    if (episodes[i].trace.stride == 1 && m_bytes.contains(streamed)) {
      pictures.push_back(streamed);
      continue;
    }
    pictures.push_back("picture_trace_" + std::to_string(i + 1) + ".csv");
    if (m_bytes.contains(pictures.back())) continue;
    const fs::path path = m_files / pictures.back();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << traceToCsv(episodes[i].trace);
    out.close();
    if (!out) throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(errno));
    m_bytes[pictures.back()] = fs::file_size(path);
  }
  c.training->fileBytes = m_bytes;  // all of them are of these episodes
  for (std::size_t i = m_episodeLines.size(); i < episodes.size(); ++i) {
    m_episodeLines.push_back(trainingEpisodeYaml(progress.episodes[i], pictures[i]));
  }
  if (m_head.empty()) m_head = checkpointHeadYaml(c);
  writeFileAtomically(m_checkpoint, checkpointYaml(c, m_episodeLines, std::nullopt, &m_head));
}

void TrainingCheckpointFiles::restore(Checkpoint& c) {
  TrainingProgress& t = *c.training;
  if (!t.files.empty() || !t.fileBytes.empty()) {
    std::error_code ignored;
    const fs::file_status folder = fs::symlink_status(m_files, ignored);
    if (!fs::is_directory(folder)) {
      throw ConfigError(m_checkpoint.string() + ": error: " + m_files.string() + ", the checkpoint's files folder, is " +
                        (fs::is_symlink(folder) ? "a symbolic link" : "missing or not a folder"));
    }
  }
  const auto kept = [&](const std::string& name) {
    const fs::path path = m_files / name;
    std::error_code ec;
    // Only a regular file is taken back: a symbolic link of the recorded size would put a link to
    // anything into the output folder.
    const fs::file_status st = fs::symlink_status(path, ec);
    if (!ec && fs::exists(st) && !fs::is_regular_file(st)) {
      throw ConfigError(m_checkpoint.string() + ": error: " + path.string() + ", a file of the checkpoint, is not a regular file (" +
                        (fs::is_symlink(st) ? "a symbolic link" : "a folder or special file") + "); gnplab wrote a plain file there");
    }
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (ec || bytes != t.fileBytes.at(name)) {
      throw ConfigError(m_checkpoint.string() + ": error: " + path.string() + ", a file of the checkpoint, is " +
                        (ec ? std::string("missing") : "cut short or changed (" + std::to_string(bytes) + " bytes, not " +
                                                           std::to_string(t.fileBytes.at(name)) + ")"));
    }
    m_bytes[name] = bytes;
    return path;
  };
  for (const std::string& f : t.files) linkReplacing(kept(f), m_staging / f);
  for (std::size_t i = 0; i < t.episodes.size(); ++i) {
    if (t.pictureTraces[i].empty()) continue;
    const fs::path path = kept(t.pictureTraces[i]);
    std::ifstream in(path, std::ios::binary);
    const long stride = t.episodes[i].trace.stride;
    try {
      t.episodes[i].trace = parseTraceCsv(in, path.string());
    } catch (const std::runtime_error& e) {
      throw ConfigError(m_checkpoint.string() + ": error: " + e.what());
    }
    t.episodes[i].trace.stride = stride;
  }
}

namespace {

/// True if `path` is a regular file that opens with `header`.
bool startsWith(const fs::path& path, std::string_view header) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return false;
  std::string head(header.size(), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  return in && head == header;
}

/// True if `path` opens as every checkpoint gnplab writes does.
bool isGnplabCheckpoint(const fs::path& path) { return startsWith(path, "format: gnplab-checkpoint\n"); }

}  // namespace

void removeCheckpoint(const fs::path& target, bool ownRun) {
  const fs::path checkpoint = checkpointPathFor(target), files = checkpointFilesFor(target), generations = checkpointGenerationsFor(target);
  if (!ownRun) {  // the checkpoint of the run that ends now (written under its lock) needs no proof
    std::error_code ec;
    const auto exists = [&](const fs::path& p) { return fs::exists(fs::symlink_status(p, ec)); };
    if (exists(checkpoint) && !isGnplabCheckpoint(checkpoint)) {
      throw OutputRefused(checkpoint.string() + ": error: is not a checkpoint gnplab wrote, so gnplab leaves it; a run into " +
                          target.string() + " keeps its checkpoint there: move the file away, or choose another --out");
    }
    if (exists(files) && !(fs::is_directory(fs::symlink_status(files, ec)) && fs::is_regular_file(fs::symlink_status(files / kCheckpointFilesMarker, ec)))) {
      throw OutputRefused(files.string() + ": error: is not a checkpoint's files folder gnplab wrote (it has no " +
                          std::string(kCheckpointFilesMarker) + "), so gnplab leaves it; move it away, or choose another --out");
    }
    if (exists(generations) && !startsWith(generations, kGenerationsFileHeader) && !startsWith(generations, kGenerationsFileHeaderWithoutHits)) {
      throw OutputRefused(generations.string() + ": error: is not a checkpoint's generations file gnplab wrote, so gnplab leaves "
                          "it; move it away, or choose another --out");
    }
  }
  std::error_code ignored;
  fs::remove(checkpoint, ignored);
  fs::remove(generations, ignored);
  fs::remove_all(files, ignored);
}

}  // namespace gnplab
