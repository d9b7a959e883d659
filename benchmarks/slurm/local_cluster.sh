#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, on loopback only, for testing the campaign scripts: a private
# munged (own key and socket), slurmctld and slurmd for one node (this host's CPUs and memory, as `slurmd -C`
# reports them) with NodeAddr=127.0.0.1, one partition, no accounting, no cgroups. Needs Debian's
# `slurm-wlm` and `munge` (apt-get install -y slurm-wlm munge) and root (slurmd starts jobs as their user).
#
#   benchmarks/slurm/local_cluster.sh start    # prints the seconds it took; exits non-zero if the node is not idle
#   benchmarks/slurm/local_cluster.sh status   # sinfo and squeue
#   benchmarks/slurm/local_cluster.sh env      # prints `export SLURM_CONF=...` for eval
#   benchmarks/slurm/local_cluster.sh stop     # cancels all jobs, stops the daemons, prints the seconds
#
# Environment:
#   SLURM_LOCAL_DIR   config, munge key and socket, state and logs (default /tmp/ompl_ip_slurm)
#   SLURM_LOCAL_PORT  slurmctld's TCP port; slurmd listens on the next one (default 6817)
#   SLURM_LOCAL_NODE  the node's name (default `hostname -s`)
# Clients (sbatch, squeue, scontrol) need SLURM_CONF=$SLURM_LOCAL_DIR/etc/slurm.conf (see `env`).
set -euo pipefail

dir=${SLURM_LOCAL_DIR:-/tmp/ompl_ip_slurm}
port=${SLURM_LOCAL_PORT:-6817}
node=${SLURM_LOCAL_NODE:-$(hostname -s)}
conf=$dir/etc/slurm.conf
socket=$dir/munge/munge.socket
export SLURM_CONF=$conf

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
say() { echo "local_cluster: $*" >&2; }

pid_of() {  # the pid in a pid file if that process is alive
    local file=$1 pid
    [[ -s $file ]] || return 1
    pid=$(<"$file")
    kill -0 "$pid" 2>/dev/null || return 1
    echo "$pid"
}

need() {
    local missing=()
    for tool in munged mungekey munge slurmctld slurmd scontrol sinfo squeue scancel; do
        command -v "$tool" >/dev/null || missing+=("$tool")
    done
    if ((${#missing[@]})); then
        say "missing ${missing[*]}: apt-get install -y slurm-wlm munge"
        exit 1
    fi
}

write_conf() {
    # The node's hardware as slurmd itself will register it, so that it is not drained for a mismatch.
    local hw cpus mem
    hw=$(slurmd -C 2>/dev/null | head -n 1 || true)
    cpus=$(nproc)
    mem=$(awk '/^MemTotal:/ { print int($2 / 1024) }' /proc/meminfo)
    if [[ $hw =~ RealMemory=([0-9]+) ]]; then mem=${BASH_REMATCH[1]}; fi
    local layout="CPUs=$cpus"
    if [[ $hw =~ (CPUs=[0-9]+\ Boards=[0-9]+\ SocketsPerBoard=[0-9]+\ CoresPerSocket=[0-9]+\ ThreadsPerCore=[0-9]+) ]]; then
        layout=${BASH_REMATCH[1]}
    fi
    cat > "$conf" <<EOF
# Written by benchmarks/slurm/local_cluster.sh: one node on loopback, no accounting, no cgroups.
ClusterName=ompl_ip_local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd-%n
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=1024
ReturnToService=2
MinJobAge=900
InactiveLimit=0
KillWait=10
SlurmdTimeout=60
MaxArraySize=100001
NodeName=$node NodeHostname=$node NodeAddr=127.0.0.1 $layout RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

logs() {
    for f in "$dir"/log/*.log; do
        [[ -f $f ]] || continue
        say "--- last lines of $f"
        tail -n 15 "$f" >&2
    done
}

start() {
    need
    if pid_of "$dir/run/slurmctld.pid" >/dev/null || pid_of "$dir/run/munged.pid" >/dev/null; then
        say "already running in $dir (stop it first)"
        exit 1
    fi
    local t0
    t0=$(now)
    mkdir -p "$dir"/{etc,state,spool,log,run}
    mkdir -p "$dir/munge"
    chmod 0700 "$dir/munge"
    if [[ ! -s $dir/munge/munge.key ]]; then
        mungekey --create --keyfile="$dir/munge/munge.key" 2>/dev/null ||
            dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    fi
    chmod 0400 "$dir/munge/munge.key"
    munged --socket="$socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
        --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" --force
    local i
    for ((i = 0; i < 50; i++)); do [[ -S $socket ]] && break; sleep 0.1; done
    if ! munge -n -S "$socket" | unmunge -S "$socket" >/dev/null; then
        say "munged does not answer on $socket"; logs; stop_daemons; exit 1
    fi
    write_conf
    # -c: a cold start, no jobs or node state from an earlier cluster in the same directory.
    if ! slurmctld -c -f "$conf"; then say "slurmctld did not start"; logs; stop_daemons; exit 1; fi
    if ! slurmd -f "$conf" -N "$node"; then say "slurmd did not start"; logs; stop_daemons; exit 1; fi
    local state=""
    for ((i = 0; i < 120; i++)); do
        state=$(sinfo -h -n "$node" -o %t 2>/dev/null || true)
        [[ $state == idle ]] && break
        sleep 0.5
    done
    if [[ $state != idle ]]; then
        say "node $node is '${state:-unreachable}' after 60 s, not idle"; logs; stop_daemons; exit 1
    fi
    say "started in $(elapsed "$t0") s: node $node idle ($(grep -o "CPUs=[0-9]*" "$conf") $(grep -o "RealMemory=[0-9]*" "$conf") MB), SLURM_CONF=$conf"
}

stop_daemons() {
    local pids=() pid f i
    if pid_of "$dir/run/slurmctld.pid" >/dev/null; then
        # Cancel what is left so that no slurmstepd outlives the cluster, then ask both daemons to exit.
        local jobs=()
        mapfile -t jobs < <(squeue -h -o %A 2>/dev/null || true)
        if ((${#jobs[@]})); then
            scancel "${jobs[@]}" 2>/dev/null || true
            for ((i = 0; i < 75; i++)); do
                [[ -z $(squeue -h -o %A 2>/dev/null) ]] && break
                sleep 0.2
            done
        fi
        timeout 15 scontrol shutdown >/dev/null 2>&1 || true
    fi
    for f in slurmctld slurmd; do
        pid=$(pid_of "$dir/run/$f.pid") && pids+=("$pid")
    done
    for ((i = 0; i < 100 && ${#pids[@]}; i++)); do
        local alive=()
        for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive+=("$pid"); done
        pids=("${alive[@]+"${alive[@]}"}")
        ((${#pids[@]})) || break
        if ((i == 40)); then kill -TERM "${pids[@]}" 2>/dev/null || true; fi
        if ((i == 80)); then kill -KILL "${pids[@]}" 2>/dev/null || true; fi
        sleep 0.2
    done
    if pid=$(pid_of "$dir/run/munged.pid"); then
        kill -TERM "$pid" 2>/dev/null || true
        for ((i = 0; i < 50; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL "$pid" 2>/dev/null || true
    fi
    rm -f "$dir"/run/*.pid
}

stop() {
    local t0
    t0=$(now)
    stop_daemons
    say "stopped in $(elapsed "$t0") s"
}

status() {
    if ! pid_of "$dir/run/slurmctld.pid" >/dev/null; then
        say "not running (no live slurmctld in $dir)"
        exit 1
    fi
    sinfo
    squeue
}

case ${1:-} in
    start) start ;;
    stop) stop ;;
    status) status ;;
    env) echo "export SLURM_CONF=$conf" ;;
    *) sed -n '2,17p' "$0" >&2; exit 2 ;;
esac
