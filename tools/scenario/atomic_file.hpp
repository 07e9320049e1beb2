#pragma once
/// Durable outputs: a file is written under a temporary name in its folder and renamed
/// over the target only once complete, so a reader never sees half a file and a failed
/// run never destroys what an earlier run wrote.
#include <filesystem>
#include <string_view>

namespace gnplab {

/// Write `content` to `path` atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace gnplab
