#!/usr/bin/env bash
# A stand-in for fsirun with the run-folder behaviour the sweep relies on:
#   stub_fsirun.sh RUN.yaml -o DIR --threads N [--resume | --overwrite]
#   stub_fsirun.sh RUN.yaml --print-config
# "steps" of 0.1 s of simulated time up to the run file's time.end_time_s, one series.csv row
# and one checkpoint per step, a progress line in run.log, DIR/.fsirun.lock naming this pid
# while it runs. --resume continues after the last checkpoint. Environment:
#   STUB_LOG       every call is appended here
#   STUB_STOP_AT   stop (exit 1, like a killed run) once t reaches this
#   STUB_FAIL_CASE a run whose folder name contains this ends with a guard error (exit 4)
#   STUB_SLEEP     seconds per step (default 0.05)
set -euo pipefail
if [ "${2:-}" = "--print-config" ]; then
  echo "# stub fsirun $$"  # the version line (differs per call, as a version does per build)
  cat "$1"
  exit 0
fi
run=$1 out=$3
shift 3
resume=0
for a in "$@"; do [ "$a" = "--resume" ] && resume=1; done
echo "fsirun $run -o $out $*" >> "${STUB_LOG:-/dev/null}"
end=$(sed -n 's/^ *end_time_s: *\([0-9.]*\).*/\1/p' "$run" | head -1)
mkdir -p "$out/checkpoints"
echo "pid $$ on $(hostname)" > "$out/.fsirun.lock"
step=0
if [ $resume = 1 ]; then
  last=$(ls "$out/checkpoints" | sort | tail -1)
  step=$((10#${last//[!0-9]/}))
else
  printf 't_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s\n' > "$out/series.csv"
  printf 'time:\n  dt_s: 0.1\n  end_time_s: %s\n' "$end" > "$out/config.yaml"
  : > "$out/run.log"
fi
while :; do
  step=$((step + 1))
  t=$(awk -v s=$step 'BEGIN { printf "%.1f", s * 0.1 }')
  sleep "${STUB_SLEEP:-0.05}"
  echo "$t,1,2,3,4,5,6" >> "$out/series.csv"
  printf '%09d' $step > "$out/checkpoints/checkpoint_$(printf '%09d' $step).hvc"
  echo "[info] fsirun  progress ($step steps), 20.0 steps/s | t $t s" >> "$out/run.log"
  if [ -n "${STUB_FAIL_CASE:-}" ] && [[ "$out" == *"$STUB_FAIL_CASE"* ]] && [ $step -ge 2 ]; then
    echo "[2026-01-01 00:00:00.000] [error] run guard: CFL 0.6 > cfl_max 0.5 at step $step" >> "$out/run.log"
    : > "$out/.fsirun.lock"
    exit 4
  fi
  if awk -v t=$t -v e=$end 'BEGIN { exit !(t + 1e-9 >= e) }'; then break; fi
  if [ -n "${STUB_STOP_AT:-}" ] && awk -v t=$t -v e=$STUB_STOP_AT 'BEGIN { exit !(t + 1e-9 >= e) }'; then
    exit 1
  fi
done
: > "$out/.fsirun.lock"
