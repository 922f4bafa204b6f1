#!/usr/bin/python3
"""Hostile but fair inputs: every bad input ends in ONE line on stderr that names
the file (and line and key, where the input is YAML), a listed exit code, and nothing written.

Each case mutates a good input (a regex substitution on the text of a shipped parameter file,
a damaged structure file, or a bad flag), runs the tool, and checks:
  - the exit code (2 for bad input unless the table says otherwise),
  - exactly one line on stderr that starts with "<tool>: error: " and contains each expected
    piece (the key path, the file name),
  - stderr under 1,000 characters (echoed values are capped),
  - the output folder was not created (or, for a folder that existed, nothing new in it).
The good inputs are made once in a temporary folder: the straight demo vessel (aortagen), the
1.57d valve at N = 96 (valvegen), the demo run file (params/fsi/demo.yaml) pointed at them.

    HV_BINARY_ROOT=build HV_SOURCE_ROOT=. tests/hostile/hostile_inputs_test.py [-v] [-k PATTERN]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

BIN = os.path.abspath(os.environ.get("HV_BINARY_ROOT", "build"))
SRC = os.path.abspath(os.environ.get("HV_SOURCE_ROOT", "."))
EXE = {
    "valvegen": os.path.join(BIN, "valvegen", "valvegen"),
    "aortagen": os.path.join(BIN, "tools", "aortagen", "aortagen"),
    "fsirun": os.path.join(BIN, "fsirun", "fsirun"),
    "valvemetrics": os.path.join(BIN, "tools", "valvemetrics", "valvemetrics"),
}
VALVE = "aortic_no_partition_96"

# (name, tool, base, regex, replacement, expected pieces of the message[, exit code, extra args])
# base: "valve" = params/valves/bicuspid_1.57d.yaml, "run" = the demo run file,
#       "vessel" = params/vessels/idealized_straight.yaml, "metrics" = params/metrics/demo.yaml
YAML_CASES = [
    # valvegen
    ("valve: N not a multiple of 12", "valvegen", "valve", r"\nN: 384", "\nN: 100", ["N"]),
    ("valve: N zero", "valvegen", "valve", r"\nN: 384", "\nN: 0", ["N"]),
    ("valve: N negative", "valvegen", "valve", r"\nN: 384", "\nN: -12", ["N"]),
    ("valve: N huge", "valvegen", "valve", r"\nN: 384", "\nN: 1000000008", ["N"]),
    ("valve: N a string", "valvegen", "valve", r"\nN: 384", "\nN: many", ["N"]),
    ("valve: N a float", "valvegen", "valve", r"\nN: 384", "\nN: 96.5", ["N"]),
    ("valve: three leaflets", "valvegen", "valve", r"n_leaflets: 2", "n_leaflets: 3", ["n_leaflets"]),
    ("valve: radius negative", "valvegen", "valve", r"radius_cm: 1.25", "radius_cm: -1.25", ["geometry.radius_cm"]),
    ("valve: radius zero", "valvegen", "valve", r"radius_cm: 1.25", "radius_cm: 0", ["geometry.radius_cm"]),
    ("valve: radius 1 m", "valvegen", "valve", r"radius_cm: 1.25", "radius_cm: 100", ["geometry.radius_cm"]),
    ("valve: commissure 50 radii high", "valvegen", "valve", r"commissure_height_over_r: 0.9",
     "commissure_height_over_r: 50", ["geometry.commissure_height_over_r"]),
    ("valve: commissure height negative", "valvegen", "valve", r"commissure_height_over_r: 0.9",
     "commissure_height_over_r: -0.9", ["geometry.commissure_height_over_r"]),
    ("valve: commissure tip 20 radii", "valvegen", "valve", r"commissure_tip_over_r: 0.5",
     "commissure_tip_over_r: 20", ["geometry.commissure_tip_over_r"]),
    ("valve: pressure null", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: ~", ["pressure_mmHg", "null"]),
    ("valve: pressure negative", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: -60", ["pressure_mmHg"]),
    ("valve: pressure infinite", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: .inf", ["pressure_mmHg"]),
    ("valve: pressure NaN", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: .nan", ["pressure_mmHg"]),
    ("valve: pressure a list", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: [60]", ["pressure_mmHg"]),
    ("valve: duplicate key", "valvegen", "valve", r"pressure_mmHg: 60", "pressure_mmHg: 60\npressure_mmHg: 80",
     ["pressure_mmHg", "duplicate"]),
    ("valve: unknown key", "valvegen", "valve", r"n_leaflets: 2", "n_leaflets: 2\nleaflets_colour: red", ["leaflets_colour"]),
    ("valve: misspelt section", "valvegen", "valve", r"\ntension:", "\ntensoin:", ["tensoin"]),
    ("valve: geometry missing", "valvegen", "valve", r"\ngeometry:\n(  .*\n)+", "\n", ["geometry"]),
    ("valve: ratio zero", "valvegen", "valve", r"pressure_tension_ratio: 0.00477", "pressure_tension_ratio: 0",
     ["tension.pressure_tension_ratio"]),
    ("valve: alpha negative", "valvegen", "valve", r"alpha: 1.6", "alpha: -1.6", ["tension.alpha"]),
    ("valve: beta a string", "valvegen", "valve", r"beta: 0.055", "beta: small", ["tension.beta"]),
    ("valve: strain_circ negative", "valvegen", "valve", r"strain_circ: 0.15", "strain_circ: -0.15",
     ["reference.strain_circ"]),
    ("valve: b_rad zero", "valvegen", "valve", r"b_rad: 22.397200094241359", "b_rad: 0", ["reference.b_rad"]),
    ("valve: respacing iterations negative", "valvegen", "valve", r"respacing_iterations: 2000",
     "respacing_iterations: -1", ["free_edge.respacing_iterations"]),
    ("valve: solver method unknown", "valvegen", "valve", r"(?m)^  method: ceres", "  method: magic",
     ["solver.method"]),
    ("valve: relaxed solver unknown", "valvegen", "valve", r"relaxed_method: newton",
     "relaxed_method: magic", ["solver.relaxed_method"]),
    ("valve: tolerance zero", "valvegen", "valve", r"tol_dyn: 1.0e-3", "tol_dyn: 0", ["solver.tol_dyn"]),
    ("valve: tolerance a map", "valvegen", "valve", r"tol_dyn: 1.0e-3", "tol_dyn: {a: 1}", ["solver.tol_dyn"]),
    ("valve: top level a list", "valvegen", "valve", r"(?s)^.*$", "- 1\n- 2\n", ["top level"]),
    ("valve: malformed YAML", "valvegen", "valve", r"n_leaflets: 2", "n_leaflets: [2", ["malformed"]),
    ("valve: empty file", "valvegen", "valve", r"(?s)^.*$", "", ["empty"]),
    ("valve: tab indentation", "valvegen", "valve", r"\n  radius_cm", "\n\tradius_cm", ["valve.yaml"]),
    # aortagen
    ("vessel: lobes one", "aortagen", "vessel", r"sinus_lobes: 2", "sinus_lobes: 1", ["aorta.sinus_lobes"]),
    ("vessel: STJ negative", "aortagen", "vessel", r"stj_height_cm: 2.1", "stj_height_cm: -2.1", ["aorta.stj_height_cm"]),
    ("vessel: spacing zero", "aortagen", "vessel", r"spacing_cm: 0.1 ", "spacing_cm: 0 ", ["aorta.spacing_cm"]),
    ("vessel: taper longer than extender", "aortagen", "vessel", r"inlet_taper_cm: 1.5", "inlet_taper_cm: 9",
     ["aorta.inlet_taper_cm"]),
    ("vessel: axis zero", "aortagen", "vessel", r"axis: \[0, 0, 1\]", "axis: [0, 0, 0]", ["aorta.placement.axis"]),
    ("vessel: axis two numbers", "aortagen", "vessel", r"axis: \[0, 0, 1\]", "axis: [0, 1]", ["aorta.placement.axis"]),
    ("vessel: unknown key", "aortagen", "vessel", r"sinus_lobes: 2", "sinus_lobes: 2\n  sinus_colour: red",
     ["aorta.sinus_colour"]),
    ("vessel: duplicate key", "aortagen", "vessel", r"sinus_lobes: 2", "sinus_lobes: 2\n  sinus_lobes: 3",
     ["aorta.sinus_lobes", "duplicate"]),
    ("vessel: null", "aortagen", "vessel", r"sinus_bulge_cm: 0.4", "sinus_bulge_cm: null", ["aorta.sinus_bulge_cm", "null"]),
    # fsirun
    ("run: dt zero", "fsirun", "run", r"dt_s: 5.0e-5", "dt_s: 0", ["time.dt_s"]),
    ("run: dt negative", "fsirun", "run", r"dt_s: 5.0e-5", "dt_s: -5.0e-5", ["time.dt_s"]),
    ("run: dt a string", "fsirun", "run", r"dt_s: 5.0e-5", "dt_s: fast", ["time.dt_s"]),
    ("run: end time 1e300", "fsirun", "run", r"end_time_s: 0.8", "end_time_s: 1e300", ["time.end_time_s"]),
    ("run: end time negative", "fsirun", "run", r"end_time_s: 0.8", "end_time_s: -0.8", ["time.end_time_s"]),
    ("run: end time null", "fsirun", "run", r"end_time_s: 0.8", "end_time_s: ~", ["time.end_time_s", "null"]),
    ("run: output every -1", "fsirun", "run", r"output_every_steps: 100", "output_every_steps: -1",
     ["time.output_every_steps"]),
    ("run: cells of 100000", "fsirun", "run", r"cells: \[32, 32, 64\]", "cells: [100000, 100000, 100000]",
     ["box.cells"]),
    ("run: cells zero", "fsirun", "run", r"cells: \[32, 32, 64\]", "cells: [0, 32, 64]", ["box.cells"]),
    ("run: cells two", "fsirun", "run", r"cells: \[32, 32, 64\]", "cells: [32, 32]", ["box.cells"]),
    ("run: cells fractional", "fsirun", "run", r"cells: \[32, 32, 64\]", "cells: [32.5, 32, 64]", ["box.cells"]),
    ("run: h negative", "fsirun", "run", r"h_cm: 0.2", "h_cm: -0.2", ["box.h_cm"]),
    ("run: face kind unknown", "fsirun", "run", r"x_lo: \{kind: traction", "x_lo: {kind: sticky", ["faces.x_lo.kind"]),
    ("run: ring file missing", "fsirun", "run", r"aorta_inlet.vertex", "no_such_ring.vertex",
     ["no_such_ring.vertex", "ring_file"]),
    ("run: rho zero", "fsirun", "run", r"rho_g_per_cm3: 1.0", "rho_g_per_cm3: 0", ["fluid.rho_g_per_cm3"]),
    ("run: mu negative", "fsirun", "run", r"mu_poise: 0.04", "mu_poise: -0.04", ["fluid.mu_poise"]),
    ("run: convection unknown", "fsirun", "run", r"convection: upwind_biased3", "convection: magic",
     ["fluid.convection"]),
    ("run: checkpoint keep zero", "fsirun", "run", r"keep: 3", "keep: 0", ["checkpoint.keep"]),
    ("run: cfl negative", "fsirun", "run", r"cfl_max: 0.5", "cfl_max: -0.5", ["guards.cfl_max"]),
    ("run: kernel unknown", "fsirun", "run", r"kernel: IB_5", "kernel: IB_9", ["structures[0].kernel"]),
    ("run: structure dir missing", "fsirun", "run", r"dir: valve\n", "dir: no_such_dir\n",
     ["structures[0].dir", "no_such_dir"]),
    ("run: manifest missing", "fsirun", "run", r"manifest: valve/valve.yaml", "manifest: valve/none.yaml",
     ["none.yaml"]),
    ("run: hold unknown", "fsirun", "run", r"hold: markers", "hold: glue", ["structures[1].hold"]),
    ("run: structure name huge", "fsirun", "run", r"name: " + VALVE + r"_scaffold",
     "name: " + "x" * 100000, ["structures[1]"]),
    ("run: cycle zero", "fsirun", "run", r"cycle_s: 0.8", "cycle_s: 0", ["circulation.cycle_s"]),
    ("run: R_p negative", "fsirun", "run", r"R_p_cgs: 83.6698220729", "R_p_cgs: -83.6698220729",
     ["circulation.windkessel.R_p_cgs"]),
    ("run: C zero", "fsirun", "run", r"C_cgs: 0.00167055364456", "C_cgs: 0", ["circulation.windkessel.C_cgs"]),
    ("run: LV source unknown", "fsirun", "run", r"source: reference", "source: guess",
     ["circulation.lv_pressure.source"]),
    ("run: vessel manifest missing", "fsirun", "run", r"vessel/vessel.yaml", "vessel/none.yaml",
     ["none.yaml", "vessel.manifest"]),
    ("run: mask unknown", "fsirun", "run", r"mask: side_of_mesh", "mask: guess", ["vessel.mask"]),
    ("run: wall unknown", "fsirun", "run", r"wall: damping", "wall: glass", ["vessel.wall"]),
    ("run: duplicate key", "fsirun", "run", r"  dt_s: 5.0e-5", "  dt_s: 5.0e-5\n  dt_s: 1.0e-5",
     ["time.dt_s", "duplicate"]),
    ("run: unknown top-level key", "fsirun", "run", r"\nfluid:", "\nfluids: {}\nfluid:", ["fluids"]),
    ("run: valve rotation a string", "fsirun", "run", r"rotation_deg: 0", "rotation_deg: left", ["valve.rotation_deg"]),
    # valvemetrics (--config)
    ("metrics: window reversed", "valvemetrics", "metrics", r"mean_window_s: \[0.62, 0.72\]",
     "mean_window_s: [0.72, 0.62]", ["gradient.mean_window_s"]),
    ("metrics: closed_below zero", "valvemetrics", "metrics", r"closed_below_ml_per_s: 5", "closed_below_ml_per_s: 0",
     ["flow.closed_below_ml_per_s"]),
    ("metrics: time base unknown", "valvemetrics", "metrics", r"time_base: absolute", "time_base: relative",
     ["time_base"]),
    ("metrics: duplicate key", "valvemetrics", "metrics", r"time_base: absolute", "time_base: absolute\ntime_base: cycle",
     ["time_base", "duplicate"]),
]

# (name, tool, base, extra args, expected pieces[, exit code])
FLAG_CASES = [
    ("valvegen --N 0", "valvegen", "valve", ["--N", "0"], ["--N"]),
    ("valvegen --N -12", "valvegen", "valve", ["--N", "-12"], ["--N"]),
    ("valvegen --N 13", "valvegen", "valve", ["--N", "13"], ["--N"]),
    ("valvegen --N 1000000008", "valvegen", "valve", ["--N", "1000000008"], ["--N"]),
    ("valvegen --N abc", "valvegen", "valve", ["--N", "abc"], ["--N"]),
    ("valvegen unknown flag", "valvegen", "valve", ["--colour", "red"], ["--colour"]),
    ("fsirun --threads 0", "fsirun", "run", ["--threads", "0"], ["--threads"]),
    ("fsirun --threads -1", "fsirun", "run", ["--threads", "-1"], ["--threads"]),
    ("fsirun --threads abc", "fsirun", "run", ["--threads", "abc"], ["--threads"]),
    ("fsirun --resume and --overwrite", "fsirun", "run", ["--resume", "--overwrite"], ["--overwrite"]),
    ("fsirun unknown flag", "fsirun", "run", ["--fast"], ["--fast"]),
    ("fsirun a directory as the run file", "fsirun", "DIR", [], ["is a directory"]),
]


# Accepted with one warning line on stderr: (name, tool, run file (params/fsi/tests/), extra args,
# expected pieces of the warning). The run file is cut to 5 steps.
WARN_CASES = [
    ("fsirun --threads 100000 (reduced to the processors, with a warning)", "fsirun", "channel.yaml",
     ["--threads", "100000"], ["warning: --threads 100000", "processors"]),
]


def structure_cases():
    """(name, file suffix, damage(text) -> text, expected pieces): damaged valve files."""
    def lines(f):
        return lambda t: "\n".join(f(t.split("\n")))

    def swap_first_count(t, n):
        L = t.split("\n")
        L[0] = str(n)
        return "\n".join(L)
    v, s, tg, ins = ".vertex", ".spring", ".target", ".inst"
    return [
        ("vertex: count larger than the lines", v, lambda t: swap_first_count(t, int(t.split()[0]) + 5), [v]),
        ("vertex: count smaller than the lines", v, lambda t: swap_first_count(t, int(t.split()[0]) - 5), [v]),
        ("vertex: count not a number", v, lambda t: swap_first_count(t, "many"), [v]),
        ("vertex: truncated", v, lambda t: t[: len(t) // 2], [v]),
        ("vertex: a NaN coordinate", v, lines(lambda L: L[:5] + ["nan 0 0"] + L[6:]), [v, ":6"]),
        ("vertex: two coordinates", v, lines(lambda L: L[:5] + ["0.1 0.2"] + L[6:]), [v, ":6"]),
        ("vertex: text in a coordinate", v, lines(lambda L: L[:5] + ["0.1 zero 0.3"] + L[6:]), [v, ":6"]),
        ("vertex: empty file", v, lambda t: "", [v]),
        ("spring: index out of range", s, lines(lambda L: L[:3] + ["0 99999999 1.0 0.1 0"] + L[4:]), [s, ":4"]),
        ("spring: negative index", s, lines(lambda L: L[:3] + ["-1 2 1.0 0.1 0"] + L[4:]), [s, ":4"]),
        ("spring: negative stiffness", s, lines(lambda L: L[:3] + ["0 1 -1.0 0.1 0"] + L[4:]), [s, ":4"]),
        ("spring: negative rest length", s, lines(lambda L: L[:3] + ["0 1 1.0 -0.1 0"] + L[4:]), [s, ":4"]),
        ("spring: unknown force function", s, lines(lambda L: L[:3] + ["0 1 1.0 0.1 7"] + L[4:]), [s, ":4"]),
        ("spring: a spring on one vertex", s, lines(lambda L: L[:3] + ["5 5 1.0 0.1 0"] + L[4:]), [s, ":4"]),
        ("spring: missing fields", s, lines(lambda L: L[:3] + ["0 1"] + L[4:]), [s, ":4"]),
        ("spring: count larger than the lines", s, lambda t: swap_first_count(t, int(t.split()[0]) + 9), [s]),
        ("spring: infinite stiffness", s, lines(lambda L: L[:3] + ["0 1 inf 0.1 0"] + L[4:]), [s, ":4"]),
        ("target: index out of range", tg, lines(lambda L: L[:2] + ["99999999 100.0"] + L[3:]), [tg, ":3"]),
        ("target: negative stiffness", tg, lines(lambda L: L[:2] + ["1 -100.0"] + L[3:]), [tg, ":3"]),
        ("target: NaN damping", tg, lines(lambda L: L[:2] + ["1 100.0 nan"] + L[3:]), [tg, ":3"]),
        ("target: truncated", tg, lambda t: t[: len(t) // 3], [tg]),
        ("inst: meter index out of range", ins, lines(lambda L: [L[0], L[1], L[2], L[3].split()[0] + " 7 0"] + L[4:]), [ins]),
        ("inst: vertex out of range", ins, lines(lambda L: [L[0], L[1], L[2], "99999999 0 0"] + L[4:]), [ins]),
        ("inst: count not a number", ins, lambda t: swap_first_count(t, "one"), [ins]),
        ("spring file missing", s, None, [s]),
        ("target file missing", tg, None, [tg]),
        ("vertex file missing", v, None, [v]),
        ("manifest n_vertices wrong", "valve.yaml", lambda t: re.sub(r"n_vertices: \d+", "n_vertices: 17", t),
         ["valve.yaml"]),
    ]


def run(cmd, cwd=None, timeout=60):
    """Exit code and stderr; a run still going after `timeout` s is killed and reported as
    exit -9 (every bad input must be refused before any long work)."""
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace", timeout=timeout)
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode("utf-8", "replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return -9, f"(killed after {timeout} s) " + err[-300:]
    return p.returncode, p.stderr


class Setup:
    def __init__(self, root):
        self.root = root
        self.vessel_dir = os.path.join(root, "vessel")
        self.valve_dir = os.path.join(root, "valve")
        rc, err = run([EXE["aortagen"], os.path.join(SRC, "params/vessels/idealized_straight.yaml"), "-o",
                       self.vessel_dir])
        assert rc == 0, err
        rc, err = run([EXE["valvegen"], os.path.join(SRC, "params/valves/bicuspid_1.57d.yaml"), "--N", "96",
                       "-o", self.valve_dir])
        assert rc == 0, err
        y = open(os.path.join(SRC, "params/fsi/demo.yaml")).read()
        y = y.replace("../../out/vessels/idealized_straight", "vessel").replace(
            "../../out/valves/bicuspid_1.57d_N96", "valve")
        self.base = {
            "valve": open(os.path.join(SRC, "params/valves/bicuspid_1.57d.yaml")).read(),
            "vessel": open(os.path.join(SRC, "params/vessels/idealized_straight.yaml")).read(),
            "metrics": open(os.path.join(SRC, "params/metrics/demo.yaml")).read(),
            "run": y,
        }


def command(tool, base, path, out, extra):
    if tool == "valvemetrics":  # a run folder is needed: any folder; the config is checked first
        return [EXE[tool], out + "_run", "--config", path, "-o", out + "/metrics.yaml"] + extra
    if tool == "valvegen":  # N = 96 keeps a mistakenly accepted input short
        return [EXE[tool], path, "-o", out] + ([] if "--N" in extra else ["--N", "96"]) + extra
    return [EXE[tool], path, "-o", out] + extra


def check(name, tool, rc, err, want, want_rc, out, results, verbose):
    problems = []
    lines = [l for l in err.splitlines() if l.strip()]
    if rc != want_rc:
        problems.append(f"exit {rc} (expected {want_rc})")
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr")
    elif not lines[0].startswith(f"{tool}: error: "):
        problems.append("not '<tool>: error: ...'")
    if len(err) > 1000:
        problems.append(f"{len(err)} characters on stderr")
    for w in want:
        if w not in err:
            problems.append(f"no '{w}' in the message")
    if os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)):
        problems.append("wrote output")
    results.append((name, not problems, "; ".join(problems), (lines[0] if lines else "")[:200]))
    if verbose or problems:
        print(("ok   " if not problems else "FAIL ") + name + ("" if not problems else ": " + "; ".join(problems)))
        if problems:
            print("     " + (err.strip()[:300].replace("\n", " | ") or "(no message)"))


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("-v", "--verbose", action="store_true")
    ap.add_argument("-k", default="")
    a = ap.parse_args(argv)
    root = tempfile.mkdtemp(prefix="hv_hostile_")
    results = []
    try:
        s = Setup(root)
        for i, case in enumerate(YAML_CASES):
            name, tool, base, rx, rep, want = case[:6]
            want_rc = case[6] if len(case) > 6 else 2
            if a.k not in name:
                continue
            text, n = re.subn(rx, rep, s.base[base], count=1)
            assert n == 1 or rx == r"(?s)^.*$", f"{name}: the mutation did not apply"
            path = os.path.join(root, f"case{i}.yaml" if base != "valve" else f"valve{i}/valve.yaml")
            os.makedirs(os.path.dirname(path), exist_ok=True)
            open(path, "w").write(text)
            out = os.path.join(root, f"out{i}")
            if tool == "valvemetrics":
                os.makedirs(out + "_run", exist_ok=True)
            rc, err = run(command(tool, base, path, out, []), cwd=root)
            check(name, tool, rc, err, want, want_rc, out, results, a.verbose)
        for i, case in enumerate(FLAG_CASES):
            name, tool, base, extra, want = case[:5]
            want_rc = case[5] if len(case) > 5 else 2
            if a.k not in name:
                continue
            out = os.path.join(root, f"flag{i}")
            if base == "DIR":
                path = os.path.join(root, "a_directory")
                os.makedirs(path, exist_ok=True)
                base = "run"
            else:
                path = os.path.join(root, f"flag{i}.yaml")
                open(path, "w").write(s.base[base])
            rc, err = run(command(tool, base, path, out, extra), cwd=root)
            check(name, tool, rc, err, want, want_rc, out, results, a.verbose)
        for i, (name, tool, run_file, extra, want) in enumerate(WARN_CASES):
            if a.k not in name:
                continue
            text = open(os.path.join(SRC, "params/fsi/tests", run_file)).read()
            text = re.sub(r"end_time_s: [0-9.e+-]+", "steps: 5", text)
            path = os.path.join(root, f"warn{i}.yaml")
            open(path, "w").write(text)
            out = os.path.join(root, f"warn{i}")
            rc, err = run([EXE[tool], path, "-o", out] + extra, cwd=root)
            problems = [] if rc == 0 else [f"exit {rc} (expected 0)"]
            warn = [l for l in err.splitlines() if "warning" in l]
            if len(warn) != 1:
                problems.append(f"{len(warn)} warning lines")
            problems += [f"no '{w}' in the warning" for w in want if w not in err]
            results.append((name, not problems, "; ".join(problems), (warn[0] if warn else "")[:200]))
            if a.verbose or problems:
                print(("ok   " if not problems else "FAIL ") + name + ("" if not problems else ": " + "; ".join(problems)))
        for i, (name, suffix, damage, want) in enumerate(structure_cases()):
            if a.k not in name:
                continue
            vd = os.path.join(root, f"valve_damaged{i}")
            shutil.copytree(s.valve_dir, vd)
            f = os.path.join(vd, suffix if suffix == "valve.yaml" else VALVE + suffix)
            if damage is None:
                os.remove(f)
            else:
                text = open(f).read()
                open(f, "w").write(damage(text))
            y = s.base["run"].replace("dir: valve", f"dir: valve_damaged{i}").replace(
                "manifest: valve/valve.yaml", f"manifest: valve_damaged{i}/valve.yaml")
            path = os.path.join(root, f"struct{i}.yaml")
            open(path, "w").write(y)
            out = os.path.join(root, f"sout{i}")
            rc, err = run(command("fsirun", "run", path, out, []), cwd=root)
            check("structure: " + name, "fsirun", rc, err, want, 2, out, results, a.verbose)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    bad = [r for r in results if not r[1]]
    print(f"hostile inputs: {len(results)} tried, {len(results) - len(bad)} clean, {len(bad)} wrong")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
