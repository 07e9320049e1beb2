#pragma once
// Running the gnplab executable from tests: exit status and output, and a fixture with a
// fresh temporary folder per test.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <chrono>
#include <vector>

#include "render/image.hpp"
#if GNPLAB_WITH_RENDER
#include "render/png.hpp"
#endif

namespace gnplab::test {

namespace fs = std::filesystem;

struct Result {
  int status = -1;      ///< exit status; -1 if killed by a signal (a crash) or by the time limit
  std::string output;   ///< stdout and stderr
};

/// Run `gnplab ARGS` through the shell, killed after `timeoutS` seconds (a hang fails).
inline Result runGnplab(const std::string& args, int timeoutS = 120) {
  const std::string cmd = "timeout -s KILL " + std::to_string(timeoutS) + " " + std::string(GNPLAB_EXE) + " " + args + " 2>&1";
  Result r;
  std::FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) && WEXITSTATUS(raw) < 124 ? WEXITSTATUS(raw) : -1;
  return r;
}

/// Start `gnplab ARGS...` in the background, its stdout and stderr into `log`, with the
/// environment variable `env` ("NAME=value") set when given; returns its PID.
inline pid_t spawnGnplab(const std::vector<std::string>& args, const fs::path& log, const std::string& env = "") {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::FILE* out = std::freopen(log.c_str(), "w", stdout);
  if (out == nullptr || ::dup2(::fileno(stdout), 2) < 0) ::_exit(127);
  if (!env.empty()) ::putenv(const_cast<char*>(env.c_str()));
  std::vector<char*> argv{const_cast<char*>(GNPLAB_EXE)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(GNPLAB_EXE, argv.data());
  ::_exit(127);
}

/// Wait for a spawned gnplab: its exit status, or -signal if a signal ended it.
inline int waitGnplab(pid_t pid) {
  int raw = 0;
  if (::waitpid(pid, &raw, 0) != pid) return -1000;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? -WTERMSIG(raw) : -1000;
}



#if GNPLAB_WITH_RENDER
inline Image readPng(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodePng(bytes);
}
#define GNPLAB_REQUIRE_PICTURES() (void)0
inline constexpr bool kWithPictures = true;
#else
inline constexpr bool kWithPictures = false;
inline Image readPng(const fs::path&) { return {}; }  // not reached: a test that reads pictures skips
/// A test of pictures skips in a gnplab built without them.
#define GNPLAB_REQUIRE_PICTURES() GTEST_SKIP() << "gnplab is built without pictures (GNPLAB_WITH_RENDER=OFF)"
#endif

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An uninterrupted reference run that the tests of a suite compare their runs with, made once
/// for all the test processes of a build (ctest runs each test in a process of its own) and kept
/// in BUILD/test-references/: the scenario text is written to NAME-KEY.yaml and run into NAME-KEY/,
/// KEY a digest of the text, the arguments and the gnplab executable's size and time (a rebuilt
/// gnplab makes new references). Two processes that start it at once both run it; gnplab's own
/// output folder makes that safe.
struct ReferenceRun {
  fs::path scenario, out;
  Result result;  ///< status 0 and no output when an earlier process made it
};
inline ReferenceRun sharedReferenceRun(const std::string& name, const std::string& scenarioText, const std::string& args) {
  std::uint64_t key = 1469598103934665603ull;  // FNV-1a
  std::error_code ec;
  const fs::path exe(GNPLAB_EXE);
  const std::string identity = scenarioText + '\n' + args + '\n' + std::to_string(fs::file_size(exe, ec)) + ' ' +
                               std::to_string(fs::last_write_time(exe, ec).time_since_epoch().count());
  for (const unsigned char c : identity) key = (key ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(key));
  const fs::path folder = exe.parent_path() / "test-references";
  fs::create_directories(folder);
  ReferenceRun run{folder / (name + "-" + hex + ".yaml"), folder / (name + "-" + hex), Result{0, ""}};
  if (fs::exists(run.out / "summary.json")) return run;
  const fs::path temporary = folder / ("." + name + "-" + hex + ".yaml." + std::to_string(::getpid()));
  std::ofstream(temporary, std::ios::binary) << scenarioText;
  fs::rename(temporary, run.scenario);  // the same text whoever writes it
  run.result = runGnplab("run " + run.scenario.string() + " --out " + run.out.string() + " " + args + " --quiet");
  return run;
}

/// Whether this gnplab writes an output file of that name: without pictures, no PNG and none of the
/// plot data written beside one (fitness.csv, windows_*.csv).
inline bool writesFile(const std::string& name) {
  const bool drawn = name.ends_with(".png") || name == "fitness.csv" || name.rfind("windows_", 0) == 0;
  return kWithPictures || !drawn;
}

/// A fresh temporary folder for each test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("gnplab_cli_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  fs::path dir;
};

/// Wait until the run has written a checkpoint of at least `done` generations (or, with
/// `key` training_episodes_done, training episodes).
inline bool waitForCheckpoint(const fs::path& path, int done, const std::string& key = "generations_done") {
  for (int i = 0; i < 60000; ++i) {
    if (fs::exists(path)) {
      const std::string text = readFile(path);
      const std::size_t at = text.find(key + ": ");
      if (at != std::string::npos && std::atoi(text.c_str() + at + key.size() + 2) >= done) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace gnplab::test
