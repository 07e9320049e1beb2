#pragma once
/// A command's output folder, replaced as a set. Everything is written into a fresh staging
/// folder beside the target (.NAME.staging-PID); commit() swaps it into place with one atomic
/// rename (renameat2 RENAME_EXCHANGE) and removes the old content. So a reader sees either the
/// earlier run's complete outputs or this run's, never a mixture; a failed or killed run leaves
/// the earlier outputs untouched (what a killed run leaves behind is removed by the next run);
/// and concurrent runs into one folder each leave a complete set (the last to finish wins).
#include <filesystem>
#include <functional>
#include <vector>

#include "tools/scenario/atomic_file.hpp"

namespace gnplab {

/// One writer at a time for an output folder and what lies beside it (a run's checkpoint and its
/// files folder): an exclusive flock(2) on a hidden lock file beside the target (.NAME.lock),
/// held while the object lives. A second writer waits until the first is done, so concurrent
/// runs into one folder each finish in turn and never remove each other's checkpoint. The lock
/// file is removed on release; a waiter that was handed the lock of a removed file tries again,
/// so two writers never hold two locks of one name. The kernel releases the lock of a killed
/// process, so nothing a killed run leaves blocks the next one.
class FolderLock {
 public:
  /// Blocks until the lock is held; `onWait(pid)` is called once first when another process
  /// (pid, 0 if unknown) holds it.
  FolderLock(const std::filesystem::path& target, const std::function<void(long pid)>& onWait = {});
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::filesystem::path m_path;
  int m_fd = -1;
};

class OutputFolder {
 public:
  /// The name of the marker file that says a folder holds gnplab outputs.
  static constexpr const char* kMarker = ".gnplab-output";

  /// Checks that `target` may be replaced — absent, an empty folder, or a folder gnplab wrote
  /// (it holds kMarker, or from before the marker scenario.resolved.yaml or sweep.json) — else
  /// throws OutputRefused; creates the parent folders and the
  /// staging folder, after removing staging folders of dead processes.
  explicit OutputFolder(const std::filesystem::path& target);
  ~OutputFolder();  ///< removes the staging folder unless committed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where to write now.
  const std::filesystem::path& staging() const { return m_staging; }
  const std::filesystem::path& target() const { return m_target; }
  /// Put the staging folder in place of the target; returns the written paths as they are now
  /// (under the target).
  std::vector<std::filesystem::path> commit(const std::vector<std::filesystem::path>& written);

 private:
  void moveWithoutExchange();

  std::filesystem::path m_target;
  std::filesystem::path m_staging;
  bool m_committed = false;
};

}  // namespace gnplab
