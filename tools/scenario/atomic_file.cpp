#include "tools/scenario/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gnplab {

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  std::string tmpName = ".";  // (built in steps: GCC 12 warns falsely on "." + std::string&&)
  tmpName += path.filename().string();
  tmpName += ".tmp-";
  tmpName += std::to_string(::getpid());
  const std::filesystem::path tmp = path.parent_path() / tmpName;
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path.string() + ": cannot " + what + ": " + reason);
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail("create a temporary file");
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  if (std::fclose(f) != 0 || !written || !flushed) fail("write");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename the temporary file into place");
}

}  // namespace gnplab
