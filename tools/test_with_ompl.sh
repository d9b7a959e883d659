#!/usr/bin/env bash
# Builds ompl_ip against an OMPL built from upstream sources and runs the whole test suite against it.
#
#   tools/test_with_ompl.sh [options] OMPL_SOURCE_DIR WORK_DIR [-- CTEST_ARGS...]
#
# OMPL_SOURCE_DIR is an extracted upstream OMPL snapshot (1.6, 1.7, 2.0, ...). In WORK_DIR:
#   ompl-build/    OMPL's build: the core library only (Release; no Python bindings, demos, tests, docs, VAMP,
#                  registration: each option switched off where that OMPL has it); an interrupted build goes on
#                  where it stopped
#   ompl-install/  the prefix OMPL is installed into (reused when it holds the same version from the same source;
#                  --rebuild-ompl builds it again from scratch)
#   ompl_ip-build/ ompl_ip configured against that prefix (CMAKE_PREFIX_PATH and ompl_DIR, so that Debian's OMPL
#                  in /usr is not found instead: the configure output must name the prefix's version and folder),
#                  built with -DOMPL_IP_WARNINGS_AS_ERRORS=ON
#   logs/          each step's output
# then runs every ctest test of that build (InstalledPackage.ConsumerProjectBuildsAndRuns included; CTEST_ARGS, e.g.
# -R NAME, narrow it) and prints one summary line: the OMPL version and the tests passed, failed and skipped.
#
# No LD_LIBRARY_PATH is needed or set: the build tree's programs and tests find the prefix's libompl through CMake's
# build RPATH, and the installed ompl_ip library and programs (the consumer test runs them from their install
# prefix with LD_LIBRARY_PATH unset) through their install RPATH, which names OMPL's library folder when it is
# outside the system's folders. That is what a user who built OMPL into a prefix expects: the programs installed
# against it run as they are.
#
# Options:
#   --source DIR     ompl_ip's source folder (default: the repository holding this script)
#   --jobs N         parallel build jobs and ctest jobs (default: $JOBS, else 2)
#   --rebuild-ompl   build and install OMPL again even if WORK_DIR/ompl-install already holds it
#   -h, --help       this message
# OMPL's build needs Boost (serialization, filesystem, system, program_options) and Eigen 3, all Debian packages:
#   apt-get install libboost-serialization-dev libboost-filesystem-dev libboost-system-dev \
#       libboost-program-options-dev libeigen3-dev
# Exit status: 0 when every test passed; 1 when a step failed or a test failed; 2 on bad arguments.
set -euo pipefail

usage() {
    sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"
}
die_usage() {
    echo "test_with_ompl.sh: $*" >&2
    echo "usage: tools/test_with_ompl.sh [--source DIR] [--jobs N] [--rebuild-ompl] OMPL_SOURCE_DIR WORK_DIR [-- CTEST_ARGS...]" >&2
    exit 2
}

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source_dir=$here
jobs=${JOBS:-2}
rebuild_ompl=0
positional=()
ctest_args=()
while [[ $# -gt 0 ]]; do
    case $1 in
        --source) [[ $# -ge 2 ]] || die_usage "--source needs a folder"; source_dir=$2; shift 2 ;;
        --jobs) [[ $# -ge 2 ]] || die_usage "--jobs needs a number"; jobs=$2; shift 2 ;;
        --rebuild-ompl) rebuild_ompl=1; shift ;;
        -h | --help) usage; exit 0 ;;
        --) shift; ctest_args=("$@"); break ;;
        -*) die_usage "unknown option $1" ;;
        *) positional+=("$1"); shift ;;
    esac
done
[[ ${#positional[@]} -eq 2 ]] || die_usage "expected OMPL_SOURCE_DIR and WORK_DIR, got ${#positional[@]} arguments"
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die_usage "--jobs (or JOBS) must be a positive number, not '$jobs'"
ompl_src=${positional[0]}
work=${positional[1]}
[[ -f $ompl_src/CMakeLists.txt && -f $ompl_src/src/ompl/config.h.in ]] ||
    die_usage "$ompl_src is not an OMPL source folder (no CMakeLists.txt and src/ompl/config.h.in)"
[[ -f $source_dir/CMakeLists.txt && -f $source_dir/include/ompl_ip/util/OmplCompatibility.h ]] ||
    die_usage "$source_dir is not ompl_ip's source folder"
ompl_src=$(cd "$ompl_src" && pwd)
source_dir=$(cd "$source_dir" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
case $work/ in "$source_dir"/*) die_usage "WORK_DIR must be outside ompl_ip's source folder" ;; esac

ompl_version=$(sed -n 's/^project(ompl VERSION \([0-9][0-9.]*\).*/\1/p' "$ompl_src/CMakeLists.txt" | head -1)
[[ -n $ompl_version ]] || die_usage "no 'project(ompl VERSION ...)' in $ompl_src/CMakeLists.txt"

prefix=$work/ompl-install
ompl_build=$work/ompl-build
build=$work/ompl_ip-build
logs=$work/logs
mkdir -p "$logs"
summary() {
    echo "test_with_ompl: OMPL $ompl_version ($prefix): $*"
}
# Runs "$@" with its output in logs/$1.log; on failure shows the log's end, prints the summary and exits 1.
step() {
    local name=$1
    shift
    echo "test_with_ompl: $name: $*" >&2
    if ! "$@" > "$logs/$name.log" 2>&1; then
        tail -40 "$logs/$name.log" >&2
        summary "$name FAILED (log: $logs/$name.log)"
        exit 1
    fi
}

# ---------------------------------------------------------------- OMPL into the prefix
stamp=$prefix/.test_with_ompl
wanted_stamp="OMPL $ompl_version from $ompl_src"
if [[ $rebuild_ompl == 0 && -f $stamp && $(cat "$stamp") == "$wanted_stamp" ]]; then
    echo "test_with_ompl: OMPL $ompl_version already installed in $prefix (--rebuild-ompl to build it again)" >&2
else
    [[ $rebuild_ompl == 0 ]] || rm -rf "$ompl_build"
    rm -rf "$prefix"
    # Only the options this OMPL has: 1.6/1.7 have OMPL_BUILD_PYBINDINGS, OMPL_BUILD_PYTESTS and OMPL_REGISTRATION;
    # 2.0 has OMPL_BUILD_PYTHON_BINDINGS and OMPL_BUILD_VAMP (a git submodule an extracted snapshot lacks).
    ompl_options=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_INSTALL_PREFIX=$prefix")
    for option in OMPL_BUILD_DEMOS OMPL_BUILD_TESTS OMPL_BUILD_PYBINDINGS OMPL_BUILD_PYTESTS \
        OMPL_BUILD_PYTHON_BINDINGS OMPL_BUILD_VAMP VAMP_BUILD_PYTHON_BINDINGS OMPL_REGISTRATION; do
        if grep -rqs --include=CMakeLists.txt --include='*.cmake' "option($option " "$ompl_src"; then
            ompl_options+=("-D$option=OFF")
        fi
    done
    t0=$(date +%s)
    step ompl-configure cmake -S "$ompl_src" -B "$ompl_build" "${ompl_options[@]}"
    step ompl-build cmake --build "$ompl_build" -j"$jobs"
    step ompl-install cmake --install "$ompl_build"
    echo "$wanted_stamp" > "$stamp"
    echo "test_with_ompl: OMPL $ompl_version configured, built and installed in $(( ($(date +%s) - t0) / 60 )) min" \
        "$(( ($(date +%s) - t0) % 60 )) s" >&2
fi
ompl_config=$(find "$prefix/" -name omplConfig.cmake -print -quit)  # "/": a prefix that is a link too
[[ -n $ompl_config ]] || { summary "no omplConfig.cmake in $prefix"; exit 1; }
ompl_dir=$(dirname "$ompl_config")

# ---------------------------------------------------------------- ompl_ip against it
step ompl_ip-configure cmake -S "$source_dir" -B "$build" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=$prefix" \
    "-Dompl_DIR=$ompl_dir" -DOMPL_IP_WARNINGS_AS_ERRORS=ON
if ! grep -qF -- "ompl_ip: OMPL $ompl_version ($ompl_dir)" "$logs/ompl_ip-configure.log"; then
    grep -F "ompl_ip: OMPL" "$logs/ompl_ip-configure.log" >&2 || true
    summary "the configure did not find OMPL $ompl_version in $ompl_dir (log: $logs/ompl_ip-configure.log)"
    exit 1
fi
step ompl_ip-build cmake --build "$build" -j"$jobs"
# The programs must load the prefix's libompl, not Debian's.
loaded=$(ldd "$build/bin/ompl_ip" | grep -E 'libompl\.so' || true)
if [[ $loaded != *"$prefix/"* ]]; then
    summary "bin/ompl_ip does not load the prefix's libompl: ${loaded:-none}"
    exit 1
fi

# ---------------------------------------------------------------- the whole test suite
echo "test_with_ompl: ctest --test-dir $build -j$jobs --output-on-failure ${ctest_args[*]}" >&2
ctest_status=0
ctest --test-dir "$build" -j"$jobs" --output-on-failure "${ctest_args[@]}" > "$logs/ctest.log" 2>&1 || ctest_status=$?
# ctest's closing lines: "NN% tests passed, F tests failed out of T", then the failed tests' names.
result=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$logs/ctest.log" | tail -1 || true)
if [[ -z $result ]]; then
    tail -40 "$logs/ctest.log" >&2
    summary "ctest ran no test or did not finish (status $ctest_status, log: $logs/ctest.log)"
    exit 1
fi
failed=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<< "$result")
total=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<< "$result")
# ctest counts a skipped test (GTEST_SKIP: OMPL.app's problems without OMPLAPP_RESOURCES, say) as not failed; its
# list "The following tests did not run:" names them.
skipped=$(sed -n '/^The following tests did not run:/,/^$/p' "$logs/ctest.log" | grep -c '(Skipped)$' || true)
if [[ $failed != 0 ]]; then
    sed -n '/^The following tests FAILED:/,$p' "$logs/ctest.log" >&2
fi
summary "$(( total - failed - skipped )) passed, $failed failed, $skipped skipped, $total total (log: $logs/ctest.log)"
[[ $failed == 0 && $ctest_status == 0 ]]
