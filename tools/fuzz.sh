#!/usr/bin/env bash
# Fuzz gnplab's readers of user files with libFuzzer (clang 14, AddressSanitizer + UBSan):
# the scenario loader, the Q-table, GNP individual and checkpoint readers, the trace CSV reader.
#
#   tools/fuzz.sh [SECONDS]     fuzz each target for SECONDS (default 20), after replaying
#                               every committed case; exit 1 on any finding
#   tools/fuzz.sh --replay      only replay the committed cases (regression run)
#
# Seeds: tests/corpus/fuzz/TARGET/ (committed, grown by hand with what a run found worth
# keeping), tests/corpus/malformed/, and the shipped scenarios/ and scenarios/trained/ tables. New corpus entries go to build-sanitize/corpus/TARGET/;
# a crash is written to build-sanitize/findings/ — commit it to tests/corpus/fuzz/TARGET/ with the
# fix, so that every later run replays it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

SECONDS_EACH=20
REPLAY_ONLY=0
case "${1:-}" in
  --replay) REPLAY_ONLY=1 ;;
  "") ;;
  *) SECONDS_EACH="$1" ;;
esac

source tools/clang_toolchain.sh  # installs clang-14, libclang-rt-14-dev, libomp-14-dev; sets CLANG_CMAKE_ARGS

# The build tools/check_sanitizers.sh asan tests with: ASan + UBSan, libFuzzer's coverage.
BUILD=build-sanitize
cmake -S . -B "$BUILD" "${CLANG_CMAKE_ARGS[@]}" -DGNPLAB_SANITIZE=ON -DGNPLAB_FUZZ=ON -DGNPLAB_BUILD_BENCHMARKS=OFF -DGNPLAB_WITH_PYTHON=OFF -DGNPLAB_WITH_MPI=OFF >/dev/null
TARGETS=(scenario q_table gnp_individual trace_csv checkpoint)
cmake --build "$BUILD" -j "$(nproc)" --target "${TARGETS[@]/#/fuzz_}" >/dev/null

# OSMesa's LLVM keeps allocations to its exit: not ours (as in the test suite's sanitizer build).
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
mkdir -p "$BUILD/findings"
status=0
for t in "${TARGETS[@]}"; do
  seeds="tests/corpus/fuzz/$t"
  mkdir -p "$seeds" "$BUILD/corpus/$t"
  # Read-only seeds besides the target's own: the shipped scenarios and trained tables.
  shipped=()
  [[ $t == scenario ]] && shipped=(scenarios)
  [[ $t == q_table ]] && shipped=(scenarios/trained)
  # Replay: every committed case, and the malformed-input corpus, must pass.
  cases=("$seeds"/* tests/corpus/malformed/*)
  for d in "${shipped[@]}"; do cases+=("$d"/*.yaml); done
  if ! "$BUILD/fuzz_$t" -runs=0 "${cases[@]}" >"$BUILD/findings/$t.replay.log" 2>&1; then
    echo "gnplab fuzz: $t: a committed case fails; see $BUILD/findings/$t.replay.log" >&2
    status=1
    continue
  fi
  ((REPLAY_ONLY)) && { echo "gnplab fuzz: $t: ${#cases[@]} committed cases pass" >&2; continue; }
  max_len=16384
  [[ $t == checkpoint ]] && max_len=65536  # a checkpoint of the main job's 200 individuals is about 48 kB
  if "$BUILD/fuzz_$t" "$BUILD/corpus/$t" "$seeds" "${shipped[@]}" tests/corpus/malformed -max_total_time="$SECONDS_EACH" -max_len="$max_len" \
      -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$BUILD/findings/$t-" -print_final_stats=1 \
      >"$BUILD/findings/$t.log" 2>&1; then
    echo "gnplab fuzz: $t: $(grep -o 'stat::number_of_executed_units: [0-9]*' "$BUILD/findings/$t.log" | grep -o '[0-9]*$') inputs in ${SECONDS_EACH} s, no finding" >&2
  else
    echo "gnplab fuzz: $t: FOUND a crash; see $BUILD/findings/$t.log and $BUILD/findings/$t-*" >&2
    status=1
  fi
done
exit $status
