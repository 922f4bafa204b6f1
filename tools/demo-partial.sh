#!/usr/bin/env bash
# `make demo` before the full pipeline exists: run each stage that is built, and say so.
set -euo pipefail
build=${1:-build}
echo "demo: the end-to-end pipeline (mk/pipeline.mk) is not in place yet; running the stages that exist."
ran=0
if [ -x "$build/valvegen/valvegen" ]; then
  mkdir -p out/valves
  "$build/valvegen/valvegen" params/valves/bicuspid_1.57d.yaml -o out/valves/bicuspid_1.57d --N 96
  ran=1
fi
if [ "$ran" = 0 ]; then echo "demo: no stage executable is built yet (only the common library)."; fi
