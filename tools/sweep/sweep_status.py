#!/usr/bin/python3
"""One line per case of a sweep: done / running at t = ... / stopped / failed / waiting, and the
estimated wall time left for the whole sweep.

    sweep_status.py --runs out/runs --res coarse --jobs 2 CASE [CASE ...]

A case's state comes from its run folder out/runs/<case>-<res>/ (the files fsirun and the
Makefile write; nothing is asked of a running process):
  done      fsirun.done exists (written by make when fsirun exited 0); "metrics" when
            metrics.yaml exists too
  running   .fsirun.lock names a live fsirun process (fsirun/run/run_folder.h)
  failed    the run stopped with an error line in run.log (guard, bad input, ...): the line
  stopped   it stopped without one (killed, or the sitting ended): the next `make sweep`
            continues it from its last checkpoint
  waiting   no run yet
The time left of a case is (end time - t) / (dt x steps/s), with its own rate over the last
five minutes of progress lines in run.log, or the mean rate of the cases that have one; the sweep's is the sum
over the cases left divided by the jobs that run side by side.
"""
import argparse
import os
import re
import sys

import yaml


def read_yaml(path):
    try:
        with open(path) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        return {}


def end_time_and_dt(run_dir, run_file):
    """time.end_time_s and time.dt_s from the run's resolved config.yaml, else the run file."""
    for p in (os.path.join(run_dir, "config.yaml"), run_file):
        t = read_yaml(p).get("time", {}) if p else {}
        if isinstance(t, dict) and "dt_s" in t:
            dt = float(t["dt_s"])
            end = float(t["end_time_s"]) if "end_time_s" in t else float(t.get("steps", 0)) * dt
            return end, dt
    return float("nan"), float("nan")


def last_series_time(path):
    """t_s of the last complete row of series.csv (read from the end: the file may be large)."""
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - 4096))
            lines = f.read().decode("utf-8", "replace").splitlines()
    except OSError:
        return None
    for line in reversed(lines):
        head = line.split(",", 1)[0]
        try:
            return float(head)
        except ValueError:
            continue
    return None


def log_tail(path, nbytes=65536):
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - nbytes))
            return f.read().decode("utf-8", "replace").splitlines()
    except OSError:
        return []


RATE = re.compile(r"([0-9.]+) steps/s")
PROGRESS = re.compile(r"^\[(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d(?:\.\d+)?)\].*\((\d+)/\d+ steps\)")


def recent_rate(tail, window_s=300.0):
    """steps/s between the last progress line and the last one at least window_s before it
    (the leg's average rate lags when the host's load changes); None without two lines."""
    from datetime import datetime
    pts = []
    for line in tail:
        m = PROGRESS.match(line)
        if m:
            try:
                pts.append((datetime.fromisoformat(m.group(1)).timestamp(), int(m.group(2))))
            except ValueError:
                pass
    if len(pts) < 2:
        return None
    t1, s1 = pts[-1]
    for t0, s0 in reversed(pts[:-1]):
        if t1 - t0 >= window_s or (t0, s0) == pts[0]:
            return (s1 - s0) / (t1 - t0) if t1 > t0 and s1 > s0 else None
    return None


def live_holder(run_dir):
    """pid of the live fsirun that holds the folder's lock, else None."""
    try:
        with open(os.path.join(run_dir, ".fsirun.lock")) as f:
            m = re.match(r"pid (\d+)", f.readline())
    except OSError:
        return None
    if not m:
        return None
    pid = int(m.group(1))
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            cmd = f.read().split(b"\0")
    except OSError:
        return None
    # the executable, or the script an interpreter runs (a wrapper such as the tests' stub)
    return pid if any(b"fsirun" in os.path.basename(a) for a in cmd[:2]) else None


def case_state(runs, res, case):
    run_dir = os.path.join(runs, f"{case}-{res}")
    run_file = os.path.join(runs, f"{case}-{res}.run.yaml")
    end, dt = end_time_and_dt(run_dir, run_file if os.path.exists(run_file) else None)
    st = {"case": case, "end": end, "dt": dt, "t": 0.0, "rate": None}
    tail = log_tail(os.path.join(run_dir, "run.log"))
    for line in reversed(tail):
        m = RATE.search(line)
        if m:
            st["rate"] = float(m.group(1))
            break
    st["rate"] = recent_rate(tail) or st["rate"]
    t = last_series_time(os.path.join(run_dir, "series.csv"))
    if t is not None:
        st["t"] = t
    if os.path.exists(os.path.join(run_dir, "fsirun.done")):
        st["state"] = "done"
        st["t"] = end if end == end else st["t"]
        st["text"] = "done" + (", metrics" if os.path.exists(os.path.join(run_dir, "metrics.yaml")) else ", metrics pending")
        return st
    pid = live_holder(run_dir)
    if pid:
        st["state"] = "running"
        rate = f", {st['rate']:.1f} steps/s" if st["rate"] else ""
        st["text"] = f"running at t = {st['t']:.4f} of {end:g} s (pid {pid}{rate})"
        return st
    if t is None:
        st["state"] = "waiting"
        st["text"] = "waiting"
        return st
    errors = [l for l in tail if "] [error] " in l]
    if errors:
        st["state"] = "failed"
        msg = errors[-1].split("] [error] ", 1)[1]
        st["text"] = f"failed at t = {st['t']:.4f} s: {msg[:160]}"
        return st
    st["state"] = "stopped"
    st["text"] = f"stopped at t = {st['t']:.4f} of {end:g} s (the next make sweep continues it)"
    return st


def fmt_duration(s):
    if s != s:
        return "unknown"
    s = int(round(s))
    h, m = divmod(s // 60, 60)
    return f"{h} h {m:02d} min" if h else f"{m} min {s % 60:02d} s"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", default="out/runs")
    ap.add_argument("--res", required=True)
    ap.add_argument("--jobs", type=int, default=1, help="runs side by side (make -jN)")
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args(argv)
    states = [case_state(a.runs, a.res, c) for c in a.cases]
    rates = [s["rate"] for s in states if s["rate"]]
    mean_rate = sum(rates) / len(rates) if rates else None
    left_s = 0.0
    unknown = False
    width = max(len(c) for c in a.cases)
    for s in states:
        print(f"{s['case']:<{width}}  {s['text']}")
        if s["state"] in ("done", "failed"):
            continue
        rate = s["rate"] or mean_rate
        if not rate or s["end"] != s["end"]:
            unknown = True
            continue
        left_s += max(0.0, s["end"] - s["t"]) / s["dt"] / rate
    n = {k: sum(1 for s in states if s["state"] == k) for k in ("done", "running", "stopped", "failed", "waiting")}
    summary = ", ".join(f"{v} {k}" for k, v in n.items() if v)
    eta = "unknown (no progress line yet)" if unknown and not left_s else fmt_duration(left_s / max(1, a.jobs))
    print(f"sweep RES={a.res}: {summary}; time left with {a.jobs} job(s): {eta}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
