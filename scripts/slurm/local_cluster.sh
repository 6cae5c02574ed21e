#!/usr/bin/env bash
# A private one-node Slurm cluster on localhost (slurmctld + slurmd + munged),
# for the tests and the scaling measurement; never touches /etc/slurm or the
# system's munge. Everything lives in one folder: slurm.conf, the munge key and
# socket, state, spool, logs and pid files; the daemons listen on free ports
# picked at start, so two clusters (or a real one) never clash.
#
# Usage: scripts/slurm/local_cluster.sh start DIR [CPUS]   # default 2 CPUs
#        scripts/slurm/local_cluster.sh stop DIR
#        source DIR/env.sh                                 # SLURM_CONF for sbatch, squeue, scontrol
# `start` exits 0 once the node is idle and accepts jobs; 77 when Slurm or munge
# is not installed or cannot run here (one line on stderr saying why); 1 on any
# other failure, with the daemons' logs named. `stop` ends only the daemons
# whose pid files are in DIR. Needs root (slurmd starts job steps as the
# submitting user): run as root, or the script re-runs itself with sudo.
set -euo pipefail

die() { echo "local_cluster: $*" >&2; exit 1; }
skip() { echo "local_cluster: SKIP: $*" >&2; exit 77; }

cmd="${1:-}"; dir="${2:-}"
[ -n "$cmd" ] && [ -n "$dir" ] || { sed -n '8,10p' "$0" | sed 's/^# //' >&2; exit 2; }

stop_pidfile() {  # stop_pidfile FILE NAME: TERM, wait up to 10 s, then KILL
  local f="$1" pid
  [ -f "$f" ] || return 0
  pid="$(cat "$f" 2>/dev/null || true)"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || { rm -f "$f"; return 0; }
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
  rm -f "$f"
}

as_root() {  # re-run this script as root (sudo) when not root
  [ "$(id -u)" -eq 0 ] && return 0
  command -v sudo >/dev/null && sudo -n true 2>/dev/null || skip "needs root or password-less sudo (slurmd starts jobs as their user)"
  exec sudo -n --preserve-env=PATH "$0" "$@"
}

if [ "$cmd" = stop ]; then
  [ -d "$dir" ] || exit 0
  as_root "$@"
  # slurmd first (it ends the job steps it started), then the controller, then munge.
  stop_pidfile "$dir/run/slurmd.pid"
  stop_pidfile "$dir/run/slurmctld.pid"
  stop_pidfile "$dir/run/munged.pid"
  exit 0
fi
[ "$cmd" = start ] || die "unknown command '$cmd' (allowed: start, stop)"
cpus="${3:-2}"
case "$cpus" in ''|*[!0-9]*) die "CPUS must be a number 1 ... 4096, got '$cpus'";; esac

as_root "$@"
for exe in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$exe" >/dev/null || [ -x "/usr/sbin/$exe" ] || skip "$exe not installed (scripts/slurm/install.sh installs slurm-wlm and munge)"
done
export PATH="$PATH:/usr/sbin"

mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
mkdir -p "$dir"/{munge,state,spool,log,run}
chmod 700 "$dir/munge"

# Two free TCP ports (the kernel picks them; a clash in the instant between
# here and the daemons' bind is retried by the caller's next start).
read -r ctld_port slurmd_port < <(/usr/bin/python3 - <<'PY'
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])
PY
)

key="$dir/munge/munge.key"
[ -f "$key" ] || { head -c 1024 /dev/urandom > "$key"; chmod 400 "$key"; }
sock="$dir/munge/munge.socket"
node="rmpcatch$$"

cat > "$dir/slurm.conf" <<CONF
# Written by scripts/slurm/local_cluster.sh: a private one-node cluster.
ClusterName=rmpcatch
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
KillWait=5
MinJobAge=3600
InactiveLimit=0
Waittime=0
PlugStackConfig=$dir/plugstack.conf
NodeName=$node NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
CONF
: > "$dir/plugstack.conf"
echo "export SLURM_CONF='$dir/slurm.conf'" > "$dir/env.sh"
export SLURM_CONF="$dir/slurm.conf"

logs="see $dir/log/"
munged --socket="$sock" --key-file="$key" --pid-file="$dir/run/munged.pid" \
       --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" --force \
  || die "munged did not start ($logs munged.log)"
slurmctld -f "$dir/slurm.conf" || die "slurmctld did not start ($logs slurmctld.log)"
slurmd -f "$dir/slurm.conf" -N "$node" || die "slurmd did not start ($logs slurmd.log)"

# Wait (up to 60 s) for the node to be idle.
for _ in $(seq 1 120); do
  state="$(sinfo -h -n "$node" -o '%T' 2>/dev/null || true)"
  case "$state" in idle*) echo "local_cluster: $node idle, $cpus CPUs, slurmctld port $ctld_port (SLURM_CONF=$SLURM_CONF)"; exit 0;; esac
  sleep 0.5
done
die "node $node not idle after 60 s (state '${state:-?}'; $logs)"
