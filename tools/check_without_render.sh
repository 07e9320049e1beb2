#!/usr/bin/env bash
# The build without pictures, as CI checks it: configure with -DGNPLAB_WITH_RENDER=OFF (no
# OSMesa, libpng or Graphviz is linked), build the gnplab command and the test suite into
# build-norender/, and run it. Runs write their numbers only and say that pictures were not built.
# It is also the build without MPI (-DGNPLAB_WITH_MPI=OFF): one process, as where Open MPI is absent.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# -O1: this build checks what is built and that it passes, not speed; it compiles in much less
# time than -O3 (results do not depend on the optimisation level: -ffp-contract=off, no fast math).
cmake -S . -B build-norender -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DGNPLAB_WITH_RENDER=OFF -DGNPLAB_WITH_MPI=OFF -DGNPLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-norender -j "$(nproc)" >/dev/null
echo "gnplab without render: the test suite of a build without pictures" >&2
ctest --test-dir build-norender --output-on-failure -j "$(nproc)"
