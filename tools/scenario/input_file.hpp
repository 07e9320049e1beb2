#pragma once
/// Reading what a user hands us: only regular files (a directory, device or FIFO is named as
/// such instead of hanging or reading forever), and text inputs only up to a size limit.
#include <cstdint>
#include <string>
#include <string_view>

#include "sim/trace.hpp"

namespace gnplab {

/// A file a run read besides its scenario (a trained Q-table, an individual): a resumed run
/// refuses one whose content has changed since the run started.
struct InputFile {
  std::string path;         ///< absolute
  std::uintmax_t bytes = 0;
  std::uint64_t digest = 0; ///< contentDigest of its bytes
  bool operator==(const InputFile&) const = default;
};

/// A 64-bit digest of a file's bytes (FNV-1a). It detects a file that changed, as a size and
/// time stamp cannot (a table retrained to the same size within a second); it is no defence
/// against forgery, which nothing here needs, so a cryptographic hash is not worth a dependency.
std::uint64_t contentDigest(std::string_view bytes);
/// The digest as 16 hexadecimal digits.
std::string digestText(std::uint64_t digest);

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
/// A trace file's steps from `from` to `to` for a picture, in bounded memory whatever its length:
/// every k-th of them and the last, at most about `maxRows` (k as a run draws an episode of as
/// many steps; Trace::stride says k). The file is read twice: to count, then to keep.
Trace readTracePicture(const std::string& path, long from, long to, long maxRows);

}  // namespace gnplab
