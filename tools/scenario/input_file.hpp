#pragma once
/// Reading what a user hands us: only regular files (a directory, device or FIFO is named as
/// such instead of hanging or reading forever), and text inputs only up to a size limit.
#include <cstdint>
#include <string>

#include "sim/trace.hpp"

namespace gnplab {

/// The largest scenario, Q-table or individual file gnplab reads (64 MiB).
inline constexpr std::uintmax_t kMaxTextInputBytes = 64u << 20;

/// Throws std::runtime_error "PATH: error: is a directory" (or: does not exist, is not a regular
/// file, cannot be read) unless `path` is a readable regular file of at most `maxBytes`.
void checkInputFile(const std::string& path, std::uintmax_t maxBytes);

/// The whole content of a regular file of at most `maxBytes`; throws as checkInputFile does.
std::string readInputFile(const std::string& path, std::uintmax_t maxBytes = kMaxTextInputBytes);
/// A trace CSV file (any size: a trace grows with its episode); throws ConfigError located at
/// the file, line and column (or the file, when it cannot be read).
Trace readTraceFile(const std::string& path);

}  // namespace gnplab
