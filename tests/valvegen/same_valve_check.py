#!/usr/bin/env python3
"""Checks that the Ceres loaded solve gives the same valve as the Newton path.

same_valve_check.py VALVEGEN [CASE.yaml ...] [--N 96] [--tol-cm 1e-9]

For every case file (default: all of params/valves/) valvegen runs twice at --N: with the file as it
is and with `solver.method: newton` (a copy of the file in a temporary folder). Compared: the
vertex count and every coordinate of every .vertex file (largest difference <= --tol-cm), and every
number of the manifest's summary printed to 6 significant digits (valvegen's log format) or, for
round-off quantities, to --tol-cm absolutely; not the iteration counts, residuals and seconds,
which are the solvers' own. Prints one line per case with the wall time of both runs and the
number of Ceres solves that fell back to Newton; exit 1 if any case differs or a run fails.
"""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import yaml

SOLVER_OWN = re.compile(r"(iterations|residual|seconds)")


def run(valvegen, case, out, n):
    t0 = time.monotonic()
    r = subprocess.run([valvegen, str(case), "-o", str(out), "--N", str(n)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{case}: valvegen exit {r.returncode}: {r.stdout.strip()[-300:]}")
    return time.monotonic() - t0, r.stdout.count("falling back to Newton")


def vertices(path):
    lines = path.read_text().split("\n")
    count = int(lines[0])
    xyz = [tuple(float(v) for v in l.split()) for l in lines[1:count + 1]]
    return count, xyz


def compare(a, b, tol):
    problems = []
    worst = 0.0
    for va in sorted(a.glob("*.vertex")):
        vb = b / va.name
        na, xa = vertices(va)
        nb, xb = vertices(vb)
        if na != nb:
            problems.append(f"{va.name}: {na} vs {nb} vertices")
            continue
        for pa, pb in zip(xa, xb):
            worst = max(worst, max(abs(p - q) for p, q in zip(pa, pb)))
    if worst > tol:
        problems.append(f"vertices differ by {worst:.2e} cm > {tol:g}")
    sa = yaml.safe_load((a / "valve.yaml").read_text())["summary"]
    sb = yaml.safe_load((b / "valve.yaml").read_text())["summary"]
    if sa.keys() != sb.keys():
        problems.append("summary keys differ")
    for k in sorted(sa.keys() & sb.keys()):
        if SOLVER_OWN.search(k):
            continue
        # Round-off quantities (a strain spread of 1e-10) agree only absolutely.
        if f"{sa[k]:.6g}" != f"{sb[k]:.6g}" and abs(sa[k] - sb[k]) > tol:
            problems.append(f"summary {k}: {sa[k]:.6g} vs {sb[k]:.6g}")
    return worst, problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("valvegen")
    ap.add_argument("cases", nargs="*")
    ap.add_argument("--N", type=int, default=96)
    ap.add_argument("--tol-cm", type=float, default=1e-9)
    args = ap.parse_args()
    root = pathlib.Path(__file__).resolve().parents[2]
    cases = [pathlib.Path(c) for c in args.cases] or sorted((root / "params/valves").glob("*.yaml"))
    failed = 0
    with tempfile.TemporaryDirectory(prefix="same_valve_") as tmp:
        tmp = pathlib.Path(tmp)
        for case in cases:
            text = case.read_text()
            newton_text, n = re.subn(r"(?m)^(\s+method:\s*)ceres\b", r"\1newton", text)
            if n != 1:
                print(f"{case.name}: no 'method: ceres' line to switch")
                failed += 1
                continue
            newton_case = tmp / case.name
            newton_case.write_text(newton_text)
            try:
                t_c, fallbacks = run(args.valvegen, case, tmp / (case.stem + ".ceres"), args.N)
                t_n, _ = run(args.valvegen, newton_case, tmp / (case.stem + ".newton"), args.N)
                worst, problems = compare(tmp / (case.stem + ".ceres"),
                                          tmp / (case.stem + ".newton"), args.tol_cm)
            except RuntimeError as e:
                print(e)
                failed += 1
                continue
            status = "same" if not problems else "DIFFERENT: " + "; ".join(problems)
            print(f"{case.stem:28s} N={args.N} max |dx| {worst:.1e} cm  ceres {t_c:6.2f} s "
                  f"({fallbacks} Newton fallbacks)  newton {t_n:6.2f} s  {status}", flush=True)
            failed += bool(problems)
    print(f"{len(cases) - failed} of {len(cases)} cases give the same valve")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
