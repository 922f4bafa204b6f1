#!/usr/bin/env bash
# The sweep's bookkeeping (mk/pipeline.mk, tools/sweep/) on stub stages: an interrupted
# `make -j2 sweep` continues every run from its last checkpoint when run again (fsirun gets
# --resume, nothing is recomputed), a finished run is never rerun, a run file that changed is
# run afresh (--overwrite), the status line of each case (stopped / running / done / failed /
# waiting) and the time left.
set -euo pipefail
src=${HV_SOURCE_ROOT:?}
py=${HV_PYTHON:-/usr/bin/python3}
work=$(mktemp -d /tmp/sweep_bookkeeping.XXXXXX)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT
mkdir -p "$work/mk" "$work/params" "$work/tools" "$work/stub"
cp "$src/Makefile" "$work/"
cp "$src/mk/pipeline.mk" "$work/mk/"
cp -r "$src/params/valves" "$src/params/fsi" "$src/params/metrics" "$src/params/vessels" "$work/params/"
cp -r "$src/tools/report" "$src/tools/sweep" "$work/tools/"
export STUB_LOG="$work/calls.log"
: > "$STUB_LOG"
cat > "$work/stub/valvegen" << 'S'
#!/usr/bin/env bash
echo "valvegen $*" >> "$STUB_LOG"; out=$3; mkdir -p "$out"; echo "name: x" > "$out/valve.yaml"
S
cat > "$work/stub/aortagen" << 'S'
#!/usr/bin/env bash
echo "aortagen $*" >> "$STUB_LOG"; for a in "$@"; do [ "${prev:-}" = "-o" ] && out=$a; prev=$a; done
mkdir -p "$out"; echo "vessel" > "$out/vessel.yaml"
S
cat > "$work/stub/valvemetrics" << 'S'
#!/usr/bin/env bash
echo "valvemetrics $*" >> "$STUB_LOG"; out=$5
printf 'systole:\n  orifice_area_cm2: 1.5\n  mean_gradient_mmHg: 10\n  stroke_volume_ml: 70\ndiastole:\n  leaflet_1:\n    f_over_d: 1.5\n    billow_cm: -0.2\n    effective_height_cm: 0.9\n' > "$out"
S
cp "$src/tests/sweep/stub_fsirun.sh" "$work/stub/fsirun"
chmod +x "$work/stub/"*
vars=(VALVEGEN="$work/stub/valvegen" AORTAGEN="$work/stub/aortagen" FSIRUN="$work/stub/fsirun"
      VALVEMETRICS="$work/stub/valvemetrics" PY="$py")
cases="bicuspid_1.1d bicuspid_1.8d bicuspid_less_bowl"
cd "$work"
fail() { echo "FAIL: $*"; echo "--- calls:"; cat "$STUB_LOG"; exit 1; }
count() { grep -c -- "$1" "$STUB_LOG" || true; }
status() { make --no-print-directory sweep-status RES=coarse CASES="$cases" PY="$py"; }

# The sweep's list is the eleven paper valves, not the target_* files.
make --no-print-directory pipeline-help PY="$py" > help.txt
grep -q "^cases: bicuspid_1.1d .*bicuspid_less_bowl_height$" help.txt || fail "CASES: $(head -1 help.txt)"
[ "$(head -1 help.txt | wc -w)" = 12 ] || fail "CASES is not the eleven paper valves: $(head -1 help.txt)"
grep -q "target_" <(head -1 help.txt) && fail "target cases in the sweep list"

# 1. An interrupted sweep: every run stops at t = 0.5 s (exit 1, like a killed run). Time
# left: 3 runs x 11 steps at 20 steps/s over 2 jobs = 0.8 s.
STUB_STOP_AT=0.5 make --no-print-directory -k -j2 sweep RES=coarse CASES="$cases" "${vars[@]}" > make1.txt 2>&1 && fail "the interrupted sweep succeeded"
[ "$(count ' -o out/runs/')" = 3 ] || fail "first sweep: $(count ' -o out/runs/') fsirun calls"
grep -q -- "--threads 1" "$STUB_LOG" || fail "FSI_THREADS=1 not passed"
status > status1.txt
cat status1.txt
[ "$(grep -c 'stopped at t = 0.5000 of 1.6 s' status1.txt)" = 3 ] || fail "status after the interruption"
grep -q "3 stopped; time left with 2 job(s): 0 min 01 s" status1.txt || fail "time left: $(tail -1 status1.txt)"

# 2. Run again: each run continues (--resume), the sweep finishes, the report is made.
: > "$STUB_LOG"
make --no-print-directory -j2 sweep RES=coarse CASES="$cases" "${vars[@]}" > make2.txt 2>&1 || { cat make2.txt; fail "second sweep"; }
[ "$(count '--resume')" = 3 ] || fail "the second sweep did not resume every run"
[ "$(count '--overwrite')" = 0 ] || fail "a run was restarted"
[ "$(count valvegen)" = 0 ] || fail "valves regenerated"
for c in $cases; do
  n=$(grep -c . "out/runs/$c-coarse/series.csv")
  [ "$n" = 17 ] || fail "$c: series.csv has $n lines (header + 16 steps expected)"
done
test -s out/report/report.md || fail "no report"
status > status2.txt
[ "$(grep -c 'done, metrics' status2.txt)" = 3 ] || { cat status2.txt; fail "status after the sweep"; }
grep -q "3 done; time left with 2 job(s): 0 min 00 s" status2.txt || fail "$(tail -1 status2.txt)"

# 3. A finished run is never rerun.
: > "$STUB_LOG"
make --no-print-directory -j2 sweep RES=coarse CASES="$cases" "${vars[@]}" > make3.txt 2>&1
[ ! -s "$STUB_LOG" ] || fail "the third sweep ran something"

# 4. A changed run file (here: the template of every run file) starts the runs afresh.
sleep 1
sed -i 's/^  end_time_s: 1.6 /  end_time_s: 0.8 /' params/fsi/coarse.yaml
make --no-print-directory -j2 sweep RES=coarse CASES="bicuspid_1.1d" "${vars[@]}" > make4.txt 2>&1 || { cat make4.txt; fail "rerun"; }
[ "$(count '--overwrite')" = 1 ] || fail "the changed run file did not restart its run"
[ "$(grep -c . out/runs/bicuspid_1.1d-coarse/series.csv)" = 9 ] || fail "restarted run length"

# 5. Running, failed and waiting cases.
STUB_SLEEP=5 "$work/stub/fsirun" out/runs/bicuspid_1.8d-coarse.run.yaml -o out/runs/bicuspid_1.2d-coarse --threads 1 &
sleep 1
STUB_FAIL_CASE=bicuspid_1.3d "$work/stub/fsirun" out/runs/bicuspid_1.8d-coarse.run.yaml -o out/runs/bicuspid_1.3d-coarse --threads 1 || [ $? = 4 ]
make --no-print-directory sweep-status RES=coarse CASES="bicuspid_1.2d bicuspid_1.3d bicuspid_1.4d" PY="$py" > status5.txt
cat status5.txt
grep -q "^bicuspid_1.2d  running at t = 0.0000 of 1.6 s (pid" status5.txt || fail "running"
grep -q "^bicuspid_1.3d  failed at t = 0.2000 s: run guard: CFL 0.6 > cfl_max 0.5" status5.txt || fail "failed"
grep -q "^bicuspid_1.4d  waiting" status5.txt || fail "waiting"
echo "sweep bookkeeping test: ok"
