#!/usr/bin/env bash
# The merge job of a campaign made by benchmarks/slurm/campaign.sh, submitted with
# --dependency=afterany:<array job>, so that it runs however the shards ended and says which failed (with
# afterok a failed shard would leave it pending forever, silently). It
#   1. checks that every task of OUT/tasks.tsv left its shard log; if not, lists the missing tasks with the
#      end of their Slurm output, removes any old OUT/campaign.db, prints the command that resubmits just
#      those tasks, and exits 1 (no short database is made);
#   2. merges the logs with `ompl_benchmark_statistics LOG... -d` into a new database (an old one is deleted
#      first, so merging again never duplicates runs);
#   3. checks with check_campaign.py that the database holds every launched run exactly once; if not, it is
#      kept as OUT/campaign.rejected.db and the job exits 1; if so, it becomes OUT/campaign.db;
#   4. writes the report: TIME_LIMIT=<per-run limit> python3 benchmarks/comparison_report.py OUT/campaign.db
#      OUT/report (REPORT=0 at submission skips it; PYTHON picks the interpreter; a failing report, e.g. for
#      want of matplotlib, is a warning: the database stands).
#   sbatch --dependency=afterany:ID ... benchmarks/slurm/merge.sbatch OUT    (campaign.sh does this)
#   benchmarks/slurm/merge.sbatch OUT                                        (by hand, e.g. after a resubmit)
#SBATCH --job-name=ompl_ip-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
# shellcheck disable=SC2154  # repo, ntasks, merger, time_limit, report come from OUT/campaign.env
set -euo pipefail
python=python3

out=${1:?usage: merge.sbatch OUT}
# shellcheck source=/dev/null
source "$out/campaign.env"  # after python=python3: campaign.env may name another
db=$out/campaign.db
echo "merge: $out, $ntasks tasks, on $(hostname -s) at $(date -Iseconds)" >&2

logs=()
missing=()
while IFS=$'\t' read -r task problem planner shard seed runs log; do
    if [[ -s $out/$log ]]; then
        logs+=("$out/$log")
    else
        missing+=("$task")
        echo "merge: MISSING task $task: $(basename "$problem" .cfg) $planner shard $shard seed $seed ($runs runs): no $out/$log" >&2
        # The newest Slurm output of that task, if any, says why.
        last=$(find "$out/slurm" -name "shard-*_$task.out" -printf '%T@ %p\n' 2>/dev/null | sort -n | tail -n 1 | cut -d' ' -f2-)
        if [[ -n $last ]]; then
            echo "merge:   end of $last:" >&2
            tail -n 4 "$last" | sed 's/^/merge:     /' >&2
        fi
    fi
done < <(tail -n +2 "$out/tasks.tsv")

if ((${#missing[@]})); then
    rm -f "$db"
    list=$(IFS=,; echo "${missing[*]}")
    echo "merge: FAILED: ${#missing[@]} of $ntasks shards have no log (tasks $list); no database written." >&2
    echo "merge: resubmit them with: $repo/benchmarks/slurm/campaign.sh --resubmit $out $list" >&2
    exit 1
fi

rm -f "$db" "$db.tmp" "$out/campaign.rejected.db"
"$merger" "${logs[@]}" -d "$db.tmp" > "$out/slurm/merge-statistics.txt"
echo "merge: merged ${#logs[@]} logs (output of ompl_benchmark_statistics in $out/slurm/merge-statistics.txt)" >&2
if ! "$python" "$repo/benchmarks/slurm/check_campaign.py" "$out" "$db.tmp"; then
    mv -f "$db.tmp" "$out/campaign.rejected.db"
    echo "merge: FAILED: the merged database does not hold every run exactly once; kept as $out/campaign.rejected.db" >&2
    exit 1
fi
mv -f "$db.tmp" "$db"
echo "merge: $db" >&2

if [[ ${report:-1} != 0 ]]; then
    mkdir -p "$out/report"
    # TIME_LIMIT: the report counts a failed run as the whole per-run limit.
    if TIME_LIMIT=$time_limit "$python" "$repo/benchmarks/comparison_report.py" "$db" "$out/report" \
        > "$out/slurm/report-stdout.md"; then
        echo "merge: report in $out/report/" >&2
    else
        echo "merge: WARNING: comparison_report.py failed (exit $?); the database is complete, rerun the report by hand:" >&2
        echo "merge:   TIME_LIMIT=$time_limit $python $repo/benchmarks/comparison_report.py $db $out/report" >&2
    fi
fi
