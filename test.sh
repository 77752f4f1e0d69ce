#!/usr/bin/env bash
# Sets up and builds (as setup.sh, without the demo), then runs the whole test
# suite with ctest. Works on a fresh Debian 12 machine by itself.
# Then builds the suite again with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/) and runs its fast tests (`ctest -L fast`, a failed test once
# more); any sanitizer report fails the run, even one whose retry passed. SCINCUS_SANITIZER_TESTS=0 skips that second stage.
set -euo pipefail
cd "$(dirname "$0")"
jobs="$(nproc 2>/dev/null || echo 2)"
./setup.sh --no-demo --build build
# the fuzz targets are compiled (not fuzzed) so that they cannot rot unseen
cmake --build build -j "$jobs" --target fuzz_replay
# tests prepare their beds in build/test_cache (tests/test_util.h), afresh each time
rm -rf build/test_cache
# --no-tests=error: a label or filter that selects nothing is a failure, not a pass
(cd build && ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 600)

if [ "${SCINCUS_SANITIZER_TESTS:-1}" != 0 ]; then
  echo "== sanitizer build (ASan + UBSan): the fast tests =="
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCINCUS_SANITIZE=ON > /dev/null
  cmake --build build-asan -j "$jobs" --target fast_tests
  cd build-asan
  rm -rf test_cache
  # LeakSanitizer's own tracer crashes now and then at a process's exit ("Tracer
  # caught signal 11 ... LeakSanitizer has encountered a fatal error", a known
  # bug of the tool: google/sanitizers#1353), which fails a test whose code did
  # nothing wrong; so a failed test runs once more. Only that crash may pass on
  # the retry: a sanitizer's report on our code (ASan, LSan's leak list, UBSan)
  # fails the stage even when the second run came out clean, since an
  # intermittent report is still a bug.
  log=sanitizer_tests.log
  status=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900 -L fast --repeat until-pass:2 \
    2>&1 | tee "$log" || status=$?
  if grep -E -n 'ERROR: AddressSanitizer|ERROR: LeakSanitizer: detected|runtime error:' "$log"; then
    echo "sanitizer stage: a sanitizer reported on our code (lines above; build-asan/$log)" >&2
    exit 1
  fi
  exit "$status"
fi
