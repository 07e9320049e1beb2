/// gnplab: the command line (CLI11). Every command lives in its own cmd_*.cpp.
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string_view>

#include "distributed/cluster.hpp"
#include "distributed/farm.hpp"
#include "render/render_error.hpp"
#include "tools/gnplab/commands.hpp"
#include "tools/experiment/report/run_report.hpp"
#include "tools/experiment/services.hpp"
#include "tools/gnplab/stop_signals.hpp"
#include "tools/scenario/config_node.hpp"
#include "tools/scenario/atomic_file.hpp"
#include "tools/scenario/version.hpp"

namespace gnplab::cli {

int picturesStatus(const FolderOutputs& outputs, const std::filesystem::path& out, bool quiet) {
  if (outputs.picturesNotBuilt && !quiet) {
    std::cerr << "gnplab: no pictures: " << PicturesNotBuilt().what() << "; the numeric outputs were written to " << out.string() << '\n';
  }
  if (outputs.pictureError.empty()) return kExitOk;
  std::cerr << "gnplab: error: cannot draw the pictures: " << outputs.pictureError << "\n"
            << "gnplab: the numeric outputs were written to " << out.string() << '\n';
  return kExitFailure;
}

void checkOutputPath(const std::filesystem::path& out, const std::vector<std::string>& inputs, const char* option) {
  namespace fs = std::filesystem;
  if (out.empty()) throw UsageError(std::string(option) + " is empty: name the file or folder to write");
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(out, ec);
  for (const std::string& input : inputs) {
    std::error_code ignored;
    const bool same = fs::equivalent(out, input, ignored) || (!ec && target == fs::weakly_canonical(input, ignored));
    if (same) {
      throw UsageError(std::string(option) + " " + out.string() + " is one of the command's inputs (" + input +
                       "): writing it would destroy it; give another path");
    }
  }
}

void addScenarioOverrides(CLI::App& cmd, ScenarioOverrides& overrides, unsigned which, const std::string& backendHelp) {
  if (which & kSeedOption) {
    cmd.add_option_function<std::uint64_t>("--seed", [&overrides](std::uint64_t seed) { overrides.seed = seed; }, "override run.seed")
        ->type_name("UINT")
        ->check(CLI::Range(std::uint64_t{0}, kMaxSeed));  // before the conversion: "-1" would wrap
  }
  if (which & kBackendOption) {
    cmd.add_option_function<std::string>("--backend", [&overrides](const std::string& b) { overrides.backend = parseBackend(b); }, backendHelp)
        ->check(CLI::IsMember({"kinematic", "box2d"}));
  }
  if (which & kStepsOption) {
    cmd.add_option_function<long>("--steps", [&overrides](long steps) { overrides.steps = steps; },
                                  "override run.steps and every environment's steps")
        ->check(CLI::Range(1L, kMaxSteps));
  }
  if (which & kFormatOption) {
    cmd.add_option_function<std::string>(
           "--format", [&overrides](const std::string& f) { overrides.format = parseEnum(kPictureFormatNames, f); },
           "override render.format: write every picture as png, svg (vector, for papers) or both (default: the scenario's, both)")
        ->check(CLI::IsMember({"png", "svg", "both"}));
  }
  if (which & kThreadsOption) {
    cmd.add_option_function<int>("--threads", [&overrides](int threads) { overrides.threads = threads; },
                                 "override evolution.threads (results do not depend on it)")
        ->check(CLI::Range(1, 256));
  }
}

std::function<void(long, long)> sweepProgress(const std::string& name) {
  if (!::isatty(2)) return {};
  return [name](long finished, long total) {
    std::fprintf(stderr, "\r%s: %ld/%ld runs%s", name.c_str(), finished, total, finished == total ? "\n" : "");
  };
}

std::string shippedScenario(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> folders;
  if (!ec) {
    folders.push_back(exe.parent_path().parent_path() / "share" / "gnplab" / "scenarios");
    folders.push_back(exe.parent_path().parent_path() / "scenarios");
  }
  folders.emplace_back(GNPLAB_SCENARIOS_DIR);  // the source tree this executable was built from
  std::string looked;
  for (const fs::path& folder : folders) {
    const fs::path candidate = folder / name;
    if (fs::is_regular_file(candidate, ec)) return candidate.lexically_normal().string();
    looked += (looked.empty() ? "" : ", ") + folder.lexically_normal().string();
  }
  throw UsageError("cannot find the shipped scenario " + name + " (looked in " + looked + "); name one with --scenario");
}

namespace {

/// GNPLAB_CRASH_TEST=checkpoint-write:N kills the process with SIGKILL in the middle of its
/// N-th checkpoint write (the temporary file cut to half its length, not yet renamed): the
/// crash tests and tools/soak.sh check that such a run resumes to the uninterrupted result.
/// GNPLAB_CRASH_TEST=worker-packet:N makes a worker rank of an MPI job fail its N-th packet of
/// jobs (tests/mpi: the error must reach rank 0 with its job and end the run).
long g_crashAtCheckpoint = 0;
long g_failWorkerPacket = 0;

void crashInCheckpointWrite(const std::filesystem::path& temporary) {
  if (temporary.filename().string().find(".checkpoint.yaml.") == std::string::npos || --g_crashAtCheckpoint != 0) return;
  std::error_code ignored;
  std::filesystem::resize_file(temporary, std::filesystem::file_size(temporary, ignored) / 2, ignored);
  ::kill(::getpid(), SIGKILL);
}

void armCrashTest() {
  const char* spec = std::getenv("GNPLAB_CRASH_TEST");
  if (spec == nullptr) return;
  const std::string_view s(spec);
  for (auto [kind, count] : {std::pair<std::string_view, long*>{"checkpoint-write:", &g_crashAtCheckpoint}, {"worker-packet:", &g_failWorkerPacket}}) {
    if (s.rfind(kind, 0) == 0 && (*count = std::atol(spec + kind.size())) > 0) {
      if (count == &g_crashAtCheckpoint) gnplab::setAtomicWriteHookForCrashTests(&crashInCheckpointWrite);
      return;
    }
  }
  std::cerr << "gnplab: error: GNPLAB_CRASH_TEST: expected checkpoint-write:N or worker-packet:N, got '" << s << "'\n";
  std::exit(kExitUsage);
}

/// A service whose g_failWorkerPacket-th packet fails (GNPLAB_CRASH_TEST=worker-packet:N).
class FailingService : public gnplab::distributed::Service {
 public:
  explicit FailingService(std::unique_ptr<gnplab::distributed::Service> inner) : m_inner(std::move(inner)) {}
  void run(std::size_t first, std::size_t count, gnplab::distributed::ByteReader& jobs, gnplab::distributed::ByteWriter& results) override {
    if (--g_failWorkerPacket == 0) throw std::runtime_error("crash test: this worker's packet fails");
    m_inner->run(first, count, jobs, results);
  }

 private:
  std::unique_ptr<gnplab::distributed::Service> m_inner;
};

/// What a worker rank serves.
gnplab::distributed::ServiceTable workerServices() {
  gnplab::distributed::ServiceTable services = gnplab::experimentServices();
  if (g_failWorkerPacket > 0) {
    for (auto& [name, make] : services) {
      make = [make = make](gnplab::distributed::ByteReader& setup) { return std::make_unique<FailingService>(make(setup)); };
    }
  }
  return services;
}

}  // namespace

}  // namespace gnplab::cli

namespace {

/// How long rank 0 waits for a worker holding jobs to say anything (GNPLAB_MPI_TIMEOUT, seconds;
/// only rank 0 reads it).
gnplab::distributed::FarmOptions farmOptions() {
  gnplab::distributed::FarmOptions options;
  if (const char* t = std::getenv("GNPLAB_MPI_TIMEOUT")) {
    char* end = nullptr;
    const double s = std::strtod(t, &end);
    // At least twice a computing worker's heartbeat (FarmOptions::heartbeatS): a shorter wait
    // would take a worker that is only busy for a silent one.
    if (end == t || *end != '\0' || !(s >= 2 * options.heartbeatS)) {
      std::cerr << "gnplab: error: GNPLAB_MPI_TIMEOUT: expected seconds >= " << 2 * options.heartbeatS << ", got '" << t << "'\n";
      std::exit(gnplab::cli::kExitUsage);
    }
    options.silenceTimeoutS = s;
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gnplab::cli;
  namespace distributed = gnplab::distributed;
  // Under mpirun every rank starts here: rank 0 runs the command, the others serve its jobs.
  // What may end the process with a usage error is read before MPI starts.
  armCrashTest();
  const distributed::FarmOptions options = farmOptions();
  std::optional<distributed::Cluster> cluster;
  try {
    cluster.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "gnplab: error: " << e.what() << '\n';
    return kExitFailure;
  }
  if (!cluster->isRoot()) {
    // mpirun passes Ctrl-C on as SIGTERM to every rank: rank 0 stops the run (the generation
    // under way, then a checkpoint) and needs its workers until it says stop.
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    try {
      return distributed::serve(*cluster, workerServices(), options);
    } catch (const std::exception& e) {
      std::cerr << "gnplab: rank " << cluster->rank() << ": error: " << e.what() << '\n';
      cluster->abandon();
      return kExitFailure;
    }
  }
  std::optional<distributed::Farm> farm;
  if (cluster->size() > 1) farm.emplace(*cluster, options);
  const distributed::FarmScope scope(farm ? &*farm : nullptr);
  CLI::App app{"gnplab - Genetic Network Programming with Fuzzy-RL nodes for FIRA robot soccer", "gnplab"};
  app.set_version_flag("--version", "gnplab " + std::string(gnplab::kGnplabVersion));
  app.require_subcommand(1);
  app.footer(
      "exit status: 0 success, 1 the run failed, 2 bad command line or invalid input.\n"
      "The scenario format and every key's default are documented in docs/scenarios.md.");
  int status = kExitOk;
  addRunCommand(app, status);
  addValidateCommand(app, status);
  addRenderCommand(app, status);
  addReplayCommand(app, status);
  addSweepCommand(app, status);
  addCompareCommand(app, status);
  addCalibrateCommand(app, status);
  addCompareMethodsCommand(app, status);
  addBenchCommand(app, status);
  addExportFllCommand(app, status);
  try {
    app.parse(argc, argv);
    return status;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the error
    return code == 0 ? kExitOk : kExitUsage;
  } catch (const gnplab::RunStopped& e) {
    // A command stopped by SIGINT or SIGTERM (gnplab run reports its own): its staging folder is
    // gone with it, and the output folder is as it was.
    std::cerr << "gnplab: interrupted by " << StopSignals::signalName(StopSignals::signal()) << " " << e.what()
              << ": nothing was written (the output folder is as it was)\n";
    return 128 + StopSignals::signal();
  } catch (const UsageError& e) {
    std::cerr << "gnplab: error: " << e.what() << '\n';
    return kExitUsage;
  } catch (const gnplab::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return kExitUsage;
  } catch (const gnplab::OutputRefused& e) {
    std::cerr << e.what() << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "gnplab: error: " << e.what() << '\n';
    return kExitFailure;
  }
}
