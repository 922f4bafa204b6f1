#!/usr/bin/env bash
# Runs every Google Benchmark executable of the build (bench_*) single-threaded and stores
# the JSON results with machine and commit under <build>/bench/.
set -euo pipefail
build=${1:-build}
out="$build/bench"
mkdir -p "$out"
commit=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
found=0
while IFS= read -r exe; do
  found=1
  name=$(basename "$exe")
  echo "== $name (OMP_NUM_THREADS=1, commit $commit)"
  OMP_NUM_THREADS=1 "$exe" --benchmark_out="$out/$name-$commit.json" --benchmark_out_format=json \
    --benchmark_context=commit="$commit" --benchmark_context=host="$(hostname)"
done < <(find "$build" -type f -perm -u+x -name 'bench_*' | sort)
if [ "$found" = 0 ]; then echo "no benchmarks built"; fi
