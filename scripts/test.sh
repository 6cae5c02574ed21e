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
  scripts/setup.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRMPCATCH_SANITIZE=ON -DRMPCATCH_BUILD_BENCH=OFF
  # Mesa (OSMesa/llvmpipe) keeps a few one-time allocations until exit: suppressed
  # by tests/lsan.supp; leaks in our own code still fail the run.
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/../tests/lsan.supp" \
     ctest --output-on-failure -j"$jobs")
fi
