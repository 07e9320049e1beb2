// Golden results: a fixed scenario's trace on each backend and a short seeded evolution's best
// fitness on 1 and 2 threads are pinned. A change that moves them is a deliberate act: if this
// test fails after a change meant to alter results, check the new behaviour (traces, pictures),
// then copy the values the failure prints into the constants below, and say so in the commit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "tools/experiment/evolution_run.hpp"
#include "tests/support/cli_support.hpp"

namespace gnplab {
namespace {

const std::string kFixtures = GNPLAB_SOURCE_DIR "/tests/golden/";  // copies: users may edit the shipped scenarios

/// FNV-1a, 64 bits: a fingerprint of the trace's exact CSV text (numbers round-trip).
std::uint64_t fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// glibc chooses its sin, cos and atan2 code at run time, an FMA variant where the CPU has
/// FMA; they may differ in the last bit. The values are pinned for x86-64 with FMA and AVX2 (every x86
/// CPU since 2013); elsewhere the test says so and skips.
bool pinnedPlatform() {
#if defined(__x86_64__)
  return __builtin_cpu_supports("fma") && __builtin_cpu_supports("avx2");  // glibc's condition for its FMA code
#else
  return false;
#endif
}

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016llxull", static_cast<unsigned long long>(v));
  return buf;
}

TEST(Golden, TheChaseBaselineTraceOnEachBackend) {
  if (!pinnedPlatform()) GTEST_SKIP() << "golden values are pinned for x86-64 with FMA and AVX2";
  const struct {
    Backend backend;
    std::uint64_t expected;
  } cases[] = {{Backend::Kinematic, 0xbcd6073baf062950ull}, {Backend::Box2D, 0x96dc4660bbacde6bull}};
  for (const auto& c : cases) {
    const Scenario s = loadScenario(kFixtures + "chase_baseline.yaml", {.backend = c.backend});
    const std::uint64_t got = fingerprint(traceToCsv(runScenario(s).episodes.front().trace));
    EXPECT_EQ(got, c.expected) << backendName(c.backend) << ": the trace changed; if deliberate, pin " << hex(got);
  }
}

TEST(Golden, AShortSeededEvolutionsBestFitnessOnOneAndTwoThreads) {
  if (!pinnedPlatform()) GTEST_SKIP() << "golden values are pinned for x86-64 with FMA and AVX2";
  const double expected = 605.15362414041419;
  for (const int threads : {1, 2}) {
    const Scenario s = loadScenario(kFixtures + "ch5_short_evolution.yaml", {.threads = threads});
    const EvolutionResult r = runEvolution(s, RunRecording{.keepTraces = false, .traceFolder = {}}, {});
    char got[40];
    std::snprintf(got, sizeof got, "%.17g", r.generations.back().best);
    EXPECT_EQ(r.generations.back().best, expected) << threads << " thread(s): the best fitness changed; if deliberate, pin " << got;
  }
}

}  // namespace
}  // namespace gnplab
