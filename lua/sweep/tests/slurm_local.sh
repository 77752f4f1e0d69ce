#!/usr/bin/env bash
# A throw-away single-node Slurm on this machine, for the Slurm sweep tests.
#
#   lua/sweep/tests/slurm_local.sh start DIR   configure and start munged, slurmctld
#                                          and slurmd under DIR (created, must
#                                          not exist or be empty); prints the
#                                          line `export SLURM_CONF=DIR/slurm.conf`
#   lua/sweep/tests/slurm_local.sh stop DIR    stop the daemons started there and
#                                          remove DIR
#
# Everything lives under DIR: the munge key and socket, slurm.conf, the state
# and spool folders, logs and pid files, on ports picked free at start. The
# node is `localhost` with this machine's cores; there are no cgroups
# (proctrack/linuxproc, task/none) and no accounting database
# (accounting_storage/none, jobacct_gather/none: sacct has nothing to say;
# the sweep reads its tasks' outcomes from their run directories). `start`
# exits 1 with the reason on its last line when Slurm cannot start here (no
# packages, munged refuses, the node never comes up); it stops what it started.
# Debian packages: slurmctld slurmd slurm-client munge.
set -uo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$2

stop_daemons() {
  local name pid
  # Jobs first, so no job step outlives its slurmd.
  if [ -f "$dir/slurm.conf" ] && [ -f "$dir/run/slurmctld.pid" ] && kill -0 "$(cat "$dir/run/slurmctld.pid")" 2>/dev/null; then
    SLURM_CONF="$dir/slurm.conf" scancel --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 1 100); do
      [ -z "$(SLURM_CONF="$dir/slurm.conf" squeue -h --user="$(id -un)" -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  # Then the daemons, each by its own pid file, all at once (each takes a
  # second or two to shut down); what is left after 10 s is killed.
  local pids=()
  for name in slurmd slurmctld munged; do
    [ -f "$dir/run/$name.pid" ] || continue
    pid=$(cat "$dir/run/$name.pid" 2>/dev/null)
    [ -n "$pid" ] && kill -TERM "$pid" 2>/dev/null && pids+=("$pid")
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
}

fail() {
  echo "slurm_local.sh: $*" >&2
  for log in "$dir"/log/*.log; do
    [ -s "$log" ] && { echo "--- $log (last lines)" >&2; tail -n 15 "$log" >&2; }
  done
  stop_daemons
  echo "slurm_local.sh: cannot start Slurm here: $*" >&2
  exit 1
}

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

case "$action" in
  stop)
    stop_daemons
    rm -rf "$dir"
    exit 0
    ;;
  start) ;;
  *) usage ;;
esac

for program in munged slurmctld slurmd sbatch squeue scancel sinfo python3; do
  command -v "$program" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin:/sbin"
  command -v "$program" >/dev/null 2>&1 ||
    { echo "slurm_local.sh: cannot start Slurm here: $program is not installed (Debian packages slurmctld slurmd slurm-client munge)" >&2; exit 1; }
done

mkdir -p "$dir" || { echo "slurm_local.sh: cannot start Slurm here: cannot create $dir" >&2; exit 1; }
dir=$(cd "$dir" && pwd)
# munged checks that no one else can write the folders it uses.
chmod 0700 "$dir"
mkdir -p "$dir/munge" "$dir/run" "$dir/log" "$dir/state" "$dir/spool"
chmod 0700 "$dir/munge"

# munge: a fresh key and our own socket, so no system munged is needed or touched.
head -c 1024 /dev/urandom > "$dir/munge/munge.key" || fail "cannot write the munge key"
chmod 0400 "$dir/munge/munge.key"
socket="$dir/munge/munge.socket"
munged --force --socket="$socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/run/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" >"$dir/log/munged.out" 2>&1 ||
  fail "munged did not start: $(tail -n 3 "$dir/log/munged.out" | tr '\n' ' ')"
for _ in $(seq 1 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not create its socket"

user=$(id -un)
cpus=$(nproc 2>/dev/null || echo 1)
memory_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
ctld_port=$(free_port) || fail "python3 could not find a free port"
slurmd_port=$(free_port) || fail "python3 could not find a free port"

cat > "$dir/slurm.conf" <<EOF
# Written by lua/sweep/tests/slurm_local.sh: a single-node Slurm for tests.
ClusterName=scincus-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SlurmdParameters=config_overrides
ReturnToService=2
KillWait=5
MinJobAge=300
InactiveLimit=0
MaxArraySize=1001
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

export SLURM_CONF="$dir/slurm.conf"
slurmctld -f "$SLURM_CONF" -i >"$dir/log/slurmctld.out" 2>&1 || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" -N localhost >"$dir/log/slurmd.out" 2>&1 || fail "slurmd did not start"

# Up when the node takes jobs.
state=""
for _ in $(seq 1 150); do
  state=$(sinfo -h -n localhost -o '%T' 2>/dev/null | head -n 1)
  case "$state" in idle|idle\*) [ "$state" = idle ] && break ;; esac
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up (state '${state:-none}')"
# A node that registers may still be unable to start jobs (slurmd without
# root, a container refusing it): one tiny job must run.
sbatch --quiet --output="$dir/log/smoke.out" --wrap='echo smoke test ran' >"$dir/log/smoke.sbatch" 2>&1 ||
  fail "sbatch refused a test job: $(tr '\n' ' ' < "$dir/log/smoke.sbatch")"
for _ in $(seq 1 300); do grep -qs 'smoke test ran' "$dir/log/smoke.out" && break; sleep 0.2; done
grep -qs 'smoke test ran' "$dir/log/smoke.out" || fail "a test job did not run within 60 s"
echo "export SLURM_CONF=$SLURM_CONF"
