#pragma once
// What the libFuzzer targets share. Each target hands the input to one of gnplab's readers of
// user files and accepts only the errors a reader may give: std::runtime_error and what derives
// from it (ConfigError: file, line, column; a file that cannot be read). Anything else escaping
// — a std::logic_error, std::bad_alloc, an unknown exception — is a bug and aborts, as do
// the sanitizers' findings (the targets are built with AddressSanitizer and UBSan).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gnplab::fuzz {

/// The readers read files: the input goes to one of this process's own (in /dev/shm when there).
inline const std::string& writeInput(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = (std::filesystem::exists("/dev/shm") ? std::string("/dev/shm") : std::filesystem::temp_directory_path().string()) +
                                  "/gnplab_fuzz_" + std::to_string(::getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
  return path;
}

/// Call `read`; a std::runtime_error is an accepted answer, anything else a finding.
template <class Read>
void acceptReaderErrors(Read&& read) {
  try {
    read();
  } catch (const std::runtime_error&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gnplab fuzz: a reader let escape: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "gnplab fuzz: a reader let escape an unknown exception\n");
    std::abort();
  }
}

}  // namespace gnplab::fuzz
