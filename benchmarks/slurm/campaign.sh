#!/usr/bin/env bash
# Submits a benchmark campaign to Slurm: one job-array task per problem x planner x seed shard, each running
#   ompl_ip benchmark PROBLEM --planners PLANNER --seed BASE+SHARD --runs RUNS --time TIME --log OUT/shards/...
# and one merge job, started after every array task has ended (afterany), that checks that every shard's log
# is there, merges them with ompl_benchmark_statistics into OUT/campaign.db, checks that the database holds
# every launched run exactly once, and writes the report (benchmarks/comparison_report.py) to OUT/report/.
#
#   benchmarks/slurm/campaign.sh [--problems "A.cfg B"] [--planners "RRTConnect InteriorPoint[restarts=5]"]
#       [--shards N] [--runs K] [--time S] [--mem MB] [--seed BASE] [--out DIR] [--max-parallel M]
#       [--task-time MINUTES] [--partition P] [--account A] [--extra "ompl_ip args"] [--dry-run]
#       (--dry-run writes OUT/tasks.tsv and OUT/campaign.env and prints the sbatch commands, submits nothing)
#   benchmarks/slurm/campaign.sh --resubmit OUT TASKS    # e.g. TASKS=3,7: those shards again, then a new merge
#       (with the settings in OUT/campaign.env; SBATCH_ARGS, if set, replaces the stored sbatch options)
#
# Every option has an environment variable of the same name in capitals (PROBLEMS, PLANNERS, SHARDS, RUNS,
# TIME, MEM, SEED, OUT, MAX_PARALLEL, TASK_TIME, PARTITION, ACCOUNT, EXTRA); options win. Defaults: all of
# benchmarks/problems/*.cfg, planners "InteriorPoint RRTConnect", 3 shards of 10 runs, the cfg's time limit
# (else 10 s), 2048 MB, base seed 1, OUT=benchmarks/results/slurm/campaign-DATE.
#   PROBLEMS    cfg paths, or names resolved as benchmarks/problems/NAME.cfg; their basenames and their
#               [problem] names (the experiments' names in the database) must differ
#   PLANNERS    space separated; one planner per task (its parameters in brackets may contain commas)
#   SEED        shard s of every problem x planner runs with seed BASE+s: shards are independent samples, and
#               a later campaign that adds shards to this one starts at BASE+SHARDS
#   TASK_TIME   Slurm's --time per array task in minutes; default ceil(1.25 * (RUNS * (TIME + 2) + 120) / 60)
#   OMPL_IP     the ompl_ip binary (default build/bin/ompl_ip of this repository); made absolute
#   OMPL_BENCHMARK_STATISTICS  the merger (default: ompl_benchmark_statistics on PATH)
#   REPORT=0    skip the report in the merge job
#   PYTHON      the Python of the merge job's check and report (default python3)
#   SBATCH_ARGS more sbatch options for every job (word-split), e.g. "--qos=short --constraint=avx2"
# The jobs inherit this shell's environment (sbatch --export=ALL), so export LD_LIBRARY_PATH and the like
# before submitting. Prints the array and merge job ids (also in OUT/jobs).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)

die() { echo "campaign: $*" >&2; exit 1; }

# --- resubmission of some shards of an existing campaign ------------------------------------------------
if [[ ${1:-} == --resubmit ]]; then
    [[ $# -eq 3 ]] || die "usage: campaign.sh --resubmit OUT TASKS (comma-separated task numbers)"
    out=$(cd "$2" && pwd)
    [[ -f $out/campaign.env ]] || die "$out/campaign.env: not a campaign directory"
    # shellcheck source=/dev/null
    source "$out/campaign.env"
    # SBATCH_ARGS, when set (even empty), replaces the options the campaign was submitted with.
    sbatch_args=${SBATCH_ARGS-$sbatch_args}
    [[ $3 =~ ^[0-9]+([,-][0-9]+)*$ ]] || die "TASKS must look like 3,7 or 0-5: $3"
    array_spec=$3
    resubmit=1
else
    resubmit=0
fi

if ((!resubmit)); then
    problems=${PROBLEMS:-}
    planners=${PLANNERS:-InteriorPoint RRTConnect}
    shards=${SHARDS:-3}
    runs=${RUNS:-10}
    time_limit=${TIME:-}
    mem=${MEM:-2048}
    seed=${SEED:-1}
    out=${OUT:-$repo/benchmarks/results/slurm/campaign-$(date +%Y%m%d-%H%M%S)}
    max_parallel=${MAX_PARALLEL:-}
    task_time=${TASK_TIME:-}
    partition=${PARTITION:-}
    account=${ACCOUNT:-}
    extra=${EXTRA:-}
    dry_run=0
    # shellcheck disable=SC2034  # written to campaign.env through ${!v}
    while (($#)); do
        case $1 in
            --problems) problems=$2; shift 2 ;;
            --planners) planners=$2; shift 2 ;;
            --shards) shards=$2; shift 2 ;;
            --runs) runs=$2; shift 2 ;;
            --time) time_limit=$2; shift 2 ;;
            --mem) mem=$2; shift 2 ;;
            --seed) seed=$2; shift 2 ;;
            --out) out=$2; shift 2 ;;
            --max-parallel) max_parallel=$2; shift 2 ;;
            --task-time) task_time=$2; shift 2 ;;
            --partition) partition=$2; shift 2 ;;
            --account) account=$2; shift 2 ;;
            --extra) extra=$2; shift 2 ;;
            --dry-run) dry_run=1; shift ;;
            -h | --help) sed -n '2,31p' "$0"; exit 0 ;;
            *) die "unknown argument $1 (see --help)" ;;
        esac
    done
    for v in shards runs mem seed; do
        [[ ${!v} =~ ^[0-9]+$ ]] || die "--${v} must be a non-negative integer: ${!v}"
    done
    ((shards > 0 && runs > 0)) || die "--shards and --runs must be positive"
    [[ -z $max_parallel || $max_parallel =~ ^[1-9][0-9]*$ ]] || die "--max-parallel must be positive"

    ompl_ip=${OMPL_IP:-$repo/build/bin/ompl_ip}
    [[ -x $ompl_ip ]] || die "no ompl_ip at $ompl_ip (build it, or set OMPL_IP=/path/to/ompl_ip)"
    ompl_ip=$(cd "$(dirname "$ompl_ip")" && pwd)/$(basename "$ompl_ip")
    merger=${OMPL_BENCHMARK_STATISTICS:-$(command -v ompl_benchmark_statistics || true)}
    [[ -n $merger ]] || die "no ompl_benchmark_statistics on PATH (Debian: ompl-demos), or set OMPL_BENCHMARK_STATISTICS"

    # Problems: paths or names; absolute, existing, with distinct basenames (they name the shard logs).
    if [[ -z $problems ]]; then problems=$(printf '%s ' "$repo"/benchmarks/problems/*.cfg); fi
    declare -a problem_files=()
    declare -A seen=()
    for p in $problems; do
        [[ $p == */* || $p == *.cfg ]] || p=$repo/benchmarks/problems/$p.cfg
        [[ -f $p ]] || die "no problem file $p"
        p=$(cd "$(dirname "$p")" && pwd)/$(basename "$p")
        b=$(basename "$p" .cfg)
        [[ -z ${seen[$b]:-} ]] || die "two problem files named $b.cfg: ${seen[$b]} and $p"
        seen[$b]=$p
        # The experiment's name in the database: the cfg's [problem] name (else the file's); it must be unique.
        e=$(awk -F= '/^\[/ { s = $0 } s == "[problem]" && $1 ~ /^ *name *$/ { gsub(/^ +| +$/, "", $2); print $2; exit }' "$p")
        e=${e:-$b}
        [[ -z ${seen["experiment $e"]:-} ]] || die "${seen["experiment $e"]} and $p both name their problem $e"
        seen["experiment $e"]=$p
        problem_files+=("$p")
    done
    read -r -a planner_list <<< "$planners"
    ((${#problem_files[@]} && ${#planner_list[@]})) || die "no problems or no planners"

    # The time limit per run: the option, else the largest [benchmark] time_limit of the problems, else 10 s.
    if [[ -z $time_limit ]]; then
        time_limit=$(awk -F= '/^\[/ { s = $0 } s == "[benchmark]" && $1 ~ /^ *time_limit *$/ { v = $2 + 0; if (v > m) m = v }
                              END { print (m > 0 ? m : 10) }' "${problem_files[@]}")
    fi
    [[ $time_limit =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--time must be a number of seconds: $time_limit"
    if [[ -z $task_time ]]; then
        task_time=$(awk -v r="$runs" -v t="$time_limit" 'BEGIN { s = 1.25 * (r * (t + 2) + 120); m = int((s + 59) / 60); print m }')
    fi

    mkdir -p "$out"
    out=$(cd "$out" && pwd)
    # A directory of a --dry-run (tasks.tsv but no jobs) may be reused; one of a submitted campaign may not.
    [[ ! -e $out/jobs ]] || die "$out already holds a submitted campaign; pick another --out, or --resubmit"
    mkdir -p "$out/shards" "$out/slurm"

    # The task table: one line per problem x planner x shard; task number = line number - 2 (after the header).
    {
        printf 'task\tproblem\tplanner\tshard\tseed\truns\tlog\n'
        n=0
        for p in "${problem_files[@]}"; do
            for planner in "${planner_list[@]}"; do
                tag=$(printf '%s' "$planner" | tr -c 'A-Za-z0-9_.=-' '_')
                for ((s = 0; s < shards; s++)); do
                    printf '%d\t%s\t%s\t%d\t%d\t%d\tshards/%s-%s-%d.log\n' \
                        "$n" "$p" "$planner" "$s" "$((seed + s))" "$runs" "$(basename "$p" .cfg)" "$tag" "$s"
                    n=$((n + 1))
                done
            done
        done
    } > "$out/tasks.tsv"
    ntasks=$(($(wc -l < "$out/tasks.tsv") - 1))
    dupes=$(cut -f7 "$out/tasks.tsv" | sort | uniq -d)
    [[ -z $dupes ]] || die "two tasks would write the same log ($dupes): planner names differ only in punctuation"
    array_spec=0-$((ntasks - 1))${max_parallel:+%$max_parallel}

    # Everything the jobs need, sourced by shard.sbatch, merge.sbatch and --resubmit.
    {
        printf '# benchmarks/slurm/campaign.sh %s\n' "$(date -Iseconds)"
        for v in repo ompl_ip merger time_limit mem extra task_time partition account max_parallel ntasks runs shards seed; do
            printf '%s=%q\n' "$v" "${!v}"
        done
        printf 'report=%q\n' "${REPORT:-1}"
        printf 'python=%q\n' "${PYTHON:-python3}"
        printf 'sbatch_args=%q\n' "${SBATCH_ARGS:-}"
    } > "$out/campaign.env"
fi

# --- submission -------------------------------------------------------------------------------------------
common=(--export=ALL --chdir="$out")
if [[ -n $partition ]]; then common+=(--partition="$partition"); fi
if [[ -n $account ]]; then common+=(--account="$account"); fi
# shellcheck disable=SC2206  # SBATCH_ARGS is word-split on purpose
if [[ -n ${sbatch_args:-} ]]; then common+=($sbatch_args); fi
shard_cmd=(sbatch --parsable "${common[@]}" --job-name=ompl_ip-shard --array="$array_spec" --ntasks=1
           --cpus-per-task=1 --mem="$mem" --time="$task_time" --output="$out/slurm/shard-%A_%a.out"
           "$here/shard.sbatch" "$out")
merge_time=$((30 + ntasks / 20))
merge_cmd=(sbatch --parsable "${common[@]}" --job-name=ompl_ip-merge --ntasks=1 --cpus-per-task=1
           --mem=4096 --time="$merge_time" --output="$out/slurm/merge-%j.out")

if ((!resubmit)) && ((dry_run)); then
    echo "campaign: $ntasks tasks in $out/tasks.tsv; would run:"
    printf '  %q' "${shard_cmd[@]}"; echo
    printf '  %q' "${merge_cmd[@]}" "--dependency=afterany:ARRAY_JOB" "$here/merge.sbatch" "$out"; echo
    exit 0
fi
command -v sbatch >/dev/null || die "no sbatch on PATH"
array_job=$("${shard_cmd[@]}")
array_job=${array_job%%;*}
merge_job=$("${merge_cmd[@]}" --dependency="afterany:$array_job" "$here/merge.sbatch" "$out")
merge_job=${merge_job%%;*}
printf '%s array=%s tasks=%s merge=%s\n' "$(date -Iseconds)" "$array_job" "$array_spec" "$merge_job" >> "$out/jobs"
echo "campaign: $out: array job $array_job (tasks $array_spec), merge job $merge_job (afterany)"
echo "array_job=$array_job"
echo "merge_job=$merge_job"
