#pragma once
/// What a sweep leaves in its folder: sweep.csv/.json, the transfer table, the per-window and
/// fitness plots over seeds, and the tables other commands build from sweep groups.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/experiment/sweep.hpp"

namespace gnplab {

/// Writes sweep.csv and sweep.json into outDir, and with transfer runs transfer.md and
/// transfer.csv (per scenario, trained on, tested on: the test metrics). Returns the files written.
std::vector<std::filesystem::path> writeSweepOutputs(const SweepResult& result, const std::filesystem::path& outDir);
/// windows_ball_angle.png/.csv and, when a scenario evolves, fitness.png/.csv (each group's
/// top-3 fitness per generation, mean over seeds); a RenderError is left to the caller.
std::vector<std::filesystem::path> writeSweepPictures(const SweepResult& result, const std::filesystem::path& outDir);

/// Text for a Markdown table cell: a | would end the cell.
std::string markdownCell(std::string_view text);

/// A Markdown and a CSV table of sweep groups (transfer.md, methods.md): one row per add(),
/// its leading cells, then the group's seeds, mean training cost (wall time on one thread,
/// world steps) and every metric of `stats` as mean ± sd.
class GroupTable {
 public:
  /// The leading columns' names in each table.
  GroupTable(const std::vector<std::string>& markdownColumns, const std::vector<std::string>& csvColumns);
  /// Cells as they are written: Markdown cells raw, CSV cells quoted by the caller if need be.
  void add(const std::vector<std::string>& markdownCells, const std::vector<std::string>& csvCells, const SweepGroup& group,
           const std::array<MeanSd, kSpanMetrics.size()>& stats);
  const std::string& markdown() const { return m_markdown; }
  const std::string& csv() const { return m_csv; }

 private:
  std::string m_markdown, m_csv;
};

/// A text table of the groups for the terminal.
std::string sweepTable(const SweepResult& result);

}  // namespace gnplab
