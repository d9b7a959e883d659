#!/usr/bin/env bash
# One array task of a campaign made by benchmarks/slurm/campaign.sh: line SLURM_ARRAY_TASK_ID of
# OUT/tasks.tsv says the problem, planner, shard, seed and runs; it runs
#   ompl_ip benchmark PROBLEM --planners PLANNER --seed SEED --runs RUNS --time TIME --memory MEM --log LOG
# into LOG.tmp and renames it to OUT/shards/PROBLEM-PLANNER-SHARD.log only when ompl_ip succeeded, so a
# shard log exists exactly when its shard is complete (a killed or failed shard leaves none, and merge.sbatch
# reports it). Rerunning a task overwrites its log, never appends.
#   sbatch --array=0-N-1 ... benchmarks/slurm/shard.sbatch OUT      (campaign.sh does this)
#   benchmarks/slurm/shard.sbatch OUT TASK                          (one task by hand, without Slurm)
#SBATCH --job-name=ompl_ip-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
# shellcheck disable=SC2154  # ompl_ip, time_limit, mem and extra come from OUT/campaign.env
set -euo pipefail

out=${1:?usage: shard.sbatch OUT [TASK]}
task=${2:-${SLURM_ARRAY_TASK_ID:?not an array task: give the task number as the second argument}}
[[ $task =~ ^[0-9]+$ ]] || { echo "shard: bad task number $task" >&2; exit 2; }
# shellcheck source=/dev/null
source "$out/campaign.env"

line=$(awk -F'\t' -v t="$task" 'NR > 1 && $1 == t' "$out/tasks.tsv")
[[ -n $line ]] || { echo "shard: no task $task in $out/tasks.tsv" >&2; exit 2; }
IFS=$'\t' read -r _ problem planner shard seed runs log <<< "$line"

log=$out/$log
tmp=$log.tmp.${SLURM_JOB_ID:-$$}
rm -f "$log"
# shellcheck disable=SC2206  # extra ompl_ip arguments are word-split on purpose
extra_args=($extra)
cmd=("$ompl_ip" benchmark "$problem" --planners "$planner" --seed "$seed" --runs "$runs" --time "$time_limit"
     --memory "$mem" --log "$tmp" "${extra_args[@]}")
echo "shard: task $task on $(hostname -s) at $(date -Iseconds): $(basename "$problem" .cfg) $planner shard $shard seed $seed, $runs runs of ${time_limit} s" >&2
{ printf 'shard: command:'; printf ' %q' "${cmd[@]}"; echo; } >&2
start=$(date +%s.%N)
status=0
# Peak memory of the task, for sizing --mem (benchmarks/slurm/README.md), when GNU time is there.
if [[ -x /usr/bin/time ]]; then
    /usr/bin/time -f 'shard: peak RSS %M kB, %e s wall, %U s user' "${cmd[@]}" || status=$?
else
    "${cmd[@]}" || status=$?
fi
echo >&2
if ((status != 0)); then
    rm -f "$tmp"
    echo "shard: FAILED task $task: ompl_ip exited with $status; no log written" >&2
    exit "$status"
fi
# A complete OMPL benchmark log ends with a line holding a single '.'.
if [[ ! -s $tmp || $(tail -n 1 "$tmp") != . ]]; then
    rm -f "$tmp"
    echo "shard: FAILED task $task: ompl_ip exited 0 but its log is incomplete" >&2
    exit 1
fi
mv -f "$tmp" "$log"
echo "shard: task $task done in $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s: $log" >&2
