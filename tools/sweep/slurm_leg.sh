#!/usr/bin/env bash
# The body of a Slurm FSI job (tools/sweep/slurm_submit.py writes its #SBATCH header):
#   slurm_leg.sh RUN_DIR LEGS_FILE JOB_LOG MAX_LEGS -- COMMAND...
# runs COMMAND (make <run>/fsirun.done, i.e. tools/sweep/fsi_leg.sh) as one leg of the run.
#
# The job is submitted with --requeue --open-mode=append --signal=B:USR1@<margin>. On USR1 (the
# time limit is <margin> s away) COMMAND's process group gets SIGTERM: fsirun writes a
# checkpoint and stops. The job then requeues itself (`scontrol requeue`: the same job id, so
# the metrics job that depends on it keeps waiting) and the next leg's fsi_leg.sh continues the
# run from that checkpoint with --resume, bit-identically for the same thread count (the job's
# --cpus-per-task). USR1 and not TERM: scancel and Slurm's own kill at the limit send TERM, and
# a cancelled job must not requeue. On TERM the run is stopped the same way (checkpoint
# written) but not requeued.
#
# A leg that ends any other way is not requeued: exit 0 when the run is done, else the failure
# (fsirun's exit code when make reports it: 4 a run guard, 2 a bad input) with its reason on
# one line in the job log and in LEGS_FILE. The requeues also stop (as a failure) when two legs
# in a row wrote no new checkpoint (the time limit leaves no time for a step), or after
# MAX_LEGS legs.
#
# LEGS_FILE gets one tab-separated line per event: job, leg, event, UTC time, t (s, the last
# series.csv row), detail; event: start | requeued | done | failed | stopped.
set -uo pipefail
warned=0
termed=0
pid=
stop_child() { [ -n "$pid" ] && kill -TERM -- "-$pid" 2> /dev/null; }
trap 'warned=1; stop_child' USR1
trap 'termed=1; stop_child' TERM

if [ $# -lt 6 ] || [ "$5" != "--" ]; then
  echo "usage: slurm_leg.sh RUN_DIR LEGS_FILE JOB_LOG MAX_LEGS -- COMMAND..." >&2
  exit 2
fi
run_dir=$1 legs=$2 log=$3 max_legs=$4
shift 5
job=${SLURM_JOB_ID:-0}
leg=$((${SLURM_RESTART_COUNT:-0} + 1))

now() { date -u +%FT%TZ; }
# t of the last complete series.csv row ("-" when there is none).
last_t() {
  local t
  t=$(tail -n 1 "$run_dir/series.csv" 2> /dev/null | cut -d, -f1)
  [[ "$t" =~ ^[0-9.eE+-]+$ ]] && echo "$t" || echo "-"
}
newest_checkpoint() {
  local f
  f=$(ls "$run_dir/checkpoints" 2> /dev/null | grep -E '^checkpoint_[0-9]+\.hvc$' | sort | tail -n 1)
  echo "${f:--}"
}
event() {
  mkdir -p "$(dirname "$legs")"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$job" "$leg" "$1" "$(now)" "$(last_t)" "${2:-}" >> "$legs"
  echo "[hv-slurm] job $job leg $leg: $1 at $(now), t = $(last_t) s${2:+: $2}"
}

log_offset=$(stat -c %s "$log" 2> /dev/null || echo 0)
ck_before=$(newest_checkpoint)
event start "on $(hostname), ${SLURM_CPUS_PER_TASK:-?} cpus, checkpoint $ck_before"

# setsid: COMMAND leads its own process group, so one kill reaches make, fsi_leg.sh and fsirun.
setsid "$@" &
pid=$!
rc=0
while :; do
  wait "$pid"
  rc=$?
  # wait returns early (128 + signal) when a trapped signal arrives: keep waiting for the exit.
  [ "$rc" -gt 128 ] && kill -0 "$pid" 2> /dev/null && continue
  break
done
wait "$pid" 2> /dev/null
again=$?
[ "$again" != 127 ] && rc=$again  # the exit status, if the child ended while the trap ran

if [ "$rc" = 0 ]; then
  event done
  exit 0
fi

# The failure's reason, from what this leg wrote to the job log: the tool's one-line message
# ("fsirun: run stopped: ...") and make's "Error N" (the recipe's exit code).
segment=$(tail -c +$((log_offset + 1)) "$log" 2> /dev/null | grep -a -v '^\[hv-slurm\]')
message=$(printf '%s\n' "$segment" | grep -a -E '^[a-z_]+: (error|run stopped|not converged|failure): ' | tail -n 1)
code=$(printf '%s\n' "$segment" | sed -n 's/.*\*\*\* \[.*\] Error \([0-9][0-9]*\).*/\1/p' | tail -n 1)
if [ -z "$message" ]; then
  message=$(grep -a '] \[error\] ' "$run_dir/run.log" 2> /dev/null | tail -n 1 | sed 's/.*\] \[error\] //')
fi

if [ "$warned" = 1 ] && [ "$termed" = 0 ]; then
  ck_after=$(newest_checkpoint)
  note="checkpoint $ck_after"
  if [ "$ck_after" = "$ck_before" ]; then
    # A leg can be signalled during the run's start-up; twice in a row means the time limit
    # leaves no time for a step.
    prev=$(awk -F'\t' -v j="$job" -v l=$((leg - 1)) '$1 == j && $2 == l && $3 == "requeued" { d = $6 } END { print d }' "$legs" 2> /dev/null)
    if [[ "$prev" == "no new checkpoint"* ]]; then
      event failed "no new checkpoint in legs $((leg - 1)) and $leg (newest: $ck_after): the time limit leaves no time for a step; not requeued"
      exit 1
    fi
    note="no new checkpoint in this leg (newest: $ck_after)"
  fi
  if [ "$leg" -ge "$max_legs" ]; then
    event failed "leg $leg of at most $max_legs (slurm.yaml max_legs) stopped at the time limit; not requeued"
    exit 1
  fi
  # The requeue ends this job with SIGTERM to its processes: recorded first, and ignored, since
  # a trap that runs while bash parses a command substitution garbles the script.
  event requeued "$note; leg $((leg + 1)) continues from it"
  trap '' TERM USR1
  if out=$(scontrol requeue "$job" 2>&1); then
    exit 0
  fi
  event failed "scontrol requeue refused: $out"
  exit 1
fi
if [ "$termed" = 1 ]; then
  event stopped "SIGTERM (cancelled, or the time limit reached before the warning); not requeued; checkpoint $(newest_checkpoint)"
  exit 143
fi
status=${code:-$rc}
event failed "exit $status${message:+: $message}"
exit "$status"
