#!/usr/bin/env bash
# A single-node Slurm cluster in a folder, for the cluster tests: munged, slurmctld and slurmd
# of Debian's munge and slurm-wlm packages with a generated configuration, on loopback only,
# run as the calling user.
#   local_slurm.sh start DIR    writes DIR/slurm.conf, starts the three daemons, waits until the
#                               node is idle; prints `export SLURM_CONF=DIR/slurm.conf`
#   local_slurm.sh stop DIR     cancels the jobs left, stops the daemons (the pids in DIR) and
#                               waits until they are gone
# No cgroups: processes are tracked through /proc (proctrack/linuxproc), tasks are not bound
# (task/none), nothing is gathered per job, so it runs where cgroups are not delegated
# (containers, gVisor). No accounting database: finished jobs go to DIR/jobcomp.txt
# (jobcomp/filetxt), which `sacct --completion` reads. A requeued job waits cred_expire
# (LOCAL_SLURM_CRED_EXPIRE, 5 s here, Slurm's default 120 s) before it may start again; the
# scheduler passes come every 2 s (sched_interval) and 1 s (bf_interval) instead of 60 and 30 s.
set -euo pipefail

cmd=${1:-} dir=${2:-}
if [ -z "$cmd" ] || [ -z "$dir" ]; then
  echo "usage: local_slurm.sh start|stop DIR" >&2
  exit 2
fi

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

stop_pidfile() {
  local f=$1 pid
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$pid" 2> /dev/null || true
}

case "$cmd" in
  stop)
    # Jobs first (their processes belong to slurmstepd, not to the daemons), then the daemons.
    if [ -s "$dir/slurmctld.pid" ] && kill -0 "$(cat "$dir/slurmctld.pid")" 2> /dev/null; then
      export SLURM_CONF=$dir/slurm.conf
      scancel --full --quiet -u "$(id -un)" 2> /dev/null || true
      for _ in $(seq 100); do
        [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
        sleep 0.2
      done
    fi
    stop_pidfile "$dir/slurmd.pid"
    stop_pidfile "$dir/slurmctld.pid"
    stop_pidfile "$dir/munge/munged.pid"
    exit 0
    ;;
  start) ;;
  *)
    echo "local_slurm.sh: unknown command $cmd" >&2
    exit 2
    ;;
esac

for exe in munged mungekey slurmctld slurmd sbatch scontrol; do
  command -v "$exe" > /dev/null || PATH=$PATH:/usr/sbin
  command -v "$exe" > /dev/null || { echo "local_slurm.sh: $exe not found (tools/install-deps.sh installs munge and slurm-wlm)" >&2; exit 2; }
done
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
user=$(id -un)
cpus=${LOCAL_SLURM_CPUS:-$(nproc)}
# munged wants its key folder private and, unless --force, every folder above its socket
# traversable by all (DIR may lie in a private temporary folder; only this user connects).
mkdir -p "$dir/munge" "$dir/munge-key" "$dir/state" "$dir/spool" "$dir/log"
chmod 755 "$dir/munge"
chmod 700 "$dir/munge-key"
mungekey --create --keyfile="$dir/munge-key/munge.key" --force
munged --force --key-file="$dir/munge-key/munge.key" --socket="$dir/munge/munge.socket" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge-key/munged.seed"

ctl_port=$(free_port)
d_port=$(free_port)
while [ "$d_port" = "$ctl_port" ]; do d_port=$(free_port); done
cat > "$dir/slurm.conf" << CONF
ClusterName=hvlocal
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$d_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket,cred_expire=${LOCAL_SLURM_CRED_EXPIRE:-5}
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.txt
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
JobRequeue=1
MinJobAge=600
KillWait=5
OverTimeLimit=0
InactiveLimit=0
MessageTimeout=10
SlurmctldTimeout=30
SlurmdTimeout=60
NodeName=hvnode NodeAddr=127.0.0.1 NodeHostname=$(hostname) CPUs=$cpus RealMemory=1024 State=UNKNOWN
PartitionName=debug Nodes=hvnode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF" -N hvnode
for _ in $(seq 300); do
  state=$(sinfo -h -n hvnode -o %t 2> /dev/null || true)
  case "$state" in
    idle*) echo "export SLURM_CONF=$SLURM_CONF"; exit 0 ;;
  esac
  sleep 0.2
done
echo "local_slurm.sh: the node did not become idle in 60 s (state '${state:-?}'); logs in $dir/log" >&2
tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
exit 1
