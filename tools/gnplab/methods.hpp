#pragma once
/// `gnplab compare-methods`: the methods of a methods file swept over seeds (and backends) on
/// one held-out suite, as one table and one chart per metric.
#include <filesystem>
#include <string>
#include <vector>

#include "tools/gnplab/sweep.hpp"
#include "tools/scenario/methods_file.hpp"

namespace gnplab {

/// The sweep of the methods' scenarios, measured on the file's suite.
SweepConfig methodsSweep(const MethodsFile& methods, SweepConfig base);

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
