#!/usr/bin/python3
"""Submits the pipeline of a sweep (or of one case) to Slurm: one job per make target, chained
by job dependencies, and prints the job ids.

    slurm_submit.py --config params/cluster/slurm.yaml --res coarse --root /repo \\
        --make make --slurm-dir out/slurm/coarse --vessel out/vessels/idealized_bent/vessel.yaml \\
        --case bicuspid_1.1d VALVE_TARGET FSI_TARGET METRICS_TARGET [--case ...] \\
        [--report] [--make-var NAME=VALUE ...] [--set KEY=VALUE ...] [--require EXE ...] \\
        [--dry-run]

The chain of each case (mk/pipeline.mk's file targets; the job runs `make TARGET`):
    vessel (one job for all cases) -> valve -> FSI -> metrics
and, with --report, one report job (`make report`) after every metrics job, whatever their
outcome: it reports the cases that finished. Dependencies are afterok with
--kill-on-invalid-dep=yes, so the jobs after a failed one are cancelled, not left pending.
The FSI job is requeued at its time limit until the run is done (tools/sweep/slurm_leg.sh).

A target that make says is up to date (`make -q`) gets no job. A stage whose job from an earlier
submission is still in the queue gets no new job either: the new jobs depend on that one. So
submitting again after a failure, or with more cases, submits only what is missing.

Writes, in --slurm-dir: <case>.<stage>.sbatch (the job scripts), <case>.<stage>.log (the
job's output, every leg appended), fsi legs in <case>.fsi.legs.tsv (slurm_leg.sh) and one
line per job in jobs.tsv (submission, time, case, stage, job id or "-" when up to date or
"=ID" when an earlier job is reused, target), which `make sweep-status SCHEDULER=slurm` reads.
--dry-run prints the scripts and the sbatch commands and writes and submits nothing.

Settings: --config (YAML, every key validated: a bad one gives `file:line:col: key: what`
and exit 2), then --set KEY=VALUE (partition, account, qos, signal_margin_s, max_legs,
<stage>.time|cpus|mem, or time|cpus|mem for every stage).
"""
import argparse
import datetime
import os
import re
import shlex
import shutil
import subprocess
import sys

import yaml

STAGES = ("vessel", "valve", "fsi", "metrics", "report")
DEFAULT_STAGE = {
    "vessel": {"time": "00:30:00", "cpus": 1, "mem": "4G"},
    "valve": {"time": "02:00:00", "cpus": 1, "mem": "4G"},
    "fsi": {"time": "04:00:00", "cpus": 1, "mem": "16G"},
    "metrics": {"time": "01:00:00", "cpus": 1, "mem": "8G"},
    "report": {"time": "00:30:00", "cpus": 1, "mem": "4G"},
}
ACTIVE = {"PENDING", "RUNNING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED", "CONFIGURING",
          "COMPLETING", "SUSPENDED", "RESIZING", "SIGNALING", "STAGE_OUT", "RESV_DEL_HOLD"}
MAKE_ENV = ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "MAKE_TERMOUT", "MAKE_TERMERR")


class ConfigError(Exception):
    pass


def slurm_seconds(text):
    """Seconds of a Slurm time limit (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS)."""
    m = re.fullmatch(r"(?:(\d+)-)?(\d+)(?::(\d+))?(?::(\d+))?", text)
    if not m:
        return None
    d, a, b, c = m.groups()
    if d is not None:  # D-HH[:MM[:SS]]
        return ((int(d) * 24 + int(a)) * 60 + int(b or 0)) * 60 + int(c or 0)
    if b is None:  # minutes
        return int(a) * 60
    if c is None:  # MM:SS
        return int(a) * 60 + int(b)
    return (int(a) * 60 + int(b)) * 60 + int(c)


def check_value(key, value):
    """The value of a leaf key, checked; raises ConfigError(what) when it is wrong."""
    stage_key = key.split(".")[-1]
    if key in ("partition", "account", "qos"):
        if not isinstance(value, str) or re.search(r"\s", value):
            raise ConfigError("expected a name without spaces (empty: the cluster's default)")
        return value
    if key in ("signal_margin_s", "max_legs") or stage_key == "cpus":
        if isinstance(value, str) and re.fullmatch(r"\d+", value):
            value = int(value)
        if not isinstance(value, int) or isinstance(value, bool) or value < 1:
            raise ConfigError("expected a positive integer")
        if key == "signal_margin_s" and value > 65535:
            raise ConfigError("expected at most 65535 (Slurm's --signal limit)")
        return value
    if stage_key == "time":
        if isinstance(value, int):
            value = str(value)
        if not isinstance(value, str) or not slurm_seconds(value):
            raise ConfigError("expected a Slurm time limit above 0: minutes, MM:SS, HH:MM:SS or D-HH:MM:SS")
        return value
    if stage_key == "mem":
        if isinstance(value, int):
            value = str(value)
        if not isinstance(value, str) or not re.fullmatch(r"\d+[KMGT]?", value) or re.fullmatch(r"0+[KMGT]?", value):
            raise ConfigError("expected Slurm's --mem: a positive number with K, M, G or T (e.g. 16G)")
        return value
    if key == "extra_sbatch_args":
        if not isinstance(value, list) or not all(isinstance(a, str) and a.startswith("--") for a in value):
            raise ConfigError("expected a list of sbatch options, each starting with --")
        return value
    raise ConfigError("unknown key (expected partition, account, qos, signal_margin_s, max_legs, "
                      "extra_sbatch_args, stages.<stage>.time|cpus|mem)")


def load_config(path):
    """The settings of the YAML file at path, every key checked (errors name file:line:col)."""
    cfg = {"partition": "", "account": "", "qos": "", "signal_margin_s": 300, "max_legs": 100,
           "extra_sbatch_args": [], "stages": {s: dict(v) for s, v in DEFAULT_STAGE.items()}}
    try:
        with open(path) as f:
            text = f.read()
        root = yaml.compose(text)
    except OSError as e:
        raise ConfigError(f"{path}: cannot read: {e.strerror}")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else path
        raise ConfigError(f"{where}: not valid YAML: {getattr(e, 'problem', e)}")
    if root is None:
        return cfg

    def where(node):
        return f"{path}:{node.start_mark.line + 1}:{node.start_mark.column + 1}"

    def value_of(node):
        return yaml.safe_load(yaml.serialize(node))

    if not isinstance(root, yaml.MappingNode):
        raise ConfigError(f"{where(root)}: expected a mapping of settings")
    for knode, vnode in root.value:
        key = knode.value
        if key == "stages":
            if not isinstance(vnode, yaml.MappingNode):
                raise ConfigError(f"{where(vnode)}: stages: expected a mapping of stage: {{time, cpus, mem}}")
            for sk, sv in vnode.value:
                if sk.value not in DEFAULT_STAGE:
                    raise ConfigError(f"{where(sk)}: stages.{sk.value}: unknown stage (expected one of "
                                      f"{', '.join(DEFAULT_STAGE)})")
                if not isinstance(sv, yaml.MappingNode):
                    raise ConfigError(f"{where(sv)}: stages.{sk.value}: expected a mapping {{time, cpus, mem}}")
                for lk, lv in sv.value:
                    full = f"stages.{sk.value}.{lk.value}"
                    if lk.value not in ("time", "cpus", "mem"):
                        raise ConfigError(f"{where(lk)}: {full}: unknown key (expected time, cpus, mem)")
                    try:
                        cfg["stages"][sk.value][lk.value] = check_value(lk.value, value_of(lv))
                    except ConfigError as e:
                        raise ConfigError(f"{where(lv)}: {full}: {e}")
            continue
        try:
            cfg[key] = check_value(key, value_of(vnode))
        except ConfigError as e:
            raise ConfigError(f"{where(knode if 'unknown key' in str(e) else vnode)}: {key}: {e}")
    return cfg


def apply_set(cfg, item):
    """--set KEY=VALUE: a top-level key, <stage>.time|cpus|mem, or time|cpus|mem of every stage."""
    if "=" not in item:
        raise ConfigError(f"--set {item}: expected KEY=VALUE")
    key, value = item.split("=", 1)
    parts = key.split(".")
    try:
        if len(parts) == 2 and parts[0] in DEFAULT_STAGE and parts[1] in ("time", "cpus", "mem"):
            cfg["stages"][parts[0]][parts[1]] = check_value(parts[1], value)
        elif key in ("time", "cpus", "mem"):
            v = check_value(key, value)
            for s in cfg["stages"].values():
                s[key] = v
        elif key == "extra_sbatch_args":
            cfg[key] = check_value(key, shlex.split(value))
        else:
            cfg[key] = check_value(key, value)
    except ConfigError as e:
        raise ConfigError(f"--set {key}: {e}")


def validate(cfg, source):
    limit = slurm_seconds(cfg["stages"]["fsi"]["time"])
    if cfg["signal_margin_s"] >= limit:
        raise ConfigError(f"{source}: signal_margin_s: {cfg['signal_margin_s']} s is not below the FSI time "
                          f"limit stages.fsi.time = {cfg['stages']['fsi']['time']} ({limit} s)")


def merge_vars(*lists):
    """NAME=VALUE lists joined, a later NAME replacing an earlier one."""
    out = {}
    for lst in lists:
        for v in lst:
            out[v.split("=", 1)[0]] = v
    return list(out.values())


class Job:
    def __init__(self, key, stage, case, target, make_args, deps, dep_kind="afterok"):
        self.key, self.stage, self.case, self.target = key, stage, case, target
        self.make_args, self.deps, self.dep_kind = make_args, deps, dep_kind
        self.job_id = None   # submitted or reused id
        self.state = None    # "submit" | "reuse" | "up to date"
        self.script = ""


def clean_env():
    env = dict(os.environ)
    for k in MAKE_ENV:
        env.pop(k, None)
    return env


def up_to_date(make, root, target, make_vars):
    r = subprocess.run([make, "-C", root, "-q", "--no-print-directory", target] + make_vars,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=clean_env())
    return r.returncode == 0


def read_jobs_tsv(path):
    """{(case, stage): job id} of the newest submission row of each case and stage."""
    last = {}
    try:
        with open(path) as f:
            for line in f:
                p = line.rstrip("\n").split("\t")
                if len(p) >= 6 and p[0] != "submission":
                    last[(p[2], p[3])] = p[4].lstrip("=")
    except OSError:
        pass
    return last


def queued_states(job_ids):
    """{job id: state} of those ids that squeue still lists."""
    ids = [j for j in job_ids if re.fullmatch(r"\d+", j or "")]
    if not ids:
        return {}
    r = subprocess.run(["squeue", "-h", "-t", "all", "-o", "%i|%T|%r", "-j", ",".join(ids)],
                       capture_output=True, text=True, env=clean_env())
    out = {}
    for line in r.stdout.splitlines():
        p = line.strip().split("|")
        if len(p) >= 2:
            out[p[0]] = p[1]
    return out


def job_script(job, cfg, a, log):
    st = cfg["stages"][job.stage]
    name = f"hv-{a.res}-{job.case}-{job.stage}" if job.case else f"hv-{a.res}-{job.stage}"
    opts = [f"--job-name={name}", f"--output={log}", "--open-mode=append", f"--chdir={a.root}",
            "--nodes=1", "--ntasks=1", f"--cpus-per-task={st['cpus']}", f"--time={st['time']}",
            f"--mem={st['mem']}"]
    for k in ("partition", "account", "qos"):
        if cfg[k]:
            opts.append(f"--{k}={cfg[k]}")
    if job.stage == "fsi":
        opts += ["--requeue", f"--signal=B:USR1@{cfg['signal_margin_s']}"]
    opts += cfg["extra_sbatch_args"]
    make_cmd = [a.make, "-C", a.root, "--no-print-directory", job.target] + job.make_args
    lines = ["#!/bin/bash", f"# {job.stage} of {job.case or 'the sweep'} (RES={a.res}), written by "
             "tools/sweep/slurm_submit.py"]
    lines += [f"#SBATCH {o}" for o in opts]
    if job.stage == "fsi":
        run_dir = os.path.dirname(job.target)
        legs = os.path.join(a.root, a.slurm_dir, f"{job.case}.fsi.legs.tsv")
        lines.append("# One leg per run of this script: USR1 before the time limit -> fsirun checkpoints -> "
                     "scontrol requeue -> the next leg resumes (tools/sweep/slurm_leg.sh).")
        lines.append("exec bash " + " ".join(shlex.quote(x) for x in [
            os.path.join(a.root, "tools/sweep/slurm_leg.sh"), os.path.join(a.root, run_dir),
            legs, log, str(cfg["max_legs"]), "--"] + make_cmd))
    else:
        lines.append('echo "[hv-slurm] job $SLURM_JOB_ID ($SLURM_JOB_NAME) on $(hostname) at '
                     '$(date -u +%FT%TZ)"')
        lines.append("exec " + " ".join(shlex.quote(x) for x in make_cmd))
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", required=True)
    ap.add_argument("--res", required=True)
    ap.add_argument("--root", required=True, help="the repository (the jobs run make -C ROOT)")
    ap.add_argument("--make", default="make")
    ap.add_argument("--slurm-dir", required=True, help="job scripts, logs and jobs.tsv (relative to ROOT)")
    ap.add_argument("--vessel", required=True, help="the vessel's make target")
    ap.add_argument("--case", nargs=4, action="append", default=[],
                    metavar=("CASE", "VALVE_TARGET", "FSI_TARGET", "METRICS_TARGET"))
    ap.add_argument("--no-metrics", action="store_true", help="stop each chain at the FSI job (make fsi)")
    ap.add_argument("--report", action="store_true", help="one report job after all metrics jobs")
    ap.add_argument("--report-var", action="append", default=[], help="make variables of the report job")
    ap.add_argument("--make-var", action="append", default=[], help="NAME=VALUE passed to every job's make")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE over the config file")
    ap.add_argument("--require", action="append", default=[], help="an executable the jobs need")
    ap.add_argument("--dry-run", action="store_true", help="print the job scripts, submit nothing")
    a = ap.parse_args(argv)
    a.root = os.path.abspath(a.root)
    if not a.case:
        print("slurm_submit: no case (CASES is empty)", file=sys.stderr)
        return 2
    try:
        cfg = load_config(a.config)
        for s in a.set:
            apply_set(cfg, s)
        validate(cfg, a.config)
    except ConfigError as e:
        print(f"slurm_submit: {e}", file=sys.stderr)
        return 2
    for v in a.make_var:
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_.]*=.*", v, re.S):
            print(f"slurm_submit: --make-var {v}: expected NAME=VALUE", file=sys.stderr)
            return 2
    missing = [e for e in a.require if not os.access(os.path.join(a.root, e), os.X_OK)]
    if missing and not a.dry_run:
        print(f"slurm_submit: {missing[0]}: not built (make build), or set its variable "
              "(FSIRUN=..., VALVEGEN=..., AORTAGEN=..., VALVEMETRICS=...)", file=sys.stderr)
        return 2
    if not a.dry_run:
        for exe in ("sbatch", "squeue", "scontrol"):
            if not shutil.which(exe):
                print(f"slurm_submit: {exe} not found: SCHEDULER=slurm needs Slurm's client commands "
                      "(Debian: slurm-client) on a machine of the cluster", file=sys.stderr)
                return 2

    slurm_dir = os.path.join(a.root, a.slurm_dir)
    jobs_tsv = os.path.join(slurm_dir, "jobs.tsv")
    previous = read_jobs_tsv(jobs_tsv)
    live = {} if a.dry_run else queued_states(previous.values())

    fsi_threads = str(cfg["stages"]["fsi"]["cpus"])
    base_vars = merge_vars([v for v in a.make_var if not v.startswith("FSI_THREADS=")])
    jobs = [Job("vessel", "vessel", "", a.vessel, base_vars, [])]
    for case, valve, fsi, metrics in a.case:
        chain = [Job(f"valve:{case}", "valve", case, valve, base_vars, ["vessel"]),
                 Job(f"fsi:{case}", "fsi", case, fsi, merge_vars(base_vars, [f"FSI_THREADS={fsi_threads}"]),
                     [f"valve:{case}"])]
        if not a.no_metrics:
            chain.append(Job(f"metrics:{case}", "metrics", case, metrics, base_vars, [f"fsi:{case}"]))
        jobs += chain
    if a.report:
        jobs.append(Job("report", "report", "", "report", merge_vars(base_vars, a.report_var),
                        [f"metrics:{c[0]}" for c in a.case], "afterany"))
    by_key = {j.key: j for j in jobs}

    # Which jobs to submit: not when make says the target is up to date, nor when a job of the
    # same case and stage is still queued (the new jobs depend on that one instead).
    for j in jobs:
        old = previous.get((j.case, j.stage))
        if old and live.get(old) in ACTIVE:
            j.state, j.job_id = "reuse", old
        elif j.stage != "report" and up_to_date(a.make, a.root, j.target, base_vars):
            j.state = "up to date"
        else:
            j.state = "submit"

    def live_deps(j):
        """The nearest submitted or reused job up each dependency's chain."""
        out = []
        for d in j.deps:
            k = d
            while k and by_key[k].state == "up to date":
                k = by_key[k].deps[0] if by_key[k].deps else None
            if k:
                out.append(by_key[k])
        return out

    submission = datetime.datetime.now(datetime.timezone.utc).strftime("%Y%m%dT%H%M%SZ") + f"-{os.getpid()}"
    rows = []
    if not a.dry_run:
        os.makedirs(slurm_dir, exist_ok=True)
    env = clean_env()
    for j in jobs:
        label = f"{j.stage} {j.case}".strip()
        if j.state != "submit":
            if j.state == "reuse":
                print(f"{label}: job {j.job_id} still in the queue ({live[j.job_id]}): kept")
            rows.append((j, f"={j.job_id}" if j.state == "reuse" else "-"))
            continue
        stem = f"{j.case}.{j.stage}" if j.case else j.stage
        log = os.path.join(slurm_dir, stem + ".log")
        j.script = job_script(j, cfg, a, log)
        deps = live_deps(j)
        cmd = ["sbatch", "--parsable"]
        if deps:
            ids = ":".join(d.job_id if d.job_id else f"<{d.key}>" for d in deps)
            cmd.append(f"--dependency={j.dep_kind}:{ids}")
            if j.dep_kind == "afterok":
                cmd.append("--kill-on-invalid-dep=yes")
        path = os.path.join(slurm_dir, stem + ".sbatch")
        cmd.append(path)
        if a.dry_run:
            j.job_id = f"<{j.key}>"
            print(f"### {label}: {' '.join(shlex.quote(c) for c in cmd)}")
            print(j.script)
            continue
        with open(path + ".tmp", "w") as f:
            f.write(j.script)
        os.replace(path + ".tmp", path)
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        if r.returncode != 0:
            print(f"slurm_submit: sbatch refused the {label} job: {(r.stderr or r.stdout).strip()}", file=sys.stderr)
            write_rows(jobs_tsv, submission, rows)
            return 1
        j.job_id = r.stdout.strip().split(";")[0]
        dep_text = f" after {', '.join(d.job_id for d in deps)}" if deps else ""
        print(f"{label}: job {j.job_id}{dep_text}")
        rows.append((j, j.job_id))
    if a.dry_run:
        return 0
    write_rows(jobs_tsv, submission, rows)
    n = sum(1 for j in jobs if j.state == "submit")
    print(f"submitted {n} job(s); status: make sweep-status RES={a.res} SCHEDULER=slurm; logs and scripts in {a.slurm_dir}/")
    return 0


def write_rows(path, submission, rows):
    if not rows:
        return
    new = not os.path.exists(path)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    with open(path, "a") as f:
        if new:
            f.write("submission\tutc\tcase\tstage\tjob\ttarget\n")
        for j, jid in rows:
            f.write(f"{submission}\t{now}\t{j.case}\t{j.stage}\t{jid}\t{j.target}\n")


if __name__ == "__main__":
    sys.exit(main())
