#!/usr/bin/env bash
# The proof that campaigns run on Slurm: starts a one-node Slurm cluster on loopback (local_cluster.sh; the
# seconds to start it are printed), and on it
#   1. a campaign of 2 problems x 2 planners x 3 seed shards (2 runs of 2 s each), waits for the array and
#      the merge job (squeue / scontrol show job: there is no accounting, so no sacct), and checks on its own,
#      apart from the merge job's check, that the merged database holds N runs for the N launched, each
#      problem x planner the runs of its 3 shards with 3 distinct seeds, each shard its runs once;
#   2. submits the merge job again and checks that the database still has N runs (no duplicates);
#   3. a campaign with two failing shards (a problem file removed after submission, and one that does not
#      parse): the merge job must fail, name both tasks, and leave no campaign.db; then fixes both problems,
#      resubmits just those tasks (campaign.sh --resubmit) and checks the new merge is complete;
# prints PASS or FAIL, stops the cluster (also on failure or ^C; the seconds are printed) and exits 0 or 1.
#
#   OMPL_IP=/path/to/ompl_ip benchmarks/slurm/test_campaign.sh      (default OMPL_IP: build/bin/ompl_ip)
#
# Needs root and Debian's slurm-wlm and munge (apt-get install -y slurm-wlm munge), and
# ompl_benchmark_statistics (ompl-demos). Environment: TEST_PROBLEMS ("planar_narrow cartesian_two_holes"),
# TEST_PLANNERS ("RRTConnect InteriorPoint"), TEST_SHARDS (3), TEST_RUNS (2), TEST_TIME (2), TEST_TIMEOUT
# (seconds to wait for a campaign, 1200), TEST_DIR (work directory, default a new one under /tmp, removed at
# the end unless KEEP=1), SLURM_LOCAL_PORT (6817). The jobs inherit the environment (LD_LIBRARY_PATH too).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
export OMPL_IP=${OMPL_IP:-$repo/build/bin/ompl_ip}
problems=${TEST_PROBLEMS:-planar_narrow cartesian_two_holes}
planners=${TEST_PLANNERS:-RRTConnect InteriorPoint}
shards=${TEST_SHARDS:-3}
runs=${TEST_RUNS:-2}
limit=${TEST_TIME:-2}
timeout=${TEST_TIMEOUT:-1200}
python=${PYTHON:-python3}

say() { echo "test_campaign: $*"; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

failures=()
fail() { failures+=("$*"); say "FAIL: $*"; }

[[ -x $OMPL_IP ]] || { say "no ompl_ip at $OMPL_IP (set OMPL_IP)"; exit 1; }
for tool in slurmctld slurmd munged sbatch squeue scontrol ompl_benchmark_statistics; do
    command -v "$tool" >/dev/null || { say "missing $tool: apt-get install -y slurm-wlm munge ompl-demos"; exit 1; }
done
((EUID == 0)) || { say "must run as root (slurmd starts the jobs)"; exit 1; }

work=${TEST_DIR:-$(mktemp -d /tmp/ompl_ip_slurm_test.XXXXXX)}
mkdir -p "$work"
work=$(cd "$work" && pwd)
export SLURM_LOCAL_DIR=$work/cluster
export SLURM_CONF=$SLURM_LOCAL_DIR/etc/slurm.conf
started=0

finish() {
    local status=$? t
    trap - EXIT INT TERM
    if ((started)); then
        t=$(now)
        "$here/local_cluster.sh" stop || fail "local_cluster.sh stop failed"
        say "cluster stopped in $(since "$t") s"
    fi
    if ((status != 0 && ${#failures[@]} == 0)); then fail "the test script itself failed (exit $status)"; fi
    if [[ ${KEEP:-0} == 1 ]]; then say "work directory kept: $work"; else rm -rf "$work"; fi
    if ((${#failures[@]})); then
        say "FAIL (${#failures[@]}): ${failures[*]}"
        exit 1
    fi
    say "PASS"
    exit 0
}
trap finish EXIT
trap 'fail "interrupted"; exit 1' INT TERM

# job_state ID: the JobState of a job, or of every task of an array (one per line).
job_state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2; }
exit_code() { scontrol -o show job "$1" 2>/dev/null | grep -o ' ExitCode=[0-9:]*' | cut -d= -f2; }

# wait_jobs ID...: until none of them is pending or running; fails after $timeout s.
wait_jobs() {
    local t0 left
    t0=$(date +%s)
    while :; do
        left=$(squeue -h -j "$(IFS=,; echo "$*")" -o %i 2>/dev/null | wc -l)
        ((left == 0)) && return 0
        if (($(date +%s) - t0 > timeout)); then
            fail "jobs $* still queued or running after $timeout s"
            squeue
            return 1
        fi
        sleep 2
    done
}

# submit OUT ARGS...: campaign.sh; sets array_job and merge_job.
submit() {
    local out=$1 line
    shift
    line=$("$here/campaign.sh" --out "$out" "$@")
    echo "$line"
    array_job=$(sed -n 's/^array_job=//p' <<< "$line")
    merge_job=$(sed -n 's/^merge_job=//p' <<< "$line")
    [[ -n $array_job && -n $merge_job ]]
}

# count_runs DB: the number of runs in a Planner Arena database.
count_runs() { "$python" -c 'import sqlite3, sys; print(sqlite3.connect(sys.argv[1]).execute("SELECT count(*) FROM runs").fetchone()[0])' "$1"; }

t=$(now)
started=1
"$here/local_cluster.sh" start
say "cluster started in $(since "$t") s"

# --- 1. the campaign ---------------------------------------------------------------------------------------
read -r -a problem_list <<< "$problems"
read -r -a planner_list <<< "$planners"
ntasks=$((${#problem_list[@]} * ${#planner_list[@]} * shards))
launched=$((ntasks * runs))
out=$work/campaign
t=$(now)
submit "$out" --problems "$problems" --planners "$planners" --shards "$shards" --runs "$runs" --time "$limit" \
    --mem 1024 --seed 1
wait_jobs "$array_job" "$merge_job"
wall=$(since "$t")
states=$(job_state "$array_job" | sort | uniq -c | tr -s ' \n' ' ')
say "campaign of $ntasks tasks ($launched runs launched) done in $wall s; array tasks:$states; merge job $(job_state "$merge_job"), exit $(exit_code "$merge_job")"
[[ $(job_state "$array_job" | grep -cx COMPLETED) == "$ntasks" ]] || fail "not every array task COMPLETED:$states"
[[ $(job_state "$merge_job") == COMPLETED && $(exit_code "$merge_job") == 0:0 ]] ||
    fail "merge job $merge_job: $(job_state "$merge_job") $(exit_code "$merge_job"); see $out/slurm/merge-$merge_job.out"
cat "$out/slurm/merge-$merge_job.out"
if [[ -f $out/campaign.db ]]; then
    # An independent check of the merged database.
    if "$python" - "$out/campaign.db" "$ntasks" "$launched" "$shards" "$runs" \
        "$((${#problem_list[@]} * ${#planner_list[@]}))" <<'EOF'; then
import sqlite3, sys
db, ntasks, launched, shards, runs, groups = sys.argv[1], *map(int, sys.argv[2:])
c = sqlite3.connect(db)
ok = True
def check(what, got, want):
    global ok
    print("test_campaign:   %-52s %6s (expected %s)" % (what, got, want))
    ok &= got == want
check("runs in the database", c.execute("SELECT count(*) FROM runs").fetchone()[0], launched)
check("experiments (one per shard log)", c.execute("SELECT count(*) FROM experiments").fetchone()[0], ntasks)
per_group = c.execute("SELECT e.name, p.name, count(*), count(DISTINCT e.id), count(DISTINCT e.seed) FROM runs r "
                      "JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
                      "GROUP BY e.name, p.name").fetchall()
check("problem x planner groups", len(per_group), groups)
for name, planner, n, exps, seeds in per_group:
    check("%s / %s: runs, shards, seeds" % (name, planner), (n, exps, seeds), (shards * runs, shards, shards))
per_shard = {n for (n,) in c.execute("SELECT count(*) FROM runs GROUP BY experimentid, plannerid")}
check("runs per shard (all shards)", per_shard, {runs})
sys.exit(0 if ok else 1)
EOF
        say "merged database: $launched runs launched, $(count_runs "$out/campaign.db") in the database"
    else
        fail "the merged database does not hold the $launched launched runs exactly once"
    fi
else
    fail "no $out/campaign.db"
fi
if [[ -f $out/report/comparison.md ]]; then
    say "report: $out/report/comparison.md and $(find "$out/report" -name '*.svg' | wc -l) SVGs"
else
    say "report: not made (the merge job's output says why; the report step is optional)"
fi

# --- 2. merging again does not duplicate ------------------------------------------------------------------
again=$(sbatch --parsable --export=ALL --chdir="$out" --mem=1024 --time=10 --output="$out/slurm/merge-%j.out" \
    "$here/merge.sbatch" "$out")
again=${again%%;*}
wait_jobs "$again"
n=$( [[ -f $out/campaign.db ]] && count_runs "$out/campaign.db" || echo none)
say "merge again (job $again, $(job_state "$again")): $n runs in the database"
[[ $(job_state "$again") == COMPLETED && $n == "$launched" ]] || fail "merging again gave $n runs, expected $launched"

# --- 3. failing shards are reported, then resubmitted ----------------------------------------------------
bad=$work/failing
mkdir -p "$bad"
# Copies of planar_easy under their own [problem] names (a campaign's problems must have distinct names).
good_copy() { sed "s/^name = .*/name = $1/" "$repo/benchmarks/problems/planar_easy.cfg"; }
good_copy vanishing > "$bad/vanishing.cfg"
good_copy broken | sed 's/^bar = .*/bar = not a robot/' > "$bad/broken.cfg"
# Held at submission, so that vanishing.cfg can be removed before its shard starts (a bad problem path).
SBATCH_ARGS=--hold submit "$bad/out" --problems "planar_easy $bad/vanishing.cfg $bad/broken.cfg" \
    --planners RRTConnect --shards 1 --runs 1 --time 1 --mem 512
rm "$bad/vanishing.cfg"
scontrol release "$array_job" "$merge_job"
wait_jobs "$array_job" "$merge_job"
log=$bad/out/slurm/merge-$merge_job.out
cat "$log"
say "failing campaign: array tasks $(job_state "$array_job" | tr '\n' ' ')merge job $(job_state "$merge_job") $(exit_code "$merge_job")"
[[ $(job_state "$merge_job") == FAILED ]] || fail "the merge job of a campaign with failed shards did not fail"
grep -q 'MISSING task 1: vanishing' "$log" || fail "the merge job did not name the task of the missing problem file"
grep -q 'MISSING task 2: broken' "$log" || fail "the merge job did not name the task of the broken problem file"
grep -q 'resubmit them with: .*--resubmit .* 1,2$' "$log" || fail "the merge job did not say how to resubmit tasks 1,2"
[[ ! -e $bad/out/campaign.db ]] || fail "a campaign with failed shards left a campaign.db"
good_copy vanishing > "$bad/vanishing.cfg"
good_copy broken > "$bad/broken.cfg"
# SBATCH_ARGS= : not the --hold that the campaign was submitted with (campaign.env keeps it).
line=$(SBATCH_ARGS='' "$here/campaign.sh" --resubmit "$bad/out" 1,2)
echo "$line"
array_job=$(sed -n 's/^array_job=//p' <<< "$line")
merge_job=$(sed -n 's/^merge_job=//p' <<< "$line")
wait_jobs "$array_job" "$merge_job"
n=$( [[ -f $bad/out/campaign.db ]] && count_runs "$bad/out/campaign.db" || echo none)
say "after fixing and resubmitting tasks 1,2: merge job $(job_state "$merge_job"), $n runs in the database (3 launched)"
[[ $(job_state "$merge_job") == COMPLETED && $n == 3 ]] || fail "the resubmitted campaign did not merge to 3 runs"
say "summary: cluster start above, campaign $ntasks tasks in $wall s, $launched runs launched, $(count_runs "$out/campaign.db") in the database"
