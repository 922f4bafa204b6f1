#!/usr/bin/env bash
# One FSI leg of a pipeline case, as make runs it for out/runs/<case>-<res>/fsirun.done:
#   fsi_leg.sh FSIRUN RUN.yaml OUT_DIR THREADS [fsirun flags...]
# Continues the run in OUT_DIR from its last checkpoint when the folder holds one written for
# the same resolved configuration (`fsirun RUN.yaml --print-config` without its version line:
# comments and key order do not count; its sha256 is kept in OUT_DIR/run_config.sha256);
# otherwise starts the run afresh (--overwrite replaces fsirun's own outputs of an earlier,
# different run). So an interrupted sweep continues where each run stopped when `make sweep`
# is run again, and a run whose configuration changed is run from the start. Exits with
# fsirun's code (2 for a run file it refuses).
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: fsi_leg.sh FSIRUN RUN.yaml OUT_DIR THREADS [fsirun flags...]" >&2
  exit 2
fi
fsirun=$1 run_yaml=$2 out=$3 threads=$4
shift 4
[ -f "$run_yaml" ] || { echo "fsi_leg: $run_yaml: no such run file" >&2; exit 2; }
resolved=$("$fsirun" "$run_yaml" --print-config) || exit $?
sum=$(printf '%s\n' "$resolved" | sed 1d | sha256sum | cut -d' ' -f1)
mkdir -p "$out"
if compgen -G "$out/checkpoints/checkpoint_*.hvc" > /dev/null && [ "$(cat "$out/run_config.sha256" 2> /dev/null)" = "$sum" ]; then
  echo "fsi_leg: $out: continuing from its last checkpoint"
  exec "$fsirun" "$run_yaml" -o "$out" --threads "$threads" --resume "$@"
fi
flag=()
if [ -e "$out/config.yaml" ] || [ -e "$out/series.csv" ] || [ -e "$out/run.log" ] || [ -e "$out/checkpoints" ]; then
  echo "fsi_leg: $out: starting afresh (no checkpoint of this run file)"
  flag=(--overwrite)
fi
echo "$sum" > "$out/run_config.sha256"
exec "$fsirun" "$run_yaml" -o "$out" --threads "$threads" "${flag[@]}" "$@"
