#pragma once
/// What `gnplab compare-methods` leaves in its folder: methods.md/.csv and one chart per metric.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/experiment/methods.hpp"
#include "tools/experiment/report/sweep_report.hpp"

namespace gnplab {

/// sweep.csv and sweep.json (writeSweepOutputs), methods.md and methods.csv into outDir; returns the files.
std::vector<std::filesystem::path> writeMethodsOutputs(const MethodsFile& methods, const SweepResult& result,
                                                       const std::filesystem::path& outDir);
/// methods.md and methods.csv: per method and backend the training cost (wall time on one
/// thread, world steps) and every test metric's mean and sample sd over the seeds.
GroupTable methodsTable(const MethodsFile& methods, const SweepResult& result);

/// The metrics the charts show.
inline constexpr std::array<std::string_view, 5> kMethodChartMetrics{
    "mean_abs_ball_angle_deg", "desired_speed_fraction", "wall_close_steps", "wall_collisions", "steps_to_reach_ball"};

/// methods_METRIC.png (a dot per method and backend, bars of ± one sd) and methods.png, a sheet
/// of them all. Throws RenderError.
std::vector<std::filesystem::path> writeMethodsPictures(const MethodsFile& methods, const SweepResult& result,
                                                        const std::filesystem::path& outDir);

}  // namespace gnplab
