#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) and runs each for SECONDS (default 60),
# then reports per target: executions, coverage, corpus size and findings.
#
#   bench/fuzz_all.sh [SECONDS] [TARGET...]      e.g. bench/fuzz_all.sh 60
#
# TARGET: fuzz_scene fuzz_expression fuzz_lua_sandbox fuzz_checkpoint
# fuzz_bed_cache fuzz_dem_state (default: all). Environment:
#   SCINCUS_FUZZ_BUILD  build folder (default build-fuzz; configured if needed)
#   SCINCUS_FUZZ_OUT    where this run's logs and crashes go
#                       (default <build>/fuzz-runs/<date>)
#   SCINCUS_JOBS        build parallelism (default 2)
#   SCINCUS_FUZZ_NO_BUILD=1  use the targets as built
# The working corpus (<build>/fuzz-corpus/<target>) persists between runs and
# starts from the seeds in fuzz/corpus/<target>. A target that crashes is
# restarted on its corpus until its time is used up; every crash, leak,
# timeout or out-of-memory input is saved under <out>/crashes/<target>/.
# Exit status: 0 no findings, 1 findings, 2 the build failed.
set -uo pipefail

secs=${1:-60}
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SCINCUS_FUZZ_BUILD:-$root/build-fuzz}
jobs=${SCINCUS_JOBS:-2}
all_targets=(fuzz_scene fuzz_expression fuzz_lua_sandbox fuzz_checkpoint fuzz_bed_cache fuzz_dem_state)
if [ $# -gt 0 ]; then targets=("$@"); else targets=("${all_targets[@]}"); fi

if [ "${SCINCUS_FUZZ_NO_BUILD:-0}" != 1 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSCINCUS_FUZZ=ON -DSCINCUS_BUILD_TESTS=OFF >"$build.configure.log" 2>&1 ||
      { echo "fuzz_all: configure failed, see $build.configure.log"; exit 2; }
  fi
  echo "fuzz_all: building the fuzz targets in $build"
  cmake --build "$build" --target fuzz -j "$jobs" >"$build/fuzz-build.log" 2>&1 ||
    { tail -30 "$build/fuzz-build.log"; echo "fuzz_all: build failed, see $build/fuzz-build.log"; exit 2; }
fi

out=${SCINCUS_FUZZ_OUT:-$build/fuzz-runs/$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export SCINCUS_PLUGIN_PATH=${SCINCUS_PLUGIN_PATH:-$build/plugins}

# Per-input time limit (s): the Lua target's scripts have a 0.25 s wall-clock
# limit, so anything near this is a hang.
timeout_for() { case $1 in fuzz_lua_sandbox) echo 20 ;; *) echo 10 ;; esac; }

total_findings=0
report=()
for t in "${targets[@]}"; do
  exe=$build/fuzz/$t
  [ -x "$exe" ] || { echo "fuzz_all: no $exe"; exit 2; }
  corpus=$build/fuzz-corpus/$t
  crashes=$out/crashes/$t
  mkdir -p "$corpus" "$crashes"
  seeds=$root/fuzz/corpus/$t
  # The shipped scenes and scripts seed their targets directly (no copies kept).
  extra_seeds=()
  case $t in
    fuzz_scene) extra_seeds=("$root/scenes") ;;
    fuzz_lua_sandbox) extra_seeds=("$root/scripts") ;;
  esac
  dict=()
  [ -f "$root/fuzz/dict/$t.dict" ] && dict=(-dict="$root/fuzz/dict/$t.dict")
  execs=0 runs=0 cov="" ft="" start=$(date +%s)
  while :; do
    left=$((secs - ($(date +%s) - start)))
    [ "$left" -gt 0 ] || break
    [ "$runs" -lt 20 ] || break
    runs=$((runs + 1))
    log=$out/$t.$runs.log
    # -close_fd_mask=3: the inputs' own output is dropped; libFuzzer and the
    # sanitizers keep reporting on a duplicate of stderr.
    "$exe" -max_total_time="$left" -timeout="$(timeout_for "$t")" -rss_limit_mb=2048 -print_final_stats=1 \
      -close_fd_mask=3 -artifact_prefix="$crashes/" "${dict[@]}" "$corpus" "$seeds" "${extra_seeds[@]}" >"$log" 2>&1
    rc=$?
    n=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}')
    execs=$((execs + ${n:-0}))
    line=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1)
    if [ -n "$line" ]; then
      cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<<"$line")
      ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$line")
    fi
    if [ $rc -ne 0 ]; then
      echo "fuzz_all: $t: finding (exit $rc), log $log:"
      grep -E 'ERROR: |runtime error|SUMMARY|terminate called|what\(\):|Test unit written' "$log" | head -8 | sed 's/^/    /'
    fi
  done
  findings=$(find "$crashes" -type f | wc -l)
  total_findings=$((total_findings + findings))
  units=$(find "$corpus" -type f | wc -l)
  report+=("$(printf '%-18s %8ds %12d %8s %8s %8d %9d' "$t" "$secs" "$execs" "${cov:-?}" "${ft:-?}" "$units" "$findings")")
done

echo
printf '%-18s %9s %12s %8s %8s %8s %9s\n' target time executions cov features corpus findings
for r in "${report[@]}"; do echo "$r"; done
echo
echo "logs: $out"
echo "crashes (reproduce: <build>/fuzz/<target> FILE): $out/crashes"
[ "$total_findings" -eq 0 ]
