#pragma once
/// `gnplab compare-methods`: the methods of a methods file swept over seeds (and backends) on
/// one held-out suite, as one table and one chart per metric.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/experiment/sweep.hpp"
#include "tools/scenario/methods_file.hpp"

namespace gnplab {

/// The sweep of the methods' scenarios (read and checked: ConfigError), measured on the suite
/// `testsFrom` or, without it, the file's.
SweepConfig methodsSweep(const MethodsFile& methods, SweepConfig base, const std::optional<std::string>& testsFrom = std::nullopt);

}  // namespace gnplab
