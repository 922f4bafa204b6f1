#!/usr/bin/env bash
# mk/pipeline.mk with stub stage executables (each logs its call and writes what the real one
# would): the demo runs every stage once, a second `make` runs nothing, touching a valve case
# reruns exactly that case's chain, and `make -j2 sweep` takes two cases through to the report.
set -euo pipefail
src=${HV_SOURCE_ROOT:?}
py=${HV_PYTHON:-/usr/bin/python3}
work=$(mktemp -d /tmp/valvemetrics_pipeline.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/mk" "$work/params" "$work/tools" "$work/stub"
cp "$src/Makefile" "$work/"
cp "$src/mk/pipeline.mk" "$work/mk/"
cp -r "$src/params/valves" "$src/params/fsi" "$src/params/metrics" "$src/params/vessels" "$work/params/"
cp -r "$src/tools/report" "$src/tools/sweep" "$work/tools/"
log="$work/calls.log"
: > "$log"
cat > "$work/stub/valvegen" <<S
#!/usr/bin/env bash
echo "valvegen \$*" >> "$log"; out=\$3; mkdir -p "\$out"; echo "name: x" > "\$out/valve.yaml"
S
cat > "$work/stub/aortagen" <<S
#!/usr/bin/env bash
echo "aortagen \$*" >> "$log"; for a in "\$@"; do [ "\$prev" = "-o" ] && out=\$a; prev=\$a; done
mkdir -p "\$out"; echo "vessel" > "\$out/vessel.yaml"
S
cat > "$work/stub/fsirun" <<S
#!/usr/bin/env bash
if [ "\$2" = "--print-config" ]; then cat "\$1"; exit 0; fi
echo "fsirun \$*" >> "$log"; out=\$3; mkdir -p "\$out"; sleep 1
printf 't_s,P_LV_mmHg,P_Ao_mmHg,P_Wk_mmHg,Q_inlet_ml_per_s,Q_outlet_ml_per_s,Q_valve_ml_per_s\n0.1,1,2,3,4,5,6\n0.2,1,2,3,4,5,6\n' > "\$out/series.csv"
S
cat > "$work/stub/valvemetrics" <<S
#!/usr/bin/env bash
echo "valvemetrics \$*" >> "$log"; out=\$5
printf 'systole:\n  orifice_area_cm2: 1.5\n  mean_gradient_mmHg: 10\n  stroke_volume_ml: 70\ndiastole:\n  leaflet_1:\n    f_over_d: 1.5\n    billow_cm: -0.2\n    effective_height_cm: 0.9\n' > "\$out"
S
chmod +x "$work/stub/"*
vars=(VALVEGEN="$work/stub/valvegen" AORTAGEN="$work/stub/aortagen" FSIRUN="$work/stub/fsirun"
      VALVEMETRICS="$work/stub/valvemetrics" PY="$py")
cd "$work"
count() { grep -c "^$1 " "$log" || true; }

make --no-print-directory pipeline-demo "${vars[@]}" > make1.txt 2>&1 || { cat make1.txt; exit 1; }
for s in valvegen aortagen fsirun valvemetrics; do
  [ "$(count $s)" = 1 ] || { echo "FAIL: $s ran $(count $s) times in the demo"; cat "$log"; exit 1; }
done
grep -q -- "--N 96" "$log" || { echo "FAIL: demo valve not at N=96"; exit 1; }
grep -q "params/metrics/demo.yaml" "$log" || { echo "FAIL: demo metrics config"; exit 1; }
test -s out/report/demo/report.md || { echo "FAIL: no demo report"; exit 1; }
grep -q "## Systole" out/report/demo/report.md && grep -q "## Diastole" out/report/demo/report.md
grep -q "bicuspid_1.57d_N96" out/runs/bicuspid_1.57d-demo.run.yaml

: > "$log"
make --no-print-directory pipeline-demo "${vars[@]}" > make2.txt 2>&1
[ ! -s "$log" ] || { echo "FAIL: second make recomputed:"; cat "$log"; exit 1; }

sleep 1; touch params/valves/bicuspid_1.57d.yaml
make --no-print-directory pipeline-demo "${vars[@]}" > make3.txt 2>&1
for s in valvegen fsirun valvemetrics; do
  [ "$(count $s)" = 1 ] || { echo "FAIL: after touching the case, $s ran $(count $s) times"; cat "$log"; exit 1; }
done
[ "$(count aortagen)" = 0 ] || { echo "FAIL: vessel regenerated"; exit 1; }

: > "$log"
start=$(date +%s)
make --no-print-directory -j2 sweep RES=coarse CASES="bicuspid_1.1d bicuspid_1.8d" "${vars[@]}" > make4.txt 2>&1 \
  || { cat make4.txt; exit 1; }
[ "$(count fsirun)" = 2 ] || { echo "FAIL: sweep ran fsirun $(count fsirun) times"; exit 1; }
grep -q "bicuspid_1.8d_N192" out/runs/bicuspid_1.8d-coarse.run.yaml
# Every valve path of the template case was rewritten to the case's own folder (the structure
# names are valvegen's aortic_no_partition_<N>, the same for every case).
if grep -q "bicuspid_1.57d" out/runs/bicuspid_1.8d-coarse.run.yaml; then
  echo "FAIL: the 1.8d run file still refers to the template case"; exit 1
fi
test -s out/report/report.md && grep -q "bicuspid_1.1d-coarse" out/report/report.md
echo "pipeline make test: ok ($(($(date +%s) - start)) s for the 2-case sweep)"
