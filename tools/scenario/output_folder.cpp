#include "tools/scenario/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <stdio.h>  // renameat2 (glibc 2.28+)

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab {

namespace fs = std::filesystem;

namespace {

/// Throws unless the target may be replaced by a gnplab output folder.
void checkReplaceable(const fs::path& target) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) {
    throw OutputRefused(target.string() + ": error: exists and is not a folder; give a new or empty folder as --out");
  }
  // Folders written before the marker existed are known by the file every run or sweep writes.
  for (const char* mark : {OutputFolder::kMarker, "scenario.resolved.yaml", "sweep.json"}) {
    if (fs::exists(target / mark)) return;
  }
  if (fs::is_empty(target, ec)) return;
  throw OutputRefused(target.string() +
                            ": error: the folder holds files gnplab did not write; give a new or empty folder as --out "
                            "(gnplab replaces its output folder as a whole)");
}

[[noreturn]] void fail(const fs::path& target, const std::string& what) {
  throw std::runtime_error(target.string() + ": cannot " + what + ": " + std::strerror(errno));
}

}  // namespace

namespace {

fs::path absoluteTarget(const fs::path& target) {
  if (target.empty()) throw OutputRefused("error: the output folder's path is empty: name the folder to write");
  return fs::absolute(target).lexically_normal();
}

}  // namespace

FolderLock::FolderLock(const fs::path& target, const std::function<void(long)>& onWait) {
  fs::path t = absoluteTarget(target);
  if (!t.has_filename()) t = t.parent_path();
  std::error_code ec;
  fs::create_directories(t.parent_path(), ec);
  if (ec) throw std::runtime_error(t.parent_path().string() + ": cannot create the folder: " + ec.message());
  m_path = t.parent_path() / (hiddenName(t.filename().native()) + ".lock");
  bool told = false;
  for (;;) {
    const int fd = ::open(m_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) fail(m_path, "open the lock file");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK) {
        ::close(fd);
        fail(m_path, "lock");
      }
      if (!told && onWait) {
        char text[32] = {};
        const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
        try {
          onWait(n > 0 ? std::atol(text) : 0);
        } catch (...) {
          ::close(fd);
          throw;
        }
      }
      told = true;
      if (::flock(fd, LOCK_EX) != 0) {
        ::close(fd);
        fail(m_path, "lock");
      }
    }
    // Held; but the holder before may have removed the file after we opened it: then this lock
    // is of a file no one else can find, and another process may hold the one at m_path.
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(m_path.c_str(), &named) == 0 && held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      m_fd = fd;
      break;
    }
    ::close(fd);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(m_fd, 0) != 0 || ::pwrite(m_fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The PID only names the holder in a waiter's message: the lock holds without it.
  }
}

FolderLock::~FolderLock() {
  ::unlink(m_path.c_str());  // while still held: a waiter handed this lock sees the file gone and tries again
  ::close(m_fd);
}

OutputFolder::OutputFolder(const fs::path& target) : m_target(absoluteTarget(target)) {
  if (!m_target.has_filename()) m_target = m_target.parent_path();  // "out/" names the folder "out"
  if (m_target == m_target.root_path()) throw OutputRefused(target.string() + ": error: cannot replace the root folder");
  checkReplaceable(m_target);
  const fs::path parent = m_target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create the folder: " + ec.message());
  const std::string prefix = hiddenName(m_target.filename().native());
  removeStaleTemporaries(parent, prefix);
  m_staging = parent / (prefix + temporarySuffix("staging"));
  fs::remove_all(m_staging, ec);
  if (!fs::create_directory(m_staging, ec)) {
    throw std::runtime_error(m_staging.string() + ": cannot create the staging folder: " + ec.message());
  }
  std::ofstream(m_staging / kMarker) << "gnplab " << kGnplabVersion << " output folder; gnplab replaces it as a whole\n";
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  if (!m_committed) fs::remove_all(m_staging, ignored);
}

void OutputFolder::moveWithoutExchange() {
  const fs::path old = m_target.parent_path() / (hiddenName(m_target.filename().native()) + temporarySuffix("old"));
  const bool hadTarget = std::rename(m_target.c_str(), old.c_str()) == 0;
  if (!hadTarget && errno != ENOENT) fail(m_target, "move the earlier outputs aside");
  if (std::rename(m_staging.c_str(), m_target.c_str()) != 0) {
    if (hadTarget) std::rename(old.c_str(), m_target.c_str());
    fail(m_target, "move the outputs into place");
  }
  std::error_code ignored;
  fs::remove_all(old, ignored);
}

std::vector<fs::path> OutputFolder::commit(const std::vector<fs::path>& written) {
  checkReplaceable(m_target);  // again: the target may have changed while we ran
  // Try a plain rename (no target yet) and an exchange (a target exists) until one succeeds:
  // another run may create or swap the target between the two.
  for (int attempt = 0;; ++attempt) {
    if (::renameat2(AT_FDCWD, m_staging.c_str(), AT_FDCWD, m_target.c_str(), RENAME_NOREPLACE) == 0) break;
    if (errno == EINVAL || errno == ENOSYS) {  // a file system without renameat2: two renames
      moveWithoutExchange();
      break;
    }
    if (errno != EEXIST || attempt == 10) fail(m_target, "move the outputs into place");
    if (::renameat2(AT_FDCWD, m_staging.c_str(), AT_FDCWD, m_target.c_str(), RENAME_EXCHANGE) == 0) {
      std::error_code ignored;
      fs::remove_all(m_staging, ignored);  // it holds the earlier outputs now
      break;
    }
    if (errno != ENOENT) fail(m_target, "swap the outputs into place");
  }
  m_committed = true;
  std::vector<fs::path> out;
  out.reserve(written.size());
  for (const fs::path& p : written) out.push_back(m_target / p.lexically_relative(m_staging));
  return out;
}

}  // namespace gnplab
