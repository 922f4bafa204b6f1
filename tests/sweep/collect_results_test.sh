#!/usr/bin/env bash
# tools/sweep/collect_results.py over two collections: the first collects case A from its run
# folder; then A's run folder is gone (an earlier sitting) and case B has finished: the second
# collection keeps A's metrics and provenance (marked as kept) and adds B; a case with neither is
# listed as missing. Nothing but metrics, report files and provenance is copied.
set -euo pipefail
src=${HV_SOURCE_ROOT:?}
py=${HV_PYTHON:-/usr/bin/python3}
work=$(mktemp -d /tmp/collect_results.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; cat "$work/results/provenance.yaml" 2> /dev/null; exit 1; }
run_folder() {  # a finished run folder of case $1
  local d="$work/runs/$1-coarse"
  mkdir -p "$d/fields"
  printf 'systole:\n  mean_gradient_mmHg: %s\n' "$2" > "$d/metrics.yaml"
  printf '[t] [info] heartvalve 0.1.0+abc - fsirun run.yaml\n[t] [info] 80000 steps in 4000.0 s: x\n' > "$d/run.log"
  echo "sha" > "$d/run_config.sha256"
  echo "big field" > "$d/fields/fields_000001.vti"
}
mkdir -p "$work/report" && echo "# report" > "$work/report/report.md"
run_folder A 11.5
"$py" "$src/tools/sweep/collect_results.py" --res coarse --runs "$work/runs" --report "$work/report" \
  -o "$work/results" A > /dev/null
grep -q "steps_per_s: 20.0" "$work/results/provenance.yaml" || fail "A's provenance"
rm -rf "$work/runs/A-coarse"
run_folder B 7.25
"$py" "$src/tools/sweep/collect_results.py" --res coarse --runs "$work/runs" --report "$work/report" \
  -o "$work/results" A B C > "$work/out.txt"
grep -q "mean_gradient_mmHg: 11.5" "$work/results/cases/A/metrics.yaml" || fail "A's metrics lost"
grep -q "mean_gradient_mmHg: 7.25" "$work/results/cases/B/metrics.yaml" || fail "B's metrics"
"$py" - "$work/results/provenance.yaml" << 'P' || fail "provenance of the second collection"
import sys, yaml
p = yaml.safe_load(open(sys.argv[1]))
assert p["cases"]["A"]["kept_from_earlier_collection"] is True, p
assert p["cases"]["A"]["wall_time_s"] == 4000.0, p
assert "kept_from_earlier_collection" not in p["cases"]["B"], p
assert p["missing"] == ["C"], p
P
grep -q "2 cases" "$work/out.txt" || fail "summary line: $(cat "$work/out.txt")"
[ -z "$(find "$work/results" -name '*.vti')" ] || fail "a field was copied"
echo "collect_results_test: ok"
