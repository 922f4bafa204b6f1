#!/usr/bin/python3
"""Copy a sweep's outcome into the repository: results/<res>/.

    collect_results.py --res coarse --report out/report --runs out/runs -o results/coarse CASE ...

Writes (nothing else: no fields, no checkpoints):
  cases/<case>/metrics.yaml    valvemetrics' output of each finished case
  report.md, report.csv, systole.csv, diastole.csv, *.png   the report of the sweep
  provenance.yaml              per case: the fsirun version (commit) that ran it, the run file and
                               the sha256 of its resolved configuration, the valve's parameter
                               file and hash, steps, legs (one per start or resume), wall time
                               and steps per second; the host (CPU model, cores)
A case without metrics.yaml in its run folder keeps what an earlier collection put in
results/<res>/ (its metrics and provenance entry, marked `kept_from_earlier_collection`), so a
sweep that ran over several sittings or machines, whose early run folders are gone, keeps its
finished cases; a case with neither is listed as missing.
"""
import argparse
import glob
import os
import re
import shutil
import socket
import sys

import yaml


def read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        return {}


def legs_of(run_log):
    """(version, legs, steps, wall seconds) from run.log: one 'fsirun done' or stop per leg."""
    version, legs, wall, steps = None, 0, 0.0, 0
    try:
        text = open(run_log, encoding="utf-8", errors="replace").read()
    except OSError:
        return version, legs, steps, wall
    m = re.search(r"\] (heartvalve \S+) - fsirun", text)
    if m:
        version = m.group(1)
    legs = len(re.findall(r"\] heartvalve \S+ - fsirun ", text))
    for m in re.finditer(r"\] (\d+) steps in ([0-9.]+) s:", text):
        steps += int(m.group(1))
        wall += float(m.group(2))
    return version, legs, steps, wall


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--res", required=True)
    ap.add_argument("--runs", default="out/runs")
    ap.add_argument("--report", default="out/report")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args(argv)
    os.makedirs(os.path.join(a.output, "cases"), exist_ok=True)
    prov = {"resolution": a.res, "host": {"name": socket.gethostname(), "cpu": cpu_model(),
                                         "cores": os.cpu_count()}, "cases": {}}
    earlier = read_yaml(os.path.join(a.output, "provenance.yaml")).get("cases") or {}
    missing = []
    for c in a.cases:
        run = os.path.join(a.runs, f"{c}-{a.res}")
        m = os.path.join(run, "metrics.yaml")
        if not os.path.isfile(m):
            if c in earlier and os.path.isfile(os.path.join(a.output, "cases", c, "metrics.yaml")):
                prov["cases"][c] = dict(earlier[c], kept_from_earlier_collection=True)
            else:
                missing.append(c)
            continue
        os.makedirs(os.path.join(a.output, "cases", c), exist_ok=True)
        shutil.copyfile(m, os.path.join(a.output, "cases", c, "metrics.yaml"))
        version, legs, steps, wall = legs_of(os.path.join(run, "run.log"))
        info = read_yaml(os.path.join(run, "run_info.yaml"))
        manifest = read_yaml(info.get("valve", {}).get("manifest", "")) if isinstance(info, dict) else {}
        p = manifest.get("provenance", {}) if isinstance(manifest, dict) else {}
        sha = ""
        try:
            sha = open(os.path.join(run, "run_config.sha256")).read().strip()
        except OSError:
            pass
        prov["cases"][c] = {
            "fsirun": version, "run_file": os.path.join(a.runs, f"{c}-{a.res}.run.yaml"),
            "resolved_config_sha256": sha, "valve_parameter_file": p.get("parameter_file"),
            "valve_parameter_sha256": p.get("parameter_sha256"), "steps": steps, "legs": legs,
            "wall_time_s": round(wall, 1), "steps_per_s": round(steps / wall, 2) if wall > 0 else None}
    if missing:
        prov["missing"] = missing
    for f in ["report.md", "report.csv", "systole.csv", "diastole.csv"] + sorted(
            glob.glob(os.path.join(a.report, "*.png"))):
        src = f if os.path.isabs(f) or os.path.dirname(f) else os.path.join(a.report, f)
        if os.path.isfile(src):
            shutil.copyfile(src, os.path.join(a.output, os.path.basename(src)))
    with open(os.path.join(a.output, "provenance.yaml"), "w") as f:
        f.write("# tools/sweep/collect_results.py: where each result came from\n")
        yaml.safe_dump(prov, f, sort_keys=False)
    total = sum(os.path.getsize(os.path.join(d, x)) for d, _, fs in os.walk(a.output) for x in fs)
    print(f"collect_results: {len(prov['cases'])} cases into {a.output} ({total / 1e6:.1f} MB)"
          + (f"; missing: {' '.join(missing)}" if missing else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
