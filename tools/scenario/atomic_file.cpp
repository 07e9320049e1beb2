#include "tools/scenario/atomic_file.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gnplab {

namespace {

constexpr std::string_view kTemporaryKinds[] = {".tmp-", ".staging-", ".old-"};

void (*g_crashTestHook)(const std::filesystem::path&) = nullptr;

/// The PID at the end of a temporary name, or 0 if the name is not one.
pid_t temporaryOwner(std::string_view name, std::string_view prefix) {
  if (!name.starts_with(prefix)) return 0;
  name.remove_prefix(prefix.size());
  for (std::string_view kind : kTemporaryKinds) {
    if (!name.starts_with(kind)) continue;
    name.remove_prefix(kind.size());
    pid_t pid = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), pid);
    return ec == std::errc{} && end == name.data() + name.size() && pid > 0 ? pid : 0;
  }
  return 0;
}

}  // namespace

std::string hiddenName(std::string_view name) {
  std::string out = ".";  // (built in steps: GCC 12 warns falsely on "." + std::string&&)
  out += name;
  return out;
}

std::string temporarySuffix(std::string_view kind) {
  std::string out = hiddenName(kind);
  out += '-';
  out += std::to_string(::getpid());
  return out;
}

void removeStaleTemporaries(const std::filesystem::path& dir, std::string_view prefix) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const pid_t pid = temporaryOwner(entry.path().filename().native(), prefix);
    // kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it exists).
    if (pid != 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove_all(entry.path(), ignored);
    }
  }
}

void setAtomicWriteHookForCrashTests(void (*hook)(const std::filesystem::path&)) { g_crashTestHook = hook; }

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw OutputRefused(path.string() + ": error: exists and is not a regular file (" +
                             (S_ISDIR(st.st_mode) ? "a folder" : S_ISLNK(st.st_mode) ? "a symbolic link" : "a device, FIFO or socket") +
                             "); gnplab replaces only regular files");
  }
  const std::string prefix = hiddenName(path.filename().native());
  removeStaleTemporaries(dir, prefix);
  const std::filesystem::path tmp = dir / (prefix + temporarySuffix("tmp"));
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(path.string() + ": cannot " + what + ": " + reason);
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail("create a temporary file");
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  if (g_crashTestHook != nullptr && std::fflush(f) == 0) g_crashTestHook(tmp);
  const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  if (std::fclose(f) != 0 || !written || !flushed) fail("write");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename the temporary file into place");
}

}  // namespace gnplab
