#pragma once
/// Durable outputs: a file is written under a temporary name in its folder and renamed
/// over the target only once complete, so a reader never sees half a file and a failed
/// run never destroys what an earlier run wrote. Only a regular file is ever replaced.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gnplab {

/// An output path names something gnplab may not replace (exit status 2).
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Write `content` to `path` atomically; throws std::runtime_error naming the path on failure,
/// and OutputRefused when `path` exists and is not a regular file (a device, a folder, a FIFO).
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Crash tests only: `hook` is called with the temporary file of every atomic write once its
/// content is written and before it is renamed into place (gnplab's main sets one from
/// GNPLAB_CRASH_TEST; see tools/gnplab/main.cpp). nullptr removes it.
void setAtomicWriteHookForCrashTests(void (*hook)(const std::filesystem::path& temporary));

/// "." + name: the hidden name temporaries are built from.
std::string hiddenName(std::string_view name);

/// The suffix of a temporary name of this process: ".KIND-PID" (KIND tmp, staging or old).
std::string temporarySuffix(std::string_view kind);

/// Remove what killed gnplab processes left in `dir`: entries named PREFIX + KIND + "-PID"
/// (KIND tmp, staging or old) whose process no longer exists. Live processes' entries stay.
void removeStaleTemporaries(const std::filesystem::path& dir, std::string_view prefix);

}  // namespace gnplab
