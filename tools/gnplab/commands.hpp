#pragma once
/// The gnplab commands: one file each (cmd_*.cpp). Each adds its subcommand to the CLI11 app
/// and, when it is chosen, sets the exit status through `status`.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <stdexcept>
#include <vector>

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
void addSweepCommand(CLI::App& app, int& status);
void addCompareCommand(CLI::App& app, int& status);
void addCalibrateCommand(CLI::App& app, int& status);
void addCompareMethodsCommand(CLI::App& app, int& status);
void addBenchCommand(CLI::App& app, int& status);
void addExportFllCommand(CLI::App& app, int& status);

/// Check an output path before anything runs: it is not empty, and it is none of the command's
/// inputs (the same file by any name: a link, "./x", "../d/x"), which writing it would destroy.
/// Throws UsageError naming `option`.
void checkOutputPath(const std::filesystem::path& out, const std::vector<std::string>& inputs, const char* option = "--out");

/// A scenario gnplab ships (`name` relative to its scenarios/ folder), found from the executable
/// wherever the command is started: beside an installed executable (PREFIX/share/gnplab/), the
/// build tree's source folder, or ../scenarios from the executable. Throws UsageError naming
/// where it looked.
std::string shippedScenario(const std::string& name);

/// Draw pictures after the numbers are written: a drawing failure is reported, keeps the
/// numbers and gives exit status 1.
int drawPicturesAfterNumbers(const std::function<std::vector<std::filesystem::path>()>& draw,
                             const std::filesystem::path& out, std::vector<std::filesystem::path>& written);

}  // namespace gnplab::cli
