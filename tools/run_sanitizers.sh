#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UndefinedBehaviorSanitizer and runs every test; then builds it
# with ThreadSanitizer and runs the tests that use threads (progress properties polled from another thread, the
# portfolio SeededInteriorPoint, two planners at once, the simplifier's two models at once, OMPL's Benchmark).
# Fails when a build fails, a test fails or a sanitizer reports anything (each report aborts its test:
# halt_on_error). Only third-party code is suppressed, each suppression explained in tools/sanitizers/.
#   tools/run_sanitizers.sh [asan|tsan|all=all] [BUILD_ROOT=build-sanitize] [JOBS=2]
set -euo pipefail
which=${1:-all}
root=${2:-build-sanitize}
jobs=${3:-2}
here=$(cd "$(dirname "$0")/.." && pwd)
supp="$here/tools/sanitizers"
start=$(date +%s)

configure_and_build() {
    local dir=$1 sanitize=$2
    shift 2
    cmake -S "$here" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_IP_SANITIZE="$sanitize" \
        -DOMPL_IP_WARNINGS_AS_ERRORS=ON > "$dir.configure.log"
    cmake --build "$dir" -j"$jobs" "$@" > "$dir.build.log" 2>&1 || { tail -50 "$dir.build.log"; return 1; }
}

status=0
if [[ $which == asan || $which == all ]]; then
    dir="$root/asan"
    mkdir -p "$dir"
    t0=$(date +%s)
    configure_and_build "$dir" address,undefined
    echo "asan+ubsan: built in $(( $(date +%s) - t0 )) s" >&2
    t0=$(date +%s)
    export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
    ctest --test-dir "$dir" -j"$jobs" --output-on-failure --timeout 1500 > "$dir.test.log" 2>&1 || status=1
    tail -3 "$dir.test.log" >&2
    reports=$(grep -c -E "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$dir.test.log" || true)
    echo "asan+ubsan: tests in $(( $(date +%s) - t0 )) s, sanitizer reports: $reports (log: $dir.test.log)" >&2
    [[ $reports == 0 ]] || status=1
    # Stress under the leak checker: 1000 solve/clear cycles per planner at 1 ms and 10 ms, re-setup after
    # parameter changes, limits that stop every phase (benchmarks/stress_benchmark.cpp); LeakSanitizer at exit.
    t0=$(date +%s)
    if "$dir/bin/stress_benchmark" "${STRESS_CYCLES:-1000}" "$here/benchmarks/problems/planar_narrow.cfg" 100 \
        > "$dir.stress.log" 2>&1; then
        echo "stress under asan: $(( $(date +%s) - t0 )) s, no leak, no error (log: $dir.stress.log)" >&2
    else
        status=1
        echo "stress under asan: FAILED after $(( $(date +%s) - t0 )) s (log: $dir.stress.log)" >&2
    fi
    cat "$dir.stress.log" >&2
    unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
fi
if [[ $which == tsan || $which == all ]]; then
    dir="$root/tsan"
    mkdir -p "$dir"
    t0=$(date +%s)
    # Only what the threaded tests need: the library, the command-line program and their test programs.
    configure_and_build "$dir" thread --target ompl_ip_cli test_interior_point test_seeded_interior_point \
        test_keypoint_goal test_cli_benchmark test_isolated_benchmark test_geodesic_field_cache test_mesh_clearance
    echo "tsan: built in $(( $(date +%s) - t0 )) s" >&2
    t0=$(date +%s)
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    # The tests with threads of their own or of OMPL's (solve(double)'s timer thread, Benchmark).
    threaded='Thread|Progress|Portfolio|TwoPlanners|StopsOn|CliBenchmark|Benchmark|SeededInteriorPoint|GeodesicFieldCache|MeshCollisionModel'
    ctest --test-dir "$dir" -j"$jobs" --output-on-failure --timeout 1500 -R "$threaded" -E NOT_BUILT > "$dir.test.log" 2>&1 || status=1
    tail -3 "$dir.test.log" >&2
    reports=$(grep -c "WARNING: ThreadSanitizer" "$dir.test.log" || true)
    echo "tsan: tests in $(( $(date +%s) - t0 )) s, sanitizer reports: $reports (log: $dir.test.log)" >&2
    [[ $reports == 0 ]] || status=1
fi
echo "sanitizers: $([[ $status == 0 ]] && echo PASS || echo FAIL) in $(( $(date +%s) - start )) s" >&2
exit $status
