#!/usr/bin/env bash
# Build the gtests and the hlp_core Python module (dwa_core, hybrid) under AddressSanitizer + UndefinedBehaviorSanitizer
# in their own build folder ($HLP_WORKSPACE/build-sanitize, beside the workspace's main build/, outside
# the clone like the rest of the workspace), run every gtest and two simulator episodes through the
# sanitized module (one with the DWA planner, one with the hybrid: the bound hybrid core with our
# DWA and the shipped SAC model), and fail on any sanitizer report.
#
#   bash tools/run_sanitized.sh [--results DIR]
#
# --results DIR   also write JUnit XML there (one file per gtest binary, one for the simulator runs
#                 and the report check), for tools/test_summary.py.
#
# Environment:
#   HLP_SANITIZE        sanitizers (default address,undefined)
#   HLP_SANITIZE_JOBS   build jobs (default 2)
#   HLP_SANITIZE_SCENARIO / HLP_SANITIZE_SEED   the DWA episode (default C2, seed 0)
#   HLP_SANITIZE_HYBRID_SCENARIO / HLP_SANITIZE_HYBRID_SEED   the hybrid episode (default C3, seed 0:
#                       the pedestrian blocks the path, SAC drives 18 cycles, the robot reaches the goal)
#
# Every report stops the process (halt_on_error, -fno-sanitize-recover=all) and is also written to
# a log file under the build folder's sanitizer-logs/; any such file fails the run, even if a
# process swallowed its exit status. Leak detection is on for the gtests and off for the Python
# run: CPython does not free its interned objects, module state and allocator arenas at exit, so
# LeakSanitizer would report thousands of allocations that are the interpreter's, not ours.
set -uo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RESULTS=""
while [ $# -gt 0 ]; do
  case "$1" in
    --results) RESULTS="$2"; shift 2 ;;
    *) echo "usage: $0 [--results DIR]" >&2; exit 2 ;;
  esac
done

SANITIZERS="${HLP_SANITIZE:-address,undefined}"
JOBS="${HLP_SANITIZE_JOBS:-2}"
SCENARIO="${HLP_SANITIZE_SCENARIO:-C2}"
SEED="${HLP_SANITIZE_SEED:-0}"
HYBRID_SCENARIO="${HLP_SANITIZE_HYBRID_SCENARIO:-C3}"
HYBRID_SEED="${HLP_SANITIZE_HYBRID_SEED:-0}"
SUPPRESSIONS="$REPO/tools/sanitizer/lsan.supp"

say() { printf '[sanitize] %s\n' "$*"; }

# shellcheck disable=SC1091
source "$REPO/tools/env.sh" || exit 1
[ -n "${HLP_WORKSPACE:-}" ] || { say "FAILED: tools/env.sh did not set HLP_WORKSPACE (run make setup first)"; exit 1; }
PY="$REPO/.venv/bin/python"
BUILD="$HLP_WORKSPACE/build-sanitize"
DEVEL="$BUILD/devel"
LOGS="$BUILD/sanitizer-logs"

# --- build ------------------------------------------------------------------------------------
mkdir -p "$BUILD"
say "configuring $BUILD (-fsanitize=$SANITIZERS)"
if ! cmake -S "$REPO" -B "$BUILD" -DCATKIN_DEVEL_PREFIX="$DEVEL" -DCATKIN_ENABLE_TESTING=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHLP_SANITIZE="$SANITIZERS" \
    -DPYTHON_EXECUTABLE="$PY" -DPython3_EXECUTABLE="$PY" > "$BUILD/configure.log" 2>&1; then
  tail -n 40 "$BUILD/configure.log" >&2
  say "FAILED: configure (full log: $BUILD/configure.log)"
  exit 1
fi
gtests=(test_dwa_core test_hybrid_core test_plugin_discovery)
grep -q 'HLP_USE_COMPAT:INTERNAL=ON\|using the bundled compatible subset' "$BUILD/configure.log" "$BUILD/CMakeCache.txt" 2>/dev/null &&
  gtests+=(test_compat)
say "building ${gtests[*]} hlp_core (-j$JOBS)"
build_started=$(date +%s)
if ! nice -n 10 cmake --build "$BUILD" -j"$JOBS" --target "${gtests[@]}" hlp_core > "$BUILD/build.log" 2>&1; then
  tail -n 60 "$BUILD/build.log" >&2
  say "FAILED: build (full log: $BUILD/build.log)"
  exit 1
fi
say "built in $(( $(date +%s) - build_started )) s"

# --- run --------------------------------------------------------------------------------------
rm -rf "$LOGS"
mkdir -p "$LOGS"
[ -n "$RESULTS" ] && mkdir -p "$RESULTS"
common_asan="halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:log_path=$LOGS/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$LOGS/ubsan"
failures=()

for t in "${gtests[@]}"; do
  binary="$(find "$DEVEL" "$BUILD" -type f -name "$t" -perm -u+x 2>/dev/null | head -n 1)"
  if [ -z "$binary" ]; then
    failures+=("$t: binary not found after the build")
    continue
  fi
  say "gtest $t"
  xml=()
  [ -n "$RESULTS" ] && xml=(--gtest_output="xml:$RESULTS/sanitize-$t.xml")
  (cd "$REPO" && ASAN_OPTIONS="$common_asan:detect_leaks=1" LSAN_OPTIONS="suppressions=$SUPPRESSIONS" \
    nice -n 10 "$binary" "${xml[@]}" > "$LOGS/$t.out" 2>&1)
  status=$?
  tail -n 3 "$LOGS/$t.out"
  [ "$status" -ne 0 ] && failures+=("$t exited with status $status (output: $LOGS/$t.out)")
done

module="$DEVEL/lib/python3/dist-packages"
libasan="$(gcc -print-file-name=libasan.so)"
say "simulator: one DWA episode ($SCENARIO seed $SEED) through the sanitized hlp_core"
sim_started=$(date +%s)
PYTHONPATH="$module:$REPO:${PYTHONPATH:-}" LD_PRELOAD="$libasan" \
  ASAN_OPTIONS="$common_asan:detect_leaks=0" \
  nice -n 10 "$PY" "$REPO/tools/sanitizer/sanitized_episode.py" --expect-module-under "$module" \
    --scenario "$SCENARIO" --seed "$SEED" > "$LOGS/episode.out" 2>&1
sim_status=$?
sim_seconds=$(( $(date +%s) - sim_started ))
tail -n 3 "$LOGS/episode.out"
[ "$sim_status" -ne 0 ] && failures+=("simulator episode exited with status $sim_status (output: $LOGS/episode.out)")

say "simulator: one hybrid episode ($HYBRID_SCENARIO seed $HYBRID_SEED) through the sanitized hlp_core.hybrid"
hybrid_started=$(date +%s)
PYTHONPATH="$module:$REPO:${PYTHONPATH:-}" LD_PRELOAD="$libasan" \
  ASAN_OPTIONS="$common_asan:detect_leaks=0" \
  nice -n 10 "$PY" "$REPO/tools/sanitizer/sanitized_episode.py" --expect-module-under "$module" \
    --planner hybrid --scenario "$HYBRID_SCENARIO" --seed "$HYBRID_SEED" > "$LOGS/hybrid_episode.out" 2>&1
hybrid_status=$?
hybrid_seconds=$(( $(date +%s) - hybrid_started ))
tail -n 3 "$LOGS/hybrid_episode.out"
[ "$hybrid_status" -ne 0 ] && failures+=("hybrid simulator episode exited with status $hybrid_status (output: $LOGS/hybrid_episode.out)")

mapfile -t reports < <(find "$LOGS" -name 'asan.*' -o -name 'ubsan.*' | sort)
for r in "${reports[@]}"; do
  say "sanitizer report $r:"
  head -n 30 "$r"
  failures+=("sanitizer report: $r")
done

if [ -n "$RESULTS" ]; then
  "$PY" "$REPO/tools/sanitizer/write_junit.py" "$RESULTS/sanitize-checks.xml" \
    --case "simulator_episode" "$([ "$sim_status" -eq 0 ] && echo "" || echo "exit status $sim_status, see $LOGS/episode.out")" \
    --case "simulator_hybrid_episode" "$([ "$hybrid_status" -eq 0 ] && echo "" || echo "exit status $hybrid_status, see $LOGS/hybrid_episode.out")" \
    --case "no_sanitizer_reports" "$([ "${#reports[@]}" -eq 0 ] && echo "" || echo "${#reports[@]} report(s): ${reports[*]}")"
fi

if [ "${#failures[@]}" -gt 0 ]; then
  for f in "${failures[@]}"; do say "FAILED: $f"; done
  exit 1
fi
say "ok: ${#gtests[@]} gtest binaries, the DWA episode (${sim_seconds} s) and the hybrid episode (${hybrid_seconds} s) ran with zero sanitizer reports"
