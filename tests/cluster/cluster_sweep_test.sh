#!/usr/bin/env bash
# The sweep on a real Slurm: a single-node cluster on this machine (tests/cluster/local_slurm.sh:
# munged, slurmctld, slurmd on loopback, stopped at the end) runs `make sweep SCHEDULER=slurm`
# of three cases on the tiny aortic box of tests/fsirun_case (16 x 16 x 32 cells, no valve; the
# real aortagen and fsirun, stub valvegen and valvemetrics, the real report):
#   - the FSI jobs have a 1 min time limit and ask for SIGUSR1 20 s before it; each good run
#     is sized (from a calibration run) to need about 30 s of one core, longer than a leg, so
#     its job is signalled, checkpoints, requeues itself and resumes at least once;
#   - both good runs' series.csv equal an uninterrupted run's (same run file, same thread
#     count, run here outside Slurm) byte for byte; their metrics jobs and the report job run;
#   - the third case's LV pressure rises to 20000 mmHg at t = 0.2 s: its fsirun stops on the
#     CFL guard (exit 4) after writing checkpoints; the job is not requeued, its metrics job is
#     cancelled, and the guard's message is in the job log, the legs file and sweep-status.
# HV_KEEP=1 keeps the work folder.
set -euo pipefail
src=${HV_SOURCE_ROOT:?} bin=${HV_BINARY_ROOT:?}
py=${HV_PYTHON:-/usr/bin/python3}
work=$(mktemp -d /tmp/hv_cluster_sweep.XXXXXX)
cluster=$work/slurm
ref_pid=
cleanup() {
  [ -n "$ref_pid" ] && kill "$ref_pid" 2> /dev/null
  bash "$src/tests/cluster/local_slurm.sh" stop "$cluster" > /dev/null 2>&1 || true
  if [ "${HV_KEEP:-0}" = 1 ]; then echo "work folder kept: $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
t_start=$(date +%s)
elapsed() { echo "$(($(date +%s) - t_start)) s"; }
fail() {
  echo "FAIL: $*"
  for f in "$work"/repo/out/slurm/tiny/*.log "$work"/repo/out/slurm/tiny/*.tsv "$work/status.log"; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 40 "$f"; }
  done
  echo "--- slurmctld.log"; tail -n 30 "$cluster/log/slurmctld.log" 2> /dev/null || true
  exit 1
}

# 1. The repository's pipeline files, stub valvegen/valvemetrics, the tiny resolution.
repo=$work/repo
mkdir -p "$repo/mk" "$repo/params/fsi" "$repo/params/vessels" "$repo/tools" "$repo/stub" "$repo/lv"
cp "$src/Makefile" "$repo/"
cp "$src"/mk/*.mk "$repo/mk/"
cp -r "$src/params/valves" "$src/params/metrics" "$src/params/cluster" "$repo/params/"
cp "$src/params/vessels/idealized_straight.yaml" "$repo/params/vessels/"
cp -r "$src/tools/report" "$src/tools/sweep" "$repo/tools/"
cat > "$repo/stub/valvegen" << 'S'
#!/usr/bin/env bash
out=$3; mkdir -p "$out"; echo "name: stub" > "$out/valve.yaml"
S
cat > "$repo/stub/valvemetrics" << 'S'
#!/usr/bin/env bash
out=$5
printf 'systole:\n  orifice_area_cm2: 1.5\n  mean_gradient_mmHg: 10\n  stroke_volume_ml: 70\ndiastole:\n  leaflet_1:\n    f_over_d: 1.5\n    billow_cm: -0.2\n    effective_height_cm: 0.9\n' > "$out"
S
chmod +x "$repo/stub/"*
printf 't_s,P_mmHg\n0,0\n0.4,5\n0.6,30\n' > "$repo/lv/bicuspid_1.1d.csv"
cp "$repo/lv/bicuspid_1.1d.csv" "$repo/lv/bicuspid_1.8d.csv"
printf 't_s,P_mmHg\n0,2\n0.15,2\n0.2,20000\n0.6,20000\n0.7,2\n' > "$repo/lv/bicuspid_1.3d.csv"
# The run file template (its case name bicuspid_1.57d is replaced by each case's: the LV table).
template() {  # VESSEL_DIR STEPS LV_TABLE
  cat << EOF
box: {lo_cm: [0, 0, 0], cells: [16, 16, 32], h_cm: 0.4}
faces:
  x_lo: {kind: traction, pressure_mmHg: 0}
  x_hi: {kind: velocity, normal_velocity_cm_per_s: 0}
  y_lo: {kind: traction, pressure_mmHg: 0}
  y_hi: {kind: velocity, normal_velocity_cm_per_s: 0}
  z_lo: {kind: mixed, openings: [{name: inlet, pressure_mmHg: 0, ring_file: $1/aorta_inlet.vertex}]}
  z_hi: {kind: mixed, openings: [{name: outlet, pressure_mmHg: 0, ring_file: $1/aorta_outlet.vertex}]}
fluid: {rho_g_per_cm3: 1.0, mu_poise: 0.04, convection: upwind_biased3}
time: {dt_s: 1.0e-4, steps: $2, output_every_steps: 0}
checkpoint: {interval_steps: 200, keep: 3}
guards: {cfl_max: 0.9}
circulation: {cycle_s: 0.8, series_interval_steps: 1, lv_pressure: {source: table, table_csv: $3}}
vessel: {manifest: $1/vessel.yaml, mask: flood_fill}
EOF
}

# 2. Calibration: steps per second of one fsirun here, now; each good run gets about 30 s.
mkdir -p "$work/calib"
"$bin/tools/aortagen/aortagen" "$repo/params/vessels/idealized_straight.yaml" -o "$work/calib/vessel" > "$work/calib/aortagen.log" 2>&1 ||
  fail "aortagen: $(tail -1 "$work/calib/aortagen.log")"
template vessel 2000 "$repo/lv/bicuspid_1.1d.csv" > "$work/calib/run.yaml"
c0=$(date +%s.%N)
"$bin/fsirun/fsirun" "$work/calib/run.yaml" -o "$work/calib/out" --threads 1 > "$work/calib/fsirun.log" 2>&1 ||
  fail "calibration run: $(tail -1 "$work/calib/fsirun.log")"
c1=$(date +%s.%N)
steps=$(awk -v a="$c0" -v b="$c1" 'BEGIN { s = int(2000 / (b - a) * 30 / 200) * 200; if (s < 20000) s = 20000; print s }')
echo "calibration: 2000 steps in $(awk -v a="$c0" -v b="$c1" 'BEGIN { printf "%.2f", b - a }') s; good runs: $steps steps"
template ../vessels/idealized_straight "$steps" ../../lv/bicuspid_1.57d.csv > "$repo/params/fsi/tiny.yaml"
cat > "$work/slurm-test.yaml" << 'EOF'
signal_margin_s: 20
max_legs: 20
stages:
  vessel: {time: "5", cpus: 1, mem: 100M}
  valve: {time: "5", cpus: 1, mem: 100M}
  fsi: {time: "1", cpus: 1, mem: 200M}
  metrics: {time: "5", cpus: 1, mem: 100M}
  report: {time: "5", cpus: 1, mem: 200M}
EOF

# 3. The cluster (four job slots: the three FSI jobs run side by side).
LOCAL_SLURM_CPUS=4 bash "$src/tests/cluster/local_slurm.sh" start "$cluster" > "$work/cluster.txt" || fail "the cluster did not start"
export SLURM_CONF=$cluster/slurm.conf
echo "cluster up ($(elapsed))"

cases="bicuspid_1.1d bicuspid_1.8d bicuspid_1.3d"
vars=(RES=tiny "CASES=$cases" "ALL_RES=demo coarse paper tiny" VALVE_N_tiny=96 VESSEL_tiny=idealized_straight
      METRICS_CONFIG_tiny=params/metrics/demo.yaml VALVEGEN=stub/valvegen VALVEMETRICS=stub/valvemetrics
      "AORTAGEN=$bin/tools/aortagen/aortagen" "FSIRUN=$bin/fsirun/fsirun" "PY=$py"
      "SLURM_CONFIG=$work/slurm-test.yaml")
cd "$repo"
make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" > "$work/submit.txt" 2>&1 || { cat "$work/submit.txt"; fail "make sweep SCHEDULER=slurm"; }
cat "$work/submit.txt"
for stage in "vessel" "valve bicuspid_1.1d" "fsi bicuspid_1.1d" "metrics bicuspid_1.1d" "fsi bicuspid_1.3d" "report"; do
  grep -q "^$stage: job [0-9][0-9]*" "$work/submit.txt" || fail "no job id printed for '$stage'"
done
[ "$(grep -c ': job [0-9]' "$work/submit.txt")" = 11 ] || fail "expected 11 jobs (vessel, 3 x valve/fsi/metrics, report)"
job_of() { sed -n "s/^$1: job \([0-9]*\).*/\1/p" "$work/submit.txt"; }

# 4. The uninterrupted run (here, outside Slurm) once the vessel job has made the vessel.
for _ in $(seq 120); do [ -s out/vessels/idealized_straight/vessel.yaml ] && break; sleep 0.5; done
[ -s out/vessels/idealized_straight/vessel.yaml ] || fail "the vessel job made no vessel"
for _ in $(seq 120); do [ -s out/runs/bicuspid_1.1d-tiny.run.yaml ] && break; sleep 0.5; done
[ -s out/runs/bicuspid_1.1d-tiny.run.yaml ] || fail "the FSI job made no run file"
cp out/runs/bicuspid_1.1d-tiny.run.yaml out/runs/reference-tiny.run.yaml
"$bin/fsirun/fsirun" out/runs/reference-tiny.run.yaml -o "$work/reference" --threads 1 > "$work/reference.log" 2>&1 &
ref_pid=$!

# 5. Wait for the queue to empty (sweep-status every 3 s into status.log).
: > "$work/status.log"
deadline=$(($(date +%s) + 420))
while :; do
  { echo "--- $(elapsed)"; make --no-print-directory sweep-status SCHEDULER=slurm "${vars[@]}"; } >> "$work/status.log" 2>&1
  [ -z "$(squeue -h -o %i)" ] && break
  [ "$(date +%s)" -lt "$deadline" ] || fail "jobs still queued after 420 s: $(squeue -h -o '%i %j %T')"
  sleep 3
done
echo "queue empty ($(elapsed))"
wait "$ref_pid" || fail "the uninterrupted run failed: $(tail -1 "$work/reference.log")"
ref_pid=

# 6. Every job's end state (Slurm's completion log: one record per leg of a requeued job).
state_of() { sacct --completion -n -P -j "$1" -o State | tail -n 1; }
for c in bicuspid_1.1d bicuspid_1.8d; do
  for s in valve fsi metrics; do
    [ "$(state_of "$(job_of "$s $c")")" = COMPLETED ] || fail "$s job of $c: $(state_of "$(job_of "$s $c")")"
  done
done
[ "$(state_of "$(job_of vessel)")" = COMPLETED ] || fail "vessel job: $(state_of "$(job_of vessel)")"
[ "$(state_of "$(job_of report)")" = COMPLETED ] || fail "report job: $(state_of "$(job_of report)")"
[ "$(state_of "$(job_of "fsi bicuspid_1.3d")")" = FAILED ] || fail "failing FSI job: $(state_of "$(job_of "fsi bicuspid_1.3d")")"
[ "$(state_of "$(job_of "metrics bicuspid_1.3d")")" = CANCELLED ] || fail "metrics job after the failed run: $(state_of "$(job_of "metrics bicuspid_1.3d")")"

# 7. The good runs: requeued at least once, resumed, bit-identical to the uninterrupted run.
legs_dir=out/slurm/tiny
for c in bicuspid_1.1d bicuspid_1.8d; do
  legs=$legs_dir/$c.fsi.legs.tsv
  n_req=$(awk -F'\t' '$3 == "requeued"' "$legs" | wc -l)
  [ "$n_req" -ge 1 ] || fail "$c: the FSI job was not requeued (the run took less than a leg?)"
  [ "$(awk -F'\t' '$3 == "start"' "$legs" | wc -l)" = $((n_req + 1)) ] || fail "$c: legs started != requeues + 1"
  [ "$(tail -n 1 "$legs" | cut -f3)" = done ] || fail "$c: the last leg did not finish the run"
  restarts=$(sacct --completion -n -P -j "$(job_of "fsi $c")" -o State | wc -l)
  [ "$restarts" = $((n_req + 1)) ] || fail "$c: sacct has $restarts records of the FSI job, expected $((n_req + 1))"
  [ "$(grep -c 'continuing from its last checkpoint' "$legs_dir/$c.fsi.log")" = "$n_req" ] || fail "$c: not every later leg resumed"
  cmp "out/runs/$c-tiny/series.csv" "$work/reference/series.csv" || fail "$c: series.csv differs from the uninterrupted run"
  [ "$(grep -c . "out/runs/$c-tiny/series.csv")" = $((steps + 1)) ] || fail "$c: series.csv rows"
  test -f "out/runs/$c-tiny/fsirun.done" -a -f "out/runs/$c-tiny/metrics.yaml" || fail "$c: fsirun.done / metrics.yaml"
  echo "$c: $((n_req + 1)) legs; series.csv ($steps rows) equals the uninterrupted run's byte for byte:"
  cut -f2-6 "$legs" | sed 's/^/    /'
done

# 8. The failing case: not requeued, its reason in the job log, the legs file and the status.
legs=$legs_dir/bicuspid_1.3d.fsi.legs.tsv
[ "$(cut -f3 "$legs" | tr '\n' ' ')" = "start failed " ] || fail "failing case legs: $(cut -f3 "$legs" | tr '\n' ' ')"
grep -q "failed.*exit 4: fsirun: run stopped: run guard: CFL" "$legs" || fail "failing case reason: $(tail -1 "$legs")"
grep -q "fsirun: run stopped: run guard: CFL" "$legs_dir/bicuspid_1.3d.fsi.log" || fail "the guard message is not in the job log"
ls out/runs/bicuspid_1.3d-tiny/checkpoints/checkpoint_*.hvc > /dev/null 2>&1 || fail "the failing run wrote no checkpoint before its guard"
make --no-print-directory sweep-status SCHEDULER=slurm "${vars[@]}" > "$work/final_status.txt" 2>&1
cat "$work/final_status.txt"
grep -q "^bicuspid_1.1d  done, metrics" "$work/final_status.txt" || fail "status of bicuspid_1.1d"
grep -q "^bicuspid_1.8d  done, metrics" "$work/final_status.txt" || fail "status of bicuspid_1.8d"
grep -q "^bicuspid_1.3d  failed: leg 1 at t = 0\.[0-9]* s: exit 4: fsirun: run stopped: run guard: CFL" "$work/final_status.txt" ||
  fail "status of the failing case"
grep -q "2 done, 1 failed" "$work/final_status.txt" || fail "status summary"
grep -q "running leg 1 at t = " "$work/status.log" || fail "sweep-status never showed a running leg"
grep -q "bicuspid_1.1d" out/report/report.md && grep -q "bicuspid_1.8d" out/report/report.md || fail "the report lacks a case"
echo "cluster sweep test: ok ($(elapsed))"
