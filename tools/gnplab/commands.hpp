#pragma once
/// The gnplab commands: one file each (cmd_*.cpp). Each adds its subcommand to the CLI11 app
/// and, when it is chosen, sets the exit status through `status`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <stdexcept>
#include <vector>

#include "tools/experiment/run_folder.hpp"
#include "tools/scenario/scenario.hpp"

namespace gnplab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  ///< the run itself failed (I/O, physics, pictures)
inline constexpr int kExitUsage = 2;    ///< bad command line or invalid input file

/// A bad command line or input discovered after parsing (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void addRunCommand(CLI::App& app, int& status);
void addValidateCommand(CLI::App& app, int& status);
void addRenderCommand(CLI::App& app, int& status);
void addReplayCommand(CLI::App& app, int& status);
void addSweepCommand(CLI::App& app, int& status);
void addCompareCommand(CLI::App& app, int& status);
void addCalibrateCommand(CLI::App& app, int& status);
void addCompareMethodsCommand(CLI::App& app, int& status);
void addBenchCommand(CLI::App& app, int& status);
void addExportFllCommand(CLI::App& app, int& status);

/// The options that override a scenario's keys, declared once for every command that has them.
enum OverrideOption : unsigned { kSeedOption = 1, kBackendOption = 2, kStepsOption = 4, kThreadsOption = 8, kEveryOverride = 15, kFormatOption = 16 };
/// Adds the options of `which` (OverrideOption bits) to `cmd`, writing into `overrides`.
/// `backendHelp` replaces --backend's help (compare: where the controller learns).
void addScenarioOverrides(CLI::App& cmd, ScenarioOverrides& overrides, unsigned which = kEveryOverride,
                          const std::string& backendHelp = "override world.backend");

/// A sweep's progress for SweepConfig::onRunDone: "NAME: k/n runs", live on a terminal (and
/// nothing into a log).
std::function<void(long, long)> sweepProgress(const std::string& name);

/// Check an output path before anything runs: it is not empty, and it is none of the command's
/// inputs (the same file by any name: a link, "./x", "../d/x"), which writing it would destroy.
/// Throws UsageError naming `option`.
void checkOutputPath(const std::filesystem::path& out, const std::vector<std::string>& inputs, const char* option = "--out");

/// A scenario gnplab ships (`name` relative to its scenarios/ folder), found from the executable
/// wherever the command is started: beside an installed executable (PREFIX/share/gnplab/), the
/// build tree's source folder, or ../scenarios from the executable. Throws UsageError naming
/// where it looked.
std::string shippedScenario(const std::string& name);

/// Say what became of a folder's pictures: a drawing failure is reported (the numbers are in
/// `out`) and gives exit status 1; pictures not built are said (unless `quiet`), status 0.
int picturesStatus(const FolderOutputs& outputs, const std::filesystem::path& out, bool quiet);

}  // namespace gnplab::cli
