#!/usr/bin/python3
"""Report of a sweep: the paper's Table 1 (systole) and Supplementary Table 1 (diastole).

    /usr/bin/python3 tools/report/make_report.py RUN_DIR [RUN_DIR ...] -o out/report

Each RUN_DIR holds metrics.yaml (valvemetrics) and series.csv (fsirun). Writes into the
output folder:
    report.md        systole table (orifice area cm^2, mean gradient mmHg, stroke volume ml),
                     diastole table (G_h, G_h/r, billow, E_h, E_h,min, ratios, F, F/d; leaflet 1
                     as the paper prints it, leaflet 2 below), run settings (grid, dt, cycles)
    report.csv       one row per case, every column of both tables and the settings
    systole.csv, diastole.csv   the two tables alone
    waveforms_<case>.png        P_LV, P_Ao and Q over the run (+ the gradient dp(t) when
                                metrics.yaml carries gradient_series)
    valve_<case>.png            the leaflets at the systole and diastole frames, seen along the
                                annulus axis and from the side (needs python3-vtk9 and
                                run_info.yaml; left out with a note when either is missing)
    gradient_area_vs_Fd.png     mean gradient and orifice area against F/d
    billow_Eh_vs_Fd.png         billow and E_h against F/d
Only numpy and matplotlib (Debian's /usr/bin/python3); metrics.yaml is read by the small
parser below (block mappings, scalars, flow sequences: what valvemetrics writes).
"""
import argparse
import csv
import io
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class ReportError(Exception):
    pass


def _scalar(text):
    text = text.strip()
    if text.startswith('"') and text.endswith('"') and len(text) >= 2:
        return text[1:-1].replace('\\"', '"').replace("\\\\", "\\")
    if text.startswith("[") and text.endswith("]"):
        inner = text[1:-1].strip()
        return [_scalar(x) for x in inner.split(",")] if inner else []
    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return text


def read_metrics_yaml(path):
    """Nested dict from the block-mapping YAML subset valvemetrics writes."""
    root = {}
    stack = [(-1, root)]
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            indent = len(line) - len(line.lstrip(" "))
            key, sep, rest = line.strip().partition(":")
            if not sep:
                raise ReportError(f"{path}:{lineno}: expected 'key: value'")
            while stack and indent <= stack[-1][0]:
                stack.pop()
            parent = stack[-1][1]
            if rest.strip() == "":
                child = {}
                parent[key] = child
                stack.append((indent, child))
            else:
                parent[key] = _scalar(rest)
    return root


def read_series(path):
    with open(path, encoding="utf-8") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if len(rows) < 2:
        raise ReportError(f"{path}: no data rows")
    names = [n.strip() for n in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(names)}


def get(d, *keys, default=float("nan")):
    for k in keys:
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


SYSTOLE = [  # (column, header, path in metrics.yaml, format)
    ("orifice_area_cm2", "Orifice area (cm^2)", ("systole", "orifice_area_cm2"), "%.2f"),
    ("mean_gradient_mmHg", "Mean gradient (mmHg)", ("systole", "mean_gradient_mmHg"), "%.2f"),
    ("peak_gradient_mmHg", "Peak gradient (mmHg)", ("systole", "peak_gradient_mmHg"), "%.2f"),
    ("stroke_volume_ml", "Stroke volume (ml)", ("systole", "stroke_volume_ml"), "%.2f"),
    ("regurgitant_volume_ml", "Regurgitant volume (ml)", ("systole", "regurgitant_volume_ml"), "%.2f"),
]
DIASTOLE = [  # per leaflet, under diastole.leaflet_<c>
    ("geometric_height_cm", "G_h (cm)", "%.2f"),
    ("gh_over_r", "G_h/r", "%.2f"),
    ("billow_cm", "Billow (cm)", "%.2f"),
    ("effective_height_cm", "E_h (cm)", "%.2f"),
    ("effective_height_min_cm", "E_h,min (cm)", "%.2f"),
    ("eh_over_gh", "E_h/G_h", "%.2f"),
    ("ehmin_over_gh", "E_h,min/G_h", "%.2f"),
    ("free_edge_length_cm", "F (cm)", "%.2f"),
    ("f_over_d", "F/d", "%.2f"),
]
SETTINGS = [
    ("grid_n", "Grid (cells)"), ("h_cm", "h (cm)"), ("dt_s", "dt (s)"), ("cycle_s", "Cycle (s)"),
    ("cycles", "Cycles"), ("output_interval_steps", "Output every (steps)"),
]


def fmt(v, f):
    if isinstance(v, (int, float)) and not (isinstance(v, float) and np.isnan(v)):
        return f % v
    return "n/a" if not isinstance(v, str) else v


def setting_text(key, v):
    if key == "grid_n" and isinstance(v, list):
        return "x".join(str(int(x)) for x in v)
    if isinstance(v, float):
        return "%g" % v
    return str(v)


def md_table(headers, rows):
    out = ["| " + " | ".join(headers) + " |", "|" + "|".join("---" for _ in headers) + "|"]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def write_csv(path, headers, rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(headers)
    w.writerows(rows)
    atomic_write(path, buf.getvalue())


def atomic_write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def save_fig(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def load_cases(run_dirs, labels):
    cases = []
    for i, d in enumerate(run_dirs):
        mpath = os.path.join(d, "metrics.yaml")
        if not os.path.isfile(mpath):
            raise ReportError(f"{mpath}: missing (run valvemetrics first)")
        name = labels[i] if labels else os.path.basename(os.path.normpath(d))
        spath = os.path.join(d, "series.csv")
        cases.append({"name": name, "metrics": read_metrics_yaml(mpath),
                      "series": read_series(spath) if os.path.isfile(spath) else None})
    return cases


def leaflet_count(cases):
    n = 0
    for c in cases:
        n = max(n, sum(1 for k in get(c["metrics"], "diastole", default={}) if k.startswith("leaflet_")))
    return n


def plot_waveforms(case, path):
    s = case["series"]
    g_t = get(case["metrics"], "gradient_series", "t_s", default=[])
    g_p = get(case["metrics"], "gradient_series", "dp_mmHg", default=[])
    has_dp = isinstance(g_t, list) and isinstance(g_p, list) and len(g_t) == len(g_p) and len(g_t) > 1
    if has_dp:
        fig, (ax, axg) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1], "hspace": 0.45})
    else:
        fig, ax = plt.subplots(figsize=(8, 4.2))
    t = s["t_s"]
    ax.plot(t, s["P_LV_mmHg"], label="P_LV (mmHg)", color="tab:red")
    ax.plot(t, s["P_Ao_mmHg"], label="P_Ao (mmHg)", color="tab:blue")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("pressure (mmHg)")
    ax2 = ax.twinx()
    ax2.plot(t, s["Q_outlet_ml_per_s"], label="Q outlet (ml/s)", color="tab:green", lw=1.0)
    ax2.axhline(0.0, color="0.6", lw=0.6)
    ax2.set_ylabel("flow Q (ml/s)")
    w = get(case["metrics"], "systole", "stroke_window_s", default=None)
    if isinstance(w, list) and len(w) == 2:
        ax.axvspan(w[0], w[1], color="tab:green", alpha=0.08, label="stroke-volume window")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=4, fontsize=8,
              frameon=False)
    ax.set_title(f"{case['name']}: LV and aortic pressure, outlet flow")
    ax.grid(alpha=0.3)
    if has_dp:
        axg.plot(g_t, g_p, color="tab:purple", lw=1.0, label="LVOT - STJ lumen-slice pressure")
        w = get(case["metrics"], "systole", "mean_gradient_window_s", default=None)
        mean = get(case["metrics"], "systole", "mean_gradient_mmHg")
        if isinstance(w, list) and len(w) == 2:
            axg.axvspan(w[0], w[1], color="tab:purple", alpha=0.1,
                        label="mean-gradient window (mean %.2f mmHg)" % mean)
        axg.axhline(0.0, color="0.6", lw=0.6)
        axg.set_xlabel("t (s)")
        axg.set_ylabel("gradient (mmHg)")
        axg.set_title("transvalvular gradient")
        axg.grid(alpha=0.3)
        axg.legend(fontsize=8, loc="best")
        ax.tick_params(labelbottom=True)
    save_fig(fig, path)


def plot_vs_fd(cases, specs, title, path):
    fd = np.array([get(c["metrics"], "diastole", "leaflet_1", "f_over_d") for c in cases], float)
    order = np.argsort(fd)
    fig, axes = plt.subplots(1, len(specs), figsize=(5.2 * len(specs), 4))
    for ax, (keys, ylabel, label) in zip(np.atleast_1d(axes), specs):
        y = np.array([get(c["metrics"], *keys) for c in cases], float)
        ax.plot(fd[order], y[order], "o-", label=label)
        for i in order:
            if np.isfinite(fd[i]) and np.isfinite(y[i]):
                ax.annotate(cases[i]["name"], (fd[i], y[i]), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        ax.set_xlabel("free-edge length / annulus diameter F/d (leaflet 1, diastole)")
        ax.set_ylabel(ylabel)
        ax.margins(x=0.15, y=0.12)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    save_fig(fig, path)


def read_vtp_points(path):
    """Points of a .vtp file (python3-vtk9), or None when VTK is not importable."""
    try:
        import vtk  # noqa: F401
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        return None
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pts = r.GetOutput().GetPoints()
    if pts is None:
        raise ReportError(f"{path}: no points")
    return vtk_to_numpy(pts.GetData()).astype(float)


def plot_valve(case, run_dir, path):
    """Leaflets at the systole and diastole frames in the annulus frame (run_info.yaml valve.frame):
    top view (along the axis, coloured by height above the annulus) and side view. Returns False
    when a frame, run_info.yaml or VTK is missing."""
    info_path = os.path.join(run_dir, "run_info.yaml")
    if not os.path.isfile(info_path):
        return False
    frame = get(read_metrics_yaml(info_path), "valve", "frame", default={})
    try:
        c = np.array(frame["centre"], float)
        n = np.array(frame["normal"], float)
        e1 = np.array(frame["reference"], float)
    except (KeyError, TypeError, ValueError):
        return False
    n /= np.linalg.norm(n)
    e1 -= e1.dot(n) * n
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    panels = []
    for phase in ("systole", "diastole"):
        f = get(case["metrics"], phase, "frame_file", default="")
        if not isinstance(f, str) or not os.path.isfile(f):
            return False
        X = read_vtp_points(f)
        if X is None:
            return False
        Y = X - c
        panels.append((phase, get(case["metrics"], phase, "frame_time_s"), Y @ e1, Y @ e2, Y @ n))
    fig, ax = plt.subplots(2, 2, figsize=(10.5, 8.5), gridspec_kw={"height_ratios": [1.25, 1]})
    zmin = min(p[4].min() for p in panels)
    zmax = max(p[4].max() for p in panels)
    for col, (phase, t, a, b, z) in enumerate(panels):
        top, side = ax[0][col], ax[1][col]
        sc = top.scatter(a, b, c=z, s=0.3, cmap="viridis", vmin=zmin, vmax=zmax, rasterized=True)
        top.set_aspect("equal")
        top.set_title(f"{phase}, t = {t:.3f} s (along the axis)", fontsize=10)
        top.set_xlabel("reference direction (cm)")
        top.set_ylabel("normal x reference (cm)")
        side.scatter(a, z, c=z, s=0.3, cmap="viridis", vmin=zmin, vmax=zmax, rasterized=True)
        side.axhline(0.0, color="0.5", lw=0.6)
        side.set_aspect("equal")
        side.set_title("side view")
        side.set_xlabel("reference direction (cm)")
        side.set_ylabel("height above the annulus (cm)")
        for a_ in (top, side):
            a_.grid(alpha=0.3)
    fig.colorbar(sc, ax=ax[0].tolist(), shrink=0.8, label="height above the annulus (cm)")
    fig.suptitle(f"{case['name']}: valve at the metric frames")
    save_fig(fig, path)
    return True


def make_report(run_dirs, out, labels=None):
    cases = load_cases(run_dirs, labels)
    os.makedirs(out, exist_ok=True)
    nleaf = max(1, leaflet_count(cases))

    sys_headers = ["Case"] + [h for _, h, _, _ in SYSTOLE]
    sys_rows = [[c["name"]] + [fmt(get(c["metrics"], *p), f) for _, _, p, f in SYSTOLE] for c in cases]
    dia_headers = ["Case"] + [h for _, h, _ in DIASTOLE]
    dia_rows = {leaf: [[c["name"]] + [fmt(get(c["metrics"], "diastole", f"leaflet_{leaf}", k), f)
                                      for k, _, f in DIASTOLE] for c in cases]
                for leaf in range(1, nleaf + 1)}
    set_headers = ["Case"] + [h for _, h in SETTINGS] + ["Systole frame (s)", "Diastole frame (s)",
                                                         "Gradient window (s)", "Frames"]
    set_rows = []
    for c in cases:
        m = c["metrics"]
        gw = get(m, "systole", "mean_gradient_window_s", default=[])
        set_rows.append([c["name"]] + [setting_text(k, get(m, "run", k)) for k, _ in SETTINGS] + [
            fmt(get(m, "systole", "frame_time_s"), "%.6f"), fmt(get(m, "diastole", "frame_time_s"), "%.6f"),
            ("%.4f-%.4f" % tuple(gw)) if isinstance(gw, list) and len(gw) == 2 else "n/a",
            str(get(m, "systole", "mean_gradient_frames", default="n/a"))])

    md = ["# Bicuspid valve sweep: metrics report", "",
          "Metrics as the reference computed them (fsi-spec.md §5): orifice area at mid-systole "
          "(inversion + alpha shape), mean gradient = mean of LVOT minus STJ lumen-slice pressure over "
          "the mid-systolic window, stroke volume = outlet flow integrated over the ejection, "
          "morphology at mid-diastole.", "",
          "## Systole (cf. Table 1)", "", md_table(sys_headers, sys_rows), ""]
    for leaf in range(1, nleaf + 1):
        md += [f"## Diastole, leaflet {leaf}" + (" (cf. Supplementary Table 1)" if leaf == 1 else ""), "",
               md_table(dia_headers, dia_rows[leaf]), ""]
    md += ["## Run settings", "", md_table(set_headers, set_rows), "", "## Plots", ""]

    pngs = []
    for c, d in zip(cases, run_dirs):
        if c["series"] is not None:
            p = f"waveforms_{c['name']}.png"
            plot_waveforms(c, os.path.join(out, p))
            pngs.append(p)
        p = f"valve_{c['name']}.png"
        if plot_valve(c, d, os.path.join(out, p)):
            pngs.append(p)
    plot_vs_fd(cases, [(("systole", "mean_gradient_mmHg"), "mean gradient (mmHg)", "mean gradient"),
                       (("systole", "orifice_area_cm2"), r"orifice area (cm$^2$)", "orifice area")],
               "Systole against free-edge length", os.path.join(out, "gradient_area_vs_Fd.png"))
    plot_vs_fd(cases, [(("diastole", "leaflet_1", "billow_cm"), "billow (cm)", "billow (leaflet 1)"),
                       (("diastole", "leaflet_1", "effective_height_cm"), "E_h (cm)", "E_h (leaflet 1)")],
               "Diastole against free-edge length", os.path.join(out, "billow_Eh_vs_Fd.png"))
    pngs += ["gradient_area_vs_Fd.png", "billow_Eh_vs_Fd.png"]
    md += [f"![{p}]({p})" for p in pngs] + [""]
    atomic_write(os.path.join(out, "report.md"), "\n".join(md))

    write_csv(os.path.join(out, "systole.csv"), ["case"] + [k for k, _, _, _ in SYSTOLE],
              [[c["name"]] + [get(c["metrics"], *p) for _, _, p, _ in SYSTOLE] for c in cases])
    dia_cols = [f"leaflet{leaf}_{k}" for leaf in range(1, nleaf + 1) for k, _, _ in DIASTOLE]
    dia_vals = [[get(c["metrics"], "diastole", f"leaflet_{leaf}", k) for leaf in range(1, nleaf + 1)
                 for k, _, _ in DIASTOLE] for c in cases]
    write_csv(os.path.join(out, "diastole.csv"), ["case"] + dia_cols,
              [[c["name"]] + v for c, v in zip(cases, dia_vals)])
    all_headers = (["case"] + [k for k, _, _, _ in SYSTOLE] + dia_cols + [k for k, _ in SETTINGS])
    all_rows = [[c["name"]] + [get(c["metrics"], *p) for _, _, p, _ in SYSTOLE] + v +
                [setting_text(k, get(c["metrics"], "run", k)) for k, _ in SETTINGS]
                for c, v in zip(cases, dia_vals)]
    write_csv(os.path.join(out, "report.csv"), all_headers, all_rows)
    return os.path.join(out, "report.md")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="run directories holding metrics.yaml and series.csv")
    ap.add_argument("-o", "--out", default="out/report", help="output folder (default out/report)")
    ap.add_argument("--labels", nargs="*", help="case names (default: run directory names)")
    a = ap.parse_args(argv)
    if a.labels and len(a.labels) != len(a.runs):
        print("make_report: error: --labels needs one name per run directory", file=sys.stderr)
        return 2
    try:
        path = make_report(a.runs, a.out, a.labels)
    except (ReportError, KeyError, ValueError, OSError) as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 2
    print(f"make_report: wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
