#include "tools/scenario/input_file.hpp"
#include "tools/scenario/config_node.hpp"

#include <algorithm>
#include <fstream>
#include <limits>

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace gnplab {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error(path + ": error: " + problem);
}

std::string sizeText(std::uintmax_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

void checkStat(const std::string& path, const struct stat& st, std::uintmax_t maxBytes) {
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, expected a file");
  if (!S_ISREG(st.st_mode)) fail(path, "is not a regular file (a device, FIFO or socket); give a file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    fail(path, "is " + sizeText(static_cast<std::uintmax_t>(st.st_size)) + ", more than the limit of " + sizeText(maxBytes));
  }
}

}  // namespace

std::uint64_t contentDigest(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64: offset basis and prime
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string digestText(std::uint64_t digest) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest));
  return text;
}

void checkInputFile(const std::string& path, std::uintmax_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, std::string("cannot open file: ") + std::strerror(errno));
  checkStat(path, st, maxBytes);
}

std::string readInputFile(const std::string& path, std::uintmax_t maxBytes) {
  // Open first, then check what was opened (not the path again): a file swapped in between
  // cannot slip past the checks. O_NONBLOCK-free fopen of a FIFO would block, so stat first too.
  checkInputFile(path, maxBytes);
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) fail(path, std::string("cannot open file: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(::fileno(f.get()), &st) != 0) fail(path, std::string("cannot read file: ") + std::strerror(errno));
  checkStat(path, st, maxBytes);
  std::string text;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) {
    text.append(buffer, n);
    if (text.size() > maxBytes) fail(path, "grew past the limit of " + sizeText(maxBytes) + " while being read");
  }
  if (std::ferror(f.get())) fail(path, std::string("cannot read file: ") + std::strerror(errno));
  return text;
}

Trace readTracePicture(const std::string& path, long from, long to, long maxRows) {
  try {
    checkInputFile(path, std::numeric_limits<std::uintmax_t>::max());
    const auto inRange = [&](const TraceRow& r) { return r.step >= from && r.step <= to; };
    long count = 0;
    {
      std::ifstream in(path);
      if (!in) throw std::runtime_error(path + ": error: cannot open file");
      forEachTraceCsvRow(in, path, [&](const TraceRow& r) { count += inRange(r) ? 1 : 0; });
    }
    Trace trace;
    trace.stride = std::max(1L, (std::max(count - 1, 0L) + maxRows) / maxRows);  // as TraceRecorder for count − 1 steps
    trace.rows.reserve(static_cast<std::size_t>(count / trace.stride + 2));
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": error: cannot open file");
    long index = 0;
    forEachTraceCsvRow(in, path, [&](const TraceRow& r) {
      if (!inRange(r)) return;
      if (index % trace.stride == 0 || index == count - 1) trace.rows.push_back(r);
      ++index;
    });
    return trace;
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
}

Trace readTraceFile(const std::string& path) {
  try {
    checkInputFile(path, std::numeric_limits<std::uintmax_t>::max());
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": error: cannot open file");
    return parseTraceCsv(in, path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());  // already located: path:line: error: ...
  }
}

}  // namespace gnplab
