#!/usr/bin/python3
"""One line per case of a sweep submitted to Slurm (`make sweep SCHEDULER=slurm`):
queued / running leg k at t = ... / done / failed (why).

    slurm_status.py --runs out/runs --res coarse --slurm-dir out/slurm/coarse CASE [CASE ...]

A case's jobs are the newest rows of SLURM_DIR/jobs.tsv (tools/sweep/slurm_submit.py). Their
states come from `squeue -t all` (jobs Slurm still holds: pending, running, and finished ones for
MinJobAge), else `sacct` (the accounting database, or `sacct --completion` where the cluster
keeps only a job-completion log), else the files: the run folder (tools/sweep/sweep_status.py:
fsirun.done, series.csv, run.log) and the FSI job's legs file <case>.fsi.legs.tsv
(tools/sweep/slurm_leg.sh). The first stage of vessel -> valve -> FSI -> metrics that has not
completed decides the line:
  queued    its job is pending (Slurm's reason: Dependency, Resources, Priority, BeginTime);
            an FSI job that was requeued at its time limit: "queued for leg k"
  running   its job runs; the FSI job: "running leg k at t = ... of ... s"
  failed    its job ended without success: the reason from the legs file (the FSI job) or
            the last error line of the job's log, and the log's path
  done      every job completed (or its target was up to date)
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_status  # noqa: E402

CHAIN = ("vessel", "valve", "fsi", "metrics")
RUNNING = {"RUNNING", "COMPLETING", "CONFIGURING", "SIGNALING", "STAGE_OUT", "RESIZING"}
PENDING = {"PENDING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED", "SUSPENDED", "RESV_DEL_HOLD"}
FAILED = {"FAILED", "TIMEOUT", "CANCELLED", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL",
          "DEADLINE", "PREEMPTED", "REVOKED", "SPECIAL_EXIT"}


def read_jobs(path):
    """{(case, stage): (job id, target)} from the newest row of each case and stage."""
    jobs = {}
    try:
        with open(path) as f:
            for line in f:
                p = line.rstrip("\n").split("\t")
                if len(p) >= 6 and p[0] != "submission":
                    jobs[(p[2], p[3])] = (p[4].lstrip("="), p[5])
    except OSError:
        pass
    return jobs


def run(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
    except OSError:
        return None
    return r.stdout if r.returncode == 0 else None


def slurm_states(ids):
    """{job id: {"state", "reason", "exit"}} from squeue, then sacct for the rest."""
    ids = sorted({i for i in ids if re.fullmatch(r"\d+", i)}, key=int)
    out = {}
    if not ids:
        return out
    text = run(["squeue", "-h", "-t", "all", "-j", ",".join(ids), "-o", "%i|%T|%r"]) or ""
    for line in text.splitlines():
        p = line.strip().split("|")
        if len(p) == 3 and p[0] in ids:
            out[p[0]] = {"state": p[1], "reason": p[2], "exit": ""}
    rest = [i for i in ids if i not in out]
    if rest:
        fmt = ["-n", "-P", "-j", ",".join(rest), "-o", "JobID,State,ExitCode"]
        text = run(["sacct", "-X"] + fmt)
        if text is None:
            text = run(["sacct", "--completion"] + fmt) or ""
        for line in text.splitlines():  # a requeued job has one line per leg: the last one counts
            p = line.strip().split("|")
            if len(p) >= 3 and p[0] in rest:
                out[p[0]] = {"state": p[1].split()[0], "reason": "", "exit": p[2]}
    return out


def read_legs(path):
    legs = []
    try:
        with open(path) as f:
            for line in f:
                p = line.rstrip("\n").split("\t")
                if len(p) >= 6:
                    legs.append({"job": p[0], "leg": int(p[1]), "event": p[2], "utc": p[3], "t": p[4],
                                 "detail": p[5]})
    except (OSError, ValueError):
        pass
    return legs


def last_error(log):
    """The last error line of a job's log (a tool's one-line message, or make's)."""
    pat = re.compile(r"^[a-z_]+: (error|run stopped|not converged|failure): |\*\*\* .*Error \d+|\[error\]")
    try:
        with open(log, errors="replace") as f:
            lines = [l.rstrip() for l in f if pat.search(l)]
    except OSError:
        return ""
    return lines[-1][:200] if lines else ""


def t_text(t):
    try:
        return f"{float(t):.4f}"
    except ValueError:
        return t


def case_line(a, case, jobs, states):
    base = sweep_status.case_state(a.runs, a.res, case)
    end = f"{base['end']:g}"
    legs = read_legs(os.path.join(a.slurm_dir, f"{case}.fsi.legs.tsv"))
    recorded = {s: jobs.get((case, s)) or (jobs.get(("", s)) if s == "vessel" else None) for s in CHAIN}
    if not any(recorded[s] for s in CHAIN[1:]):
        return "waiting", f"{base['text']} (not submitted)"
    for stage in CHAIN:
        rec = recorded[stage]
        if not rec or rec[0] == "-":
            continue  # not in this submission: its target was up to date
        jid = rec[0]
        st = states.get(jid)
        log = os.path.join(a.slurm_dir, f"{case}.{stage}.log" if stage != "vessel" else "vessel.log")
        if stage == "fsi" and legs:
            mine = [e for e in legs if e["job"] == jid] or legs
            last = mine[-1]
        else:
            last = None
        if st is None:  # Slurm no longer knows the job: judge by the files
            if stage == "fsi" and last and last["event"] == "failed":
                return "failed", f"failed: leg {last['leg']} at t = {t_text(last['t'])} s: {last['detail']} (job {jid}, log {log})"
            if stage == "fsi" and base["state"] == "done":
                continue
            if stage == "metrics" and os.path.exists(os.path.join(a.runs, f"{case}-{a.res}", "metrics.yaml")):
                continue
            if stage in ("vessel", "valve") and os.path.exists(rec[1]):
                continue
            return "unknown", f"{stage} job {jid}: not known to squeue or sacct; {base['text']}"
        state = st["state"]
        if state == "COMPLETED":
            continue
        if state in PENDING:
            if stage == "fsi" and last and last["event"] == "requeued":
                return "queued", (f"queued for leg {last['leg'] + 1} (requeued at t = {t_text(last['t'])} of {end} s; "
                                  f"job {jid}, {st['reason'] or state})")
            return "queued", f"queued: {stage} job {jid} ({st['reason'] or state})"
        if state in RUNNING:
            if stage == "fsi":
                k = last["leg"] if last and last["event"] == "start" else (last["leg"] + 1 if last else 1)
                rate = f", {base['rate']:.1f} steps/s" if base["rate"] else ""
                return "running", f"running leg {k} at t = {base['t']:.4f} of {end} s (job {jid}{rate})"
            return "running", f"running: {stage} job {jid}"
        if stage == "fsi" and last and last["event"] in ("failed", "stopped"):
            return "failed", f"failed: leg {last['leg']} at t = {t_text(last['t'])} s: {last['detail']} (job {jid} {state}, log {log})"
        why = last_error(log)
        code = f", exit {st['exit']}" if st["exit"] and st["exit"] != "0:0" else ""
        return "failed", f"failed: {stage} job {jid} {state}{code}{': ' + why if why else ''} (log {log})"
    if base["state"] == "done":
        return "done", base["text"]
    return base["state"], base["text"]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", default="out/runs")
    ap.add_argument("--res", required=True)
    ap.add_argument("--slurm-dir", required=True)
    ap.add_argument("cases", nargs="+")
    a = ap.parse_args(argv)
    jobs = read_jobs(os.path.join(a.slurm_dir, "jobs.tsv"))
    states = slurm_states([v[0] for v in jobs.values()])
    width = max(len(c) for c in a.cases)
    counts = {}
    for c in a.cases:
        kind, text = case_line(a, c, jobs, states)
        counts[kind] = counts.get(kind, 0) + 1
        print(f"{c:<{width}}  {text}")
    rep = jobs.get(("", "report"))
    if rep and rep[0] != "-":
        st = states.get(rep[0])
        rtext = st["state"] + (f" ({st['reason']})" if st and st["reason"] and st["reason"] != "None" else "") if st else "not known to squeue or sacct"
        print(f"{'report':<{width}}  job {rep[0]} {rtext}")
    order = ("done", "running", "queued", "failed", "waiting", "stopped", "unknown")
    summary = ", ".join(f"{counts[k]} {k}" for k in order if counts.get(k))
    print(f"sweep RES={a.res} on Slurm: {summary}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
