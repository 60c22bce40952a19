#!/usr/bin/env bash
# Set up (idempotent), then run every test: gtest and rostest through catkin, pytest directly, and
# the gtests plus one simulator episode under ASan + UBSan (tools/run_sanitized.sh).
# Ends with one line "N passed, N failed" over all kinds; exits non-zero on any failure.
set -uo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
bash "$REPO/tools/setup.sh" || exit 1
# shellcheck disable=SC1091
source "$REPO/tools/env.sh"
WS="$(bash "$REPO/tools/workspace_dir.sh" "$REPO")" || exit 1
[ "${HLP_WORKSPACE:-}" = "$WS" ] || { echo "[test] tools/env.sh did not set up the workspace $WS"; exit 1; }

RESULTS="$WS/build/test_results"
rm -rf "$RESULTS"
mkdir -p "$RESULTS/hybrid_local_planner"

echo "[test] gtest + rostest (catkin run_tests)"
(cd "$WS" && catkin_make --source src --build build run_tests -j1) > "$WS/run_tests.log" 2>&1
catkin_status=$?
grep -E '^\[(ROSUNIT|ROSTEST)|RESULT:|\[  (PASSED|FAILED)  \]|FAILURE|ERROR\]' "$WS/run_tests.log" | grep -v '^\s*$' | tail -n 40 || true

echo "[test] pytest"
export HLP_SHARED_DIR="${HLP_SHARED_DIR:-$REPO/../shared}"
# One pytest process per package folder: rospy keeps one node and one master per process, and
# several folders start their own roscore.
pytest_status=0
for dir in "$REPO"/test/python/*/; do
  name="$(basename "$dir")"
  (cd "$REPO" && python -m pytest -q -p no:cacheprovider "test/python/$name" \
    --junitxml="$RESULTS/hybrid_local_planner/pytest-$name.xml")
  status=$?
  if [ "$status" -gt 1 ]; then
    echo "[test] pytest on test/python/$name exited with status $status (collection error, interrupted, or no tests)"
    [ "$status" -gt "$pytest_status" ] && pytest_status=$status
  fi
done

echo "[test] sanitizers (ASan + UBSan build of the gtests and dwa_core, one simulator episode)"
# Its own build folder ($HLP_WORKSPACE/build-sanitize); its JUnit files count in the summary, a report fails it.
bash "$REPO/tools/run_sanitized.sh" --results "$RESULTS/hybrid_local_planner"
sanitize_status=$?

echo "[test] summary"
extra=()
[ "$sanitize_status" -ne 0 ] && extra+=(--extra-failure "tools/run_sanitized.sh exited with status $sanitize_status (see its output above)")
[ "$catkin_status" -ne 0 ] && extra+=(--extra-failure "catkin run_tests exited with status $catkin_status (see $WS/run_tests.log)")
[ "$pytest_status" -gt 1 ] && extra+=(--extra-failure "pytest exited with status $pytest_status")
# Tests this build could not register (CMakeLists.txt writes them): listed as not run, never as passed.
extra+=(--not-run "$WS/build/hybrid_local_planner/tests_not_run.txt")
python "$REPO/tools/test_summary.py" "$RESULTS" "${extra[@]}"
