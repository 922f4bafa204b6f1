#!/usr/bin/env bash
# The Slurm tools on stand-ins for sbatch/squeue/scontrol/sacct (the real cluster is
# tests/cluster/): mk/slurm.mk + tools/sweep/slurm_submit.py (settings validated, job scripts,
# dependencies, up-to-date targets and queued jobs not submitted again, --dry-run writes
# nothing), tools/sweep/slurm_leg.sh (USR1 -> TERM to the run -> requeue; a failure or a TERM
# is not requeued; two legs without a new checkpoint stop), tools/sweep/slurm_status.py.
set -euo pipefail
src=${HV_SOURCE_ROOT:?}
py=${HV_PYTHON:-/usr/bin/python3}
work=$(mktemp -d /tmp/slurm_tools.XXXXXX)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
repo=$work/repo
mkdir -p "$repo/mk" "$repo/params" "$repo/tools" "$repo/stub" "$work/bin"
cp "$src/Makefile" "$repo/"
cp "$src"/mk/*.mk "$repo/mk/"
cp -r "$src/params/valves" "$src/params/fsi" "$src/params/metrics" "$src/params/vessels" "$src/params/cluster" "$repo/params/"
cp -r "$src/tools/sweep" "$src/tools/report" "$repo/tools/"
for s in valvegen aortagen fsirun valvemetrics; do printf '#!/bin/sh\nexit 0\n' > "$repo/stub/$s"; done
chmod +x "$repo/stub/"*

# Stand-ins: sbatch numbers the jobs from 100 and logs its arguments; squeue/sacct answer from
# $work/queue ("id|state|reason|exit" lines); scontrol logs its arguments.
export FAKE=$work
cat > "$work/bin/sbatch" << 'S'
#!/usr/bin/env bash
n=$(cat "$FAKE/next" 2> /dev/null || echo 100); echo $((n + 1)) > "$FAKE/next"
echo "$n $*" >> "$FAKE/sbatch.log"; echo "$n"
S
cat > "$work/bin/squeue" << 'S'
#!/usr/bin/env bash
ids=; for a in "$@"; do [ "${prev:-}" = -j ] && ids=$a; prev=$a; done
[ -f "$FAKE/queue" ] || exit 0
while IFS='|' read -r i st r e; do
  case ",$ids," in *",$i,"*) echo "$i|$st|$r";; esac
done < "$FAKE/queue"
S
cat > "$work/bin/sacct" << 'S'
#!/usr/bin/env bash
[ "$1" = -X ] && { echo "Slurm accounting storage is disabled" >&2; exit 1; }
ids=; for a in "$@"; do [ "${prev:-}" = -j ] && ids=$a; prev=$a; done
[ -f "$FAKE/done" ] || exit 0
while IFS='|' read -r i st e; do
  case ",$ids," in *",$i,"*) echo "$i|$st|$e";; esac
done < "$FAKE/done"
S
cat > "$work/bin/scontrol" << 'S'
#!/usr/bin/env bash
echo "scontrol $*" >> "$FAKE/scontrol.log"; [ -z "${SCONTROL_FAIL:-}" ] || { echo "$SCONTROL_FAIL" >&2; exit 1; }
S
chmod +x "$work/bin/"*
export PATH=$work/bin:$PATH
cd "$repo"
vars=(RES=coarse "CASES=bicuspid_1.1d bicuspid_1.8d" VALVEGEN=stub/valvegen AORTAGEN=stub/aortagen FSIRUN=stub/fsirun
      VALVEMETRICS=stub/valvemetrics "PY=$py")

# 1. Bad settings: one line naming the file/key (and make's own "*** ... Error 2", spelt
# "make[1]: ***" when the test itself runs under make, as in `make test`), exit 2, nothing
# written or submitted.
lines() { printf '%s\n' "$1" | grep -Ev '^make(\[[0-9]+\])?: \*\*\* ' | grep -c .; }
printf 'partition: main\nstages:\n  fsi: {time: "04:00:00", cpus: 2, memory: 8G}\n' > bad.yaml
set +e
out=$(make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" SLURM_CONFIG=bad.yaml 2>&1); rc=$?
set -e
[ "$rc" = 2 ] || fail "bad key: exit $rc ($out)"
[ "$(lines "$out")" = 1 ] || fail "bad key: more than one line: $out"
[[ "$(head -1 <<< "$out")" == "slurm_submit: bad.yaml:3:36: stages.fsi.memory: unknown key (expected time, cpus, mem)" ]] || fail "bad key message: $out"
for bad in "SLURM_TIME=4h" "SLURM_CPUS=0" "SLURM_MEM=lots" "SLURM_SIGNAL_MARGIN_S=14400" "SLURM_PARTITION=a b" "SCHEDULER=pbs"; do
  set +e
  out=$(make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" "$bad" 2>&1); rc=$?
  set -e
  [ "$rc" = 2 ] || fail "$bad: exit $rc ($out)"
  [ "$(lines "$out")" = 1 ] || fail "$bad: not one line: $out"
done
[ ! -e out ] && [ ! -e "$work/sbatch.log" ] || fail "a bad setting wrote or submitted something"

# 2. --dry-run (DRY_RUN=1): the scripts, nothing written or submitted.
make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" DRY_RUN=1 SLURM_PARTITION=long SLURM_CPUS=4 \
  SLURM_TIME=2-00:00:00 SLURM_SET="metrics.mem=2G extra_sbatch_args=--constraint=avx2" > dry.txt
[ ! -e out ] && [ ! -e "$work/sbatch.log" ] || fail "--dry-run wrote or submitted something"
[ "$(grep -c '^### ' dry.txt)" = 8 ] || fail "dry run: $(grep -c '^### ' dry.txt) jobs, expected 8"
grep -q "^### fsi bicuspid_1.8d: sbatch --parsable '--dependency=afterok:<valve:bicuspid_1.8d>' --kill-on-invalid-dep=yes" dry.txt || fail "fsi dependency"
grep -q "^### report: sbatch --parsable '--dependency=afterany:<metrics:bicuspid_1.1d>:<metrics:bicuspid_1.8d>'" dry.txt || fail "report dependency"
awk '/^### fsi bicuspid_1.1d/,/^exec/' dry.txt > fsi.txt
for l in "--partition=long" "--cpus-per-task=4" "--time=2-00:00:00" "--mem=16G" "--requeue" "--signal=B:USR1@300" \
         "--open-mode=append" "--constraint=avx2"; do
  grep -q -- "^#SBATCH $l$" fsi.txt || fail "fsi job lacks #SBATCH $l"
done
grep -q "tools/sweep/slurm_leg.sh .*out/runs/bicuspid_1.1d-coarse .* 100 -- make .* out/runs/bicuspid_1.1d-coarse/fsirun.done RES=coarse .*FSIRUN=stub/fsirun.* FSI_THREADS=4$" fsi.txt ||
  fail "fsi job command: $(grep ^exec fsi.txt)"
grep -q -- "^#SBATCH --mem=2G$" <(awk '/^### metrics bicuspid_1.1d/,/^exec/' dry.txt) || fail "metrics.mem"
grep -q "SCHEDULER\|DRY_RUN" <(grep ^exec dry.txt) && fail "scheduler variables passed to the jobs"

# make fsi CASE=... SCHEDULER=slurm: one case's vessel, valve and FSI jobs, no metrics or report.
make --no-print-directory fsi SCHEDULER=slurm CASE=bicuspid_1.8d "${vars[@]}" DRY_RUN=1 > dry_fsi.txt
[ "$(grep '^### ' dry_fsi.txt | cut -d: -f1 | tr '\n' ' ')" = "### vessel ### valve bicuspid_1.8d ### fsi bicuspid_1.8d " ] ||
  fail "make fsi SCHEDULER=slurm: $(grep '^### ' dry_fsi.txt | cut -d: -f1 | tr '\n' ' ')"

# 3. Submit: ids, dependencies, jobs.tsv.
make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" > sub1.txt || { cat sub1.txt; fail "submit"; }
cat sub1.txt
grep -q "^vessel: job 100$" sub1.txt && grep -q "^valve bicuspid_1.1d: job 101 after 100$" sub1.txt &&
  grep -q "^fsi bicuspid_1.1d: job 102 after 101$" sub1.txt && grep -q "^metrics bicuspid_1.8d: job 106 after 105$" sub1.txt &&
  grep -q "^report: job 107 after 103, 106$" sub1.txt || fail "job ids and dependencies"
grep -q "^102 --parsable --dependency=afterok:101 --kill-on-invalid-dep=yes .*/out/slurm/coarse/bicuspid_1.1d.fsi.sbatch$" "$work/sbatch.log" || fail "sbatch call"
grep -q "^#SBATCH --signal=B:USR1@300$" out/slurm/coarse/bicuspid_1.1d.fsi.sbatch || fail "script file"
[ "$(grep -c . out/slurm/coarse/jobs.tsv)" = 9 ] || fail "jobs.tsv rows"

# 4. Submitting again while the jobs are queued submits nothing new for them; a target made
# meanwhile (a valve) is not submitted either.
printf '100|COMPLETED|None|\n101|COMPLETED|None|\n102|RUNNING|None|\n103|PENDING|Dependency|\n104|FAILED|NonZeroExitCode|\n105|CANCELLED|DependencyNeverSatisfied|\n106|CANCELLED|DependencyNeverSatisfied|\n' > "$work/queue"
mkdir -p out/vessels/idealized_bent out/valves/bicuspid_1.1d_N192 out/valves/bicuspid_1.8d_N192
touch out/vessels/idealized_bent/vessel.yaml out/valves/bicuspid_1.1d_N192/valve.yaml out/valves/bicuspid_1.8d_N192/valve.yaml
: > "$work/sbatch.log"
make --no-print-directory sweep SCHEDULER=slurm "${vars[@]}" > sub2.txt || { cat sub2.txt; fail "second submit"; }
cat sub2.txt
grep -q "^fsi bicuspid_1.1d: job 102 still in the queue (RUNNING): kept$" sub2.txt || fail "running job not kept"
grep -q "^metrics bicuspid_1.1d: job 103 still in the queue (PENDING): kept$" sub2.txt || fail "pending job not kept"
grep -q "^fsi bicuspid_1.8d: job 108$" sub2.txt || fail "fsi of the up-to-date valve: $(grep 'fsi bicuspid_1.8d' sub2.txt)"
grep -q "^report: job 110 after 103, 109$" sub2.txt || fail "report after the kept and the new metrics job"
grep -q -E "^(vessel|valve)" sub2.txt && fail "an up-to-date target was submitted"
[ "$(grep -c . "$work/sbatch.log")" = 3 ] || fail "second submission: $(cat "$work/sbatch.log")"

# 5. sweep-status from squeue, sacct --completion (accounting disabled), legs and run folders.
make --no-print-directory out/runs/bicuspid_1.1d-coarse.run.yaml out/runs/bicuspid_1.8d-coarse.run.yaml "${vars[@]}" > /dev/null
mkdir -p out/runs/bicuspid_1.1d-coarse
printf 't_s,P_LV_mmHg\n0.0001,1\n0.4321,2\n' > out/runs/bicuspid_1.1d-coarse/series.csv
printf '102\t1\tstart\t2026-01-01T00:00:00Z\t-\ton n1\n102\t1\trequeued\t2026-01-01T04:00:00Z\t0.3\tcheckpoint c\n102\t2\tstart\t2026-01-01T04:01:00Z\t0.3\ton n2\n' > out/slurm/coarse/bicuspid_1.1d.fsi.legs.tsv
printf '108|PENDING|Resources|\n' >> "$work/queue"
make --no-print-directory sweep-status SCHEDULER=slurm "${vars[@]}" > st1.txt
cat st1.txt
grep -q "^bicuspid_1.1d  running leg 2 at t = 0.4321 of 1.6 s (job 102)$" st1.txt || fail "running leg"
grep -q "^bicuspid_1.8d  queued: fsi job 108 (Resources)$" st1.txt || fail "queued"
sed -i 's/^102|RUNNING|None|$/102|PENDING|BeginTime|/' "$work/queue"
printf '102\t2\trequeued\t2026-01-01T08:01:00Z\t0.8\tcheckpoint d\n' >> out/slurm/coarse/bicuspid_1.1d.fsi.legs.tsv
make --no-print-directory sweep-status SCHEDULER=slurm "${vars[@]}" > st2.txt
grep -q "^bicuspid_1.1d  queued for leg 3 (requeued at t = 0.8000 of 1.6 s; job 102, BeginTime)$" st2.txt || fail "requeued: $(head -1 st2.txt)"
# Slurm has forgotten the jobs; the completion log and the legs file remain.
: > "$work/queue"
printf '102|PENDING|0:0\n102|FAILED|4:0\n108|FAILED|2:0\n' > "$work/done"
printf '102\t3\tstart\t2026-01-01T08:02:00Z\t0.8\ton n1\n102\t3\tfailed\t2026-01-01T08:09:00Z\t0.9132\texit 4: fsirun: run stopped: run guard: CFL 0.6 > cfl_max 0.5\n' >> out/slurm/coarse/bicuspid_1.1d.fsi.legs.tsv
printf 'make: *** [mk/pipeline.mk:1: out/runs/bicuspid_1.8d-coarse/fsirun.done] Error 2\nfsirun: error: x.yaml:3:4: box.cells: needs 3 numbers\n' > out/slurm/coarse/bicuspid_1.8d.fsi.log
make --no-print-directory sweep-status SCHEDULER=slurm "${vars[@]}" > st3.txt
cat st3.txt
grep -q "^bicuspid_1.1d  failed: leg 3 at t = 0.9132 s: exit 4: fsirun: run stopped: run guard: CFL 0.6 > cfl_max 0.5 (job 102 FAILED, log out/slurm/coarse/bicuspid_1.1d.fsi.log)$" st3.txt || fail "failed leg"
grep -q "^bicuspid_1.8d  failed: fsi job 108 FAILED, exit 2:0: fsirun: error: x.yaml:3:4: box.cells: needs 3 numbers (log out/slurm/coarse/bicuspid_1.8d.fsi.log)$" st3.txt || fail "failed job"
grep -q "on Slurm: 2 failed$" st3.txt || fail "summary"

# 6. slurm_leg.sh: a run that checkpoints on SIGTERM and exits 143, or fails with a guard.
cat > stub/run.sh << 'S'
#!/usr/bin/env bash
# run.sh DIR MODE: MODE loop (until TERM: checkpoint, exit 143) | guard (exit 4) | done
dir=$1; mkdir -p "$dir/checkpoints"; n=$(ls "$dir/checkpoints" | wc -l)
trap 'touch "$dir/checkpoints/checkpoint_$(printf %09d $((n + 1))).hvc"; echo "1.5,0" >> "$dir/series.csv"; exit 143' TERM
case $2 in
  guard) echo "fsirun: run stopped: run guard: CFL 2 > cfl_max 0.5"; echo "make: *** [x] Error 4"; exit 2 ;;
  done) exit 0 ;;
esac
while :; do sleep 0.1; done
S
chmod +x stub/run.sh
leg() {  # MODE [signal] -> exit code of slurm_leg.sh
  : > legs.log
  SLURM_JOB_ID=7 SLURM_RESTART_COUNT=${RESTART:-0} bash tools/sweep/slurm_leg.sh rd legs.tsv legs.log 5 -- stub/run.sh rd "$1" >> legs.log 2>&1 &
  local p=$!
  if [ -n "${2:-}" ]; then sleep 1; kill -"$2" "$p"; fi
  wait "$p"
}
rm -f "$work/scontrol.log"
set +e; leg loop USR1; rc=$?; set -e
[ "$rc" = 0 ] || fail "USR1 leg: exit $rc"
[ "$(cat "$work/scontrol.log")" = "scontrol requeue 7" ] || fail "USR1 leg: no requeue"
[ "$(tail -n 1 legs.tsv | cut -f2,3,5)" = "$(printf '1\trequeued\t1.5')" ] || fail "USR1 leg: $(tail -n 1 legs.tsv)"
rm -f "$work/scontrol.log"
set +e; RESTART=1 leg guard; rc=$?; set -e
[ "$rc" = 4 ] || fail "guard leg: exit $rc"
[ ! -e "$work/scontrol.log" ] || fail "guard leg requeued"
[ "$(tail -n 1 legs.tsv | cut -f2,3,6)" = "$(printf '2\tfailed\texit 4: fsirun: run stopped: run guard: CFL 2 > cfl_max 0.5')" ] || fail "guard leg: $(tail -n 1 legs.tsv)"
grep -q "^\[hv-slurm\] job 7 leg 2: failed at .*exit 4: fsirun: run stopped" legs.log || fail "guard reason not in the job log"
set +e; leg loop TERM; rc=$?; set -e
[ "$rc" = 143 ] && [ ! -e "$work/scontrol.log" ] && [ "$(tail -n 1 legs.tsv | cut -f3)" = stopped ] || fail "TERM leg: exit $rc, $(tail -n 1 legs.tsv)"
set +e; SCONTROL_FAIL="Requeue of job 7 not permitted" leg loop USR1; rc=$?; set -e
[ "$rc" = 1 ] && grep -q "failed.*scontrol requeue refused: Requeue of job 7 not permitted" <(tail -n 1 legs.tsv) || fail "refused requeue: $rc"
# Two legs in a row without a new checkpoint: the second is not requeued.
sed -i 's/^trap .touch .*TERM$/trap "exit 143" TERM/' stub/run.sh
rm -f "$work/scontrol.log" legs.tsv
set +e; RESTART=0 leg loop USR1; rc1=$?; RESTART=1 leg loop USR1; rc2=$?; set -e
[ "$rc1" = 0 ] && [ "$rc2" = 1 ] && [ "$(grep -c requeue "$work/scontrol.log")" = 1 ] || fail "no-progress legs: $rc1 $rc2"
grep -q "failed.*no new checkpoint in legs 1 and 2" <(tail -n 1 legs.tsv) || fail "no-progress reason: $(tail -n 1 legs.tsv)"
set +e; leg done; rc=$?; set -e
[ "$rc" = 0 ] && [ "$(tail -n 1 legs.tsv | cut -f3)" = done ] || fail "done leg"
echo "slurm tools test: ok"
