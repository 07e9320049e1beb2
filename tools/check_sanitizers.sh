#!/usr/bin/env bash
# The sanitizer runs CI makes (.ci/run), for anyone to repeat:
#
#   tools/check_sanitizers.sh asan   the whole test suite under AddressSanitizer + UBSan (clang 14,
#                                    build-sanitize/: the build tools/fuzz.sh fuzzes with)
#   tools/check_sanitizers.sh tsan   the parallel evaluator's tests under ThreadSanitizer (clang 14
#                                    with libomp and its Archer tool, so OpenMP's own
#                                    synchronisation is understood; build-tsan/)
#   tools/check_sanitizers.sh        both
#
# Installs clang 14, its sanitizer runtimes and libomp when missing. Exit status 1 on any report.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source tools/clang_toolchain.sh  # installs clang-14, libclang-rt-14-dev, libomp-14-dev; sets CLANG_CMAKE_ARGS

what="${1:-all}"
jobs="$(nproc)"

if [[ "$what" == asan || "$what" == all ]]; then
  cmake -S . -B build-sanitize "${CLANG_CMAKE_ARGS[@]}" -DGNPLAB_SANITIZE=ON -DGNPLAB_FUZZ=ON -DGNPLAB_BUILD_BENCHMARKS=OFF -DGNPLAB_WITH_PYTHON=OFF -DGNPLAB_WITH_MPI=OFF >/dev/null
  cmake --build build-sanitize -j "$jobs" --target gnplab gnplab_unit_tests gnplab_behaviour_tests gnplab_cli_tests gnplab_golden_tests >/dev/null
  echo "gnplab sanitizers: the test suite under AddressSanitizer + UBSan" >&2
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
fi

if [[ "$what" == tsan || "$what" == all ]]; then
  cmake -S . -B build-tsan "${CLANG_CMAKE_ARGS[@]}" -DGNPLAB_TSAN=ON -DGNPLAB_BUILD_BENCHMARKS=OFF -DGNPLAB_WITH_PYTHON=OFF -DGNPLAB_WITH_MPI=OFF >/dev/null
  cmake --build build-tsan -j "$jobs" --target gnplab_tsan_tests >/dev/null
  echo "gnplab sanitizers: the parallel evaluator under ThreadSanitizer (2 threads)" >&2
  OMP_NUM_THREADS=2 OMP_TOOL_LIBRARIES="$ARCHER" \
    TSAN_OPTIONS="halt_on_error=1 exitcode=66 ignore_noninstrumented_modules=1 suppressions=$PWD/tests/tsan.supp" build-tsan/gnplab_tsan_tests
fi
