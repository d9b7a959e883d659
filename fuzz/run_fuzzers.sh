#!/usr/bin/env bash
# Builds the readers' libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer, and fuzzes each
# reader (problem files, path files, mesh files) for RUNS inputs from a seed corpus of the project's own files;
# prints the count and the time of each. A crash, an escaped exception, a NaN or a hang (TIMEOUT s for one input)
# stops that fuzzer and leaves the input in WORK/artifacts/. With --update, a minimized sample of the corpus it
# grew (at most KEEP files per reader) replaces fuzz/regression/READER/, which tests/test_fuzz_replay.cpp replays
# on every build.
#   [READERS="problem path mesh mesh_in_process"] fuzz/run_fuzzers.sh [--update] [RUNS=100000] [WORK=build-fuzz] [TIMEOUT=10] [KEEP=150]
set -euo pipefail
update=0
if [[ ${1:-} == --update ]]; then update=1; shift; fi
runs=${1:-100000}
work=${2:-build-fuzz}
timeout=${3:-10}
keep=${4:-150}
here=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
build="$work/build"

t0=$(date +%s)
cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOMPL_IP_FUZZ=ON \
    -DOMPL_IP_SANITIZE=address,undefined -DOMPL_IP_BUILD_TESTS=OFF -DOMPL_IP_BUILD_BENCHMARKS=OFF > "$work/configure.log"
cmake --build "$build" -j2 --target fuzz_problem_file fuzz_path_file fuzz_mesh_file fuzz_mesh_file_in_process \
    > "$work/build.log" 2>&1 ||
    { tail -40 "$work/build.log"; exit 1; }
echo "fuzz: built in $(( $(date +%s) - t0 )) s" >&2

# Seed corpora: the project's own files (never OMPL.app's), with the entries' leading selector byte for paths
# (0: SE(2), 1: SE(3)) and meshes (0 .stl, 1 .obj, 2 .dae, 3 .ply).
seeds="$work/seeds"
rm -rf "$seeds"
mkdir -p "$seeds/problem" "$seeds/path" "$seeds/mesh"
cp "$here"/benchmarks/problems/*.cfg "$here"/benchmarks/problems/meshes/*.cfg "$seeds/problem/"
i=0
for f in "$here"/benchmarks/results/*.path "$here"/tests/data/*.path; do
    [[ -f $f ]] || continue
    printf '\x00' > "$seeds/path/se2-$i"; cat "$f" >> "$seeds/path/se2-$i"
    printf '\x01' > "$seeds/path/se3-$i"; cat "$f" >> "$seeds/path/se3-$i"
    i=$((i + 1))
done
printf '\x00-1.2 0 1.5707963\n0 0.5 0.3\n1.2 0 1.5707963\n' > "$seeds/path/se2-line"
printf '\x01-1 0 0 0 0 0 1\n0 0 0.5 0 0 0.7071068 0.7071068\n1 0 0 0 0 0 1\n' > "$seeds/path/se3-line"
for f in "$here"/benchmarks/problems/meshes/*.stl "$here"/benchmarks/problems/meshes/*.dae; do
    case $f in *.stl) selector='\x00' ;; *.dae) selector='\x02' ;; esac
    printf "$selector" > "$seeds/mesh/$(basename "$f")"; cat "$f" >> "$seeds/mesh/$(basename "$f")"
done
printf '\x01v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$seeds/mesh/triangle.obj"
printf '\x03ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$seeds/mesh/triangle.ply"

status=0
export ASAN_OPTIONS="detect_leaks=0:halt_on_error=1"  # leaks are the stress test's; here crashes and UB
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
for reader in ${READERS:-problem path mesh}; do
    [[ $reader == mesh_in_process ]] && continue  # below
    corpus="$work/corpus/$reader"
    mkdir -p "$corpus" "$work/artifacts"
    t0=$(date +%s)
    if "$build/bin/fuzz_${reader}_file" "$corpus" "$seeds/$reader" -runs="$runs" -timeout="$timeout" \
        -rss_limit_mb=4096 -max_len=${MAX_LEN:-65536} -print_final_stats=1 -artifact_prefix="$work/artifacts/$reader-" \
        > "$work/$reader.log" 2>&1; then
        done_line=$(grep -E "^Done [0-9]+ runs" "$work/$reader.log" | tail -1)
        echo "fuzz: $reader files: $done_line (wall $(( $(date +%s) - t0 )) s), corpus $(ls "$corpus" | wc -l) files" >&2
    else
        status=1
        echo "fuzz: $reader files: FINDING after $(( $(date +%s) - t0 )) s, see $work/$reader.log and $work/artifacts/" >&2
        grep -E "ERROR|runtime error|terminate|what\(\)|Test unit written" "$work/$reader.log" | head -8 >&2
    fi
    if [[ $update == 1 ]]; then
        minimal="$work/minimal/$reader"
        rm -rf "$minimal"; mkdir -p "$minimal"
        "$build/bin/fuzz_${reader}_file" -merge=1 "$minimal" "$corpus" > "$work/$reader.merge.log" 2>&1 || true
        target="$here/fuzz/regression/$reader"
        mkdir -p "$target"
        find "$target" -maxdepth 1 -type f ! -name 'finding-*' -delete
        ls -S "$minimal" | tail -n "$keep" | while read -r f; do cp "$minimal/$f" "$target/$f"; done
        echo "fuzz: $reader: $(ls "$target" | wc -l) files in fuzz/regression/$reader" >&2
    fi
done
# The mesh reader's parsing again, in this process (no fork per input, about ten times faster), in libFuzzer's fork
# mode so that it goes on past assimp's loops and aborts (which load() turns into InputErrors through its child
# process): their inputs are left in WORK/artifacts_in_process/ and counted, not failures of this script.
if [[ " ${READERS:-problem path mesh mesh_in_process} " == *" mesh_in_process "* ]]; then
    corpus="$work/corpus/mesh_in_process"
    mkdir -p "$corpus" "$work/artifacts_in_process"
    t0=$(date +%s)
    "$build/bin/fuzz_mesh_file_in_process" "$corpus" "$seeds/mesh" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 \
        -ignore_ooms=1 -max_total_time="${IN_PROCESS_SECONDS:-1500}" -timeout="$timeout" -rss_limit_mb=4096 \
        -max_len="${MAX_LEN:-8192}" -artifact_prefix="$work/artifacts_in_process/" > "$work/mesh_in_process.log" 2>&1 || true
    last=$(grep -E "^#[0-9]+:" "$work/mesh_in_process.log" | tail -1)
    echo "fuzz: mesh files in this process: ${last%% cov*} inputs in $(( $(date +%s) - t0 )) s;" \
        "$(ls "$work/artifacts_in_process" | grep -c '^crash' || true) aborting and" \
        "$(ls "$work/artifacts_in_process" | grep -c '^timeout' || true) looping inputs (load() refuses them)" >&2
fi
exit $status
