#!/usr/bin/env bash
# README command 2: set up, build and run the whole test suite (ctest), then the
# same suite under AddressSanitizer + UndefinedBehaviorSanitizer.
# RMPCATCH_SKIP_SANITIZE=1 skips the sanitizer build.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
scripts/setup.sh build
(cd build && ctest --output-on-failure -j"$jobs")
if [ "${RMPCATCH_SKIP_SANITIZE:-0}" != "1" ]; then
  # -O1 -g1 (line tables only): what the sanitizers recommend, and half the
  # compile time of -O2 -g (the sanitizer build was ~11 of the 20 minutes); the
  # tests themselves run as fast (docs/PERFORMANCE.md, "Test suite").
  scripts/setup.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRMPCATCH_SANITIZE=ON -DRMPCATCH_BUILD_BENCH=OFF \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  # Mesa (OSMesa/llvmpipe) keeps a few one-time allocations until exit: suppressed
  # by tests/lsan.supp (its statistics not printed: the CLI tests count output lines);
  # leaks in our own code still fail the run.
  # Mesa's on-disk shader cache writes from a thread of its own at exit, where
  # LeakSanitizer's tracer crashed (signal 11) after an EGL test had passed; it is
  # off for this stage (the Release run above keeps it).
  (cd build-asan && MESA_SHADER_CACHE_DISABLE=true ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/../tests/lsan.supp:print_suppressions=0" \
     ctest --output-on-failure -j"$jobs")
fi
