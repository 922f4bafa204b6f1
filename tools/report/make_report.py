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
    trends_vs_Fd.png            mean gradient, orifice area, stroke volume, regurgitant volume
                                (closing + leakage), billow, E_h and E_h,min against F/d, one
                                panel each (the design question: how long a free edge?)
    systolic_waveforms.png      P_LV - P_Ao and Q_valve over the metric cycle, every case on
                                shared axes
    flow_<case>.png             mid-systole |u| on the two slices through the valve axis (the
                                plane of the commissures and its normal) with the leaflets
                                drawn in, one colour scale for all cases; the closed valve in
                                diastole seen from above (needs python3-vtk9)
metrics.yaml is read with python3-yaml.
"""
import argparse
import csv
import io
import os
import re
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class ReportError(Exception):
    pass


class _Loader(yaml.SafeLoader):
    """YAML 1.2 numbers: yaml-cpp writes 5e-05, which YAML 1.1 reads as a string."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$|^[-+]?\.(?:inf|Inf|INF)$|^\.(?:nan|NaN|NAN)$"),
    list("-+0123456789."))


def read_metrics_yaml(path):
    """metrics.yaml (or run_info.yaml) as nested dicts."""
    try:
        with open(path, encoding="utf-8") as f:
            d = yaml.load(f, Loader=_Loader)
    except yaml.YAMLError as e:
        raise ReportError(f"{path}: {e}".replace("\n", " "))
    if not isinstance(d, dict):
        raise ReportError(f"{path}: not a mapping")
    return d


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
REGURGITATION = [  # under regurgitation (valvemetrics: the diastole before the metric systole)
    ("closing_volume_ml", "Closing volume (ml)", "%.2f"),
    ("closing_volume_percent_of_forward", "Closing (% of forward)", "%.1f"),
    ("leakage_volume_ml", "Leakage volume (ml)", "%.2f"),
    ("leakage_volume_percent_of_forward", "Leakage (% of forward)", "%.1f"),
    ("peak_backflow_ml_per_s", "Peak backflow (ml/s)", "%.1f"),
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


TRENDS = [  # (path in metrics.yaml, axis label, paper threshold lines)
    (("systole", "mean_gradient_mmHg"), "mean gradient (mmHg)", [(12.0, "stenosis above 12"), (8.0, "8")]),
    (("systole", "orifice_area_cm2"), r"orifice area (cm$^2$)", []),
    (("systole", "stroke_volume_ml"), "stroke volume (ml)", []),
    (("systole", "regurgitant_volume_ml"), "regurgitant volume (ml)", []),
    (("diastole", "leaflet_1", "billow_cm"), "billow (cm, leaflet 1)", []),
    (("diastole", "leaflet_1", "effective_height_cm"), "E_h (cm, leaflet 1)", []),
    (("diastole", "leaflet_1", "effective_height_min_cm"), "E_h,min (cm, leaflet 1)", []),
]


def plot_trends(cases, path):
    """The design question at a glance: every metric against F/d, one panel each."""
    fd = np.array([get(c["metrics"], "diastole", "leaflet_1", "f_over_d") for c in cases], float)
    order = [i for i in np.argsort(fd) if np.isfinite(fd[i])]
    fig, axes = plt.subplots(2, 4, figsize=(17, 7.6))
    axes = axes.ravel()
    for ax, (keys, label, lines) in zip(axes, TRENDS):
        y = np.array([get(c["metrics"], *keys) for c in cases], float)
        ax.plot(fd[order], y[order], "o-", color="tab:blue", ms=4)
        if keys[-1] == "regurgitant_volume_ml":
            for k, lab, col in (("closing_volume_ml", "closing", "tab:orange"),
                                ("leakage_volume_ml", "leakage", "tab:green")):
                z = np.array([get(c["metrics"], "regurgitation", k) for c in cases], float)
                ax.plot(fd[order], z[order], "s--", color=col, ms=3, lw=0.8, label=lab)
            ax.legend(fontsize=7)
        for v, lab in lines:
            ax.axhline(v, color="0.5", lw=0.7, ls=":")
            ax.annotate(lab, (ax.get_xlim()[0], v), fontsize=7, color="0.4", xytext=(2, 2),
                        textcoords="offset points")
        for i in order:
            if np.isfinite(y[i]):
                ax.annotate(cases[i]["name"].split("-")[0].replace("bicuspid_", ""), (fd[i], y[i]),
                            fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("F/d (leaflet 1, diastole)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].axis("off")
    fig.suptitle("Metrics against the free-edge length (F/d)")
    fig.tight_layout()
    save_fig(fig, path)


def plot_systolic_waveforms(cases, path):
    """P_LV - P_Ao and Q_valve of every case over the metric cycle, on shared axes."""
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    cmap = plt.get_cmap("viridis")
    fd = [get(c["metrics"], "diastole", "leaflet_1", "f_over_d") for c in cases]
    finite = [v for v in fd if np.isfinite(v)]
    lo, hi = (min(finite), max(finite)) if finite else (0.0, 1.0)
    for c, f in zip(cases, fd):
        s = c["series"]
        if s is None:
            continue
        w = get(c["metrics"], "systole", "cycle_window_s", default=None)
        t = s["t_s"]
        m = np.ones_like(t, bool) if not (isinstance(w, list) and len(w) == 2) else (t >= w[0]) & (t <= w[1])
        col = cmap(0.5 if hi == lo or not np.isfinite(f) else (f - lo) / (hi - lo))
        lab = c["name"].split("-")[0].replace("bicuspid_", "") + (f" (F/d {f:.2f})" if np.isfinite(f) else "")
        a1.plot(t[m], s["P_LV_mmHg"][m] - s["P_Ao_mmHg"][m], color=col, lw=0.9, label=lab)
        q = s.get("Q_valve_ml_per_s", s.get("Q_outlet_ml_per_s"))
        a2.plot(t[m], q[m], color=col, lw=0.9)
    a1.axhline(0.0, color="0.5", lw=0.6)
    a2.axhline(0.0, color="0.5", lw=0.6)
    a1.set_ylabel("P_LV - P_Ao (mmHg)")
    a2.set_ylabel("Q_valve (ml/s)")
    a2.set_xlabel("t (s)")
    a1.set_title("Transvalvular pressure difference and valve flow over the metric cycle")
    a1.legend(fontsize=7, ncol=3, loc="upper left")
    for a in (a1, a2):
        a.grid(alpha=0.3)
    save_fig(fig, path)


def read_vti(path):
    """Origin, spacing, cell counts and the cell arrays of a .vti (python3-vtk9)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    im = r.GetOutput()
    n = [d - 1 for d in im.GetDimensions()]
    arrays = {}
    cd = im.GetCellData()
    for i in range(cd.GetNumberOfArrays()):
        a = cd.GetArray(i)
        v = vtk_to_numpy(a).astype(float)
        shape = (n[2], n[1], n[0]) + ((a.GetNumberOfComponents(),) if a.GetNumberOfComponents() > 1 else ())
        arrays[a.GetName()] = v.reshape(shape)  # index [k, j, i(, component)]
    return np.array(im.GetOrigin(), float), float(im.GetSpacing()[0]), n, arrays


def sample_cells(values, origin, h, pts):
    """Trilinear interpolation of cell-centred values[k, j, i] at points (N x 3); NaN outside."""
    n = np.array(values.shape[:3][::-1])
    q = (pts - origin) / h - 0.5
    i0 = np.floor(q).astype(int)
    f = q - i0
    out = np.zeros((len(pts),) + values.shape[3:])
    ok = np.all((i0 >= 0) & (i0 + 1 < n), axis=1)
    for dx in (0, 1):
        for dy in (0, 1):
            for dz in (0, 1):
                ii = np.clip(i0 + np.array([dx, dy, dz]), 0, n - 1)
                w = ((f[:, 0] if dx else 1 - f[:, 0]) * (f[:, 1] if dy else 1 - f[:, 1]) *
                     (f[:, 2] if dz else 1 - f[:, 2]))
                v = values[ii[:, 2], ii[:, 1], ii[:, 0]]
                out += (w[:, None] if v.ndim > 1 else w) * v
    out[~ok] = np.nan
    return out


def nearest_frame(pvd_path, t, prefix=None):
    """File (absolute) of the .pvd frame nearest to t (and whose name starts with prefix)."""
    import xml.etree.ElementTree as ET
    base = os.path.dirname(pvd_path)
    best = None
    for ds in ET.parse(pvd_path).getroot().iter("DataSet"):
        f = ds.get("file")
        if prefix and not os.path.basename(f).startswith(prefix):
            continue
        dt = abs(float(ds.get("timestep")) - t)
        if best is None or dt < best[0]:
            best = (dt, os.path.join(base, f), float(ds.get("timestep")))
    return best


def annulus_frame(run_dir):
    frame = get(read_metrics_yaml(os.path.join(run_dir, "run_info.yaml")), "valve", "frame", default={})
    c = np.array(frame["centre"], float)
    n = np.array(frame["normal"], float)
    e1 = np.array(frame["reference"], float)
    n /= np.linalg.norm(n)
    e1 -= e1.dot(n) * n
    e1 /= np.linalg.norm(e1)
    return c, n, e1, np.cross(n, e1)


SLICE_HALF_WIDTH_CM, SLICE_BELOW_CM, SLICE_ABOVE_CM, SLICE_STEP_CM = 2.2, 2.0, 4.0, 0.025


def flow_slices(case, run_dir):
    """The mid-systole |u| on the plane of the commissures (axis, reference) and on its normal
    plane (axis, axis x reference), the leaflet points near each plane, and the diastole frame;
    None when a file or VTK is missing."""
    try:
        import vtk  # noqa: F401
        c, n, e1, e2 = annulus_frame(run_dir)
    except (ImportError, OSError, KeyError, TypeError, ValueError, ReportError):
        return None
    t_sys = get(case["metrics"], "systole", "frame_time_s")
    pvd = os.path.join(run_dir, "fields.pvd")
    valve_sys = get(case["metrics"], "systole", "frame_file", default="")
    valve_dia = get(case["metrics"], "diastole", "frame_file", default="")
    if not (os.path.isfile(pvd) and np.isfinite(t_sys) and os.path.isfile(str(valve_sys))
            and os.path.isfile(str(valve_dia))):
        return None
    fr = nearest_frame(pvd, t_sys)
    if fr is None or not os.path.isfile(fr[1]):
        return None
    origin, h, _, arrays = read_vti(fr[1])
    if "u" not in arrays:
        return None
    a = np.arange(-SLICE_HALF_WIDTH_CM, SLICE_HALF_WIDTH_CM + 1e-9, SLICE_STEP_CM)
    z = np.arange(-SLICE_BELOW_CM, SLICE_ABOVE_CM + 1e-9, SLICE_STEP_CM)
    A, Z = np.meshgrid(a, z)
    Xs = read_vtp_points(valve_sys) - c
    out = {"time": fr[2], "extent": [a[0], a[-1], z[0], z[-1]], "planes": []}
    for e, name in ((e1, "plane of the commissures"), (e2, "normal plane")):
        pts = c + A.reshape(-1, 1) * e + Z.reshape(-1, 1) * n
        u = sample_cells(arrays["u"], origin, h, pts)
        speed = np.linalg.norm(u, axis=1).reshape(A.shape)
        if "lumen" in arrays:
            lum = sample_cells(arrays["lumen"], origin, h, pts).reshape(A.shape)
            speed[~(lum > 0.5)] = np.nan
        off = Xs @ np.cross(n, e)  # distance of each leaflet point from the plane
        near = np.abs(off) < 0.5 * h
        out["planes"].append((name, speed, Xs[near] @ e, Xs[near] @ n))
    Xd = read_vtp_points(valve_dia) - c
    out["diastole"] = (get(case["metrics"], "diastole", "frame_time_s"), Xd @ e1, Xd @ e2, Xd @ n)
    return out


def plot_flow_slices(cases, run_dirs, out):
    """flow_<case>.png for every case with fields and frames; one |u| scale over all cases."""
    data = [(c, flow_slices(c, d)) for c, d in zip(cases, run_dirs)]
    speeds = [np.nanmax(p[1]) for _, s in data if s for p in s["planes"] if np.isfinite(p[1]).any()]
    if not speeds:
        return []
    vmax = max(speeds)
    pngs = []
    for c, s in data:
        if not s:
            continue
        fig, ax = plt.subplots(1, 3, figsize=(15, 5.6), gridspec_kw={"width_ratios": [1, 1, 1.05]})
        for a_, (name, speed, pa, pz) in zip(ax[:2], s["planes"]):
            im = a_.imshow(speed, origin="lower", extent=s["extent"], cmap="inferno", vmin=0, vmax=vmax,
                           aspect="equal")
            a_.plot(pa, pz, ".", color="cyan", ms=1.0)
            a_.axhline(0.0, color="0.7", lw=0.5, ls=":")
            a_.set_title(f"{name}, t = {s['time']:.3f} s", fontsize=10)
            a_.set_xlabel("across the axis (cm)")
            a_.set_ylabel("along the axis, from the annulus (cm)")
        fig.colorbar(im, ax=ax[:2].tolist(), shrink=0.8, label="|u| (cm/s), same scale for every case")
        t, x, y, zz = s["diastole"]
        sc = ax[2].scatter(x, y, c=zz, s=0.5, cmap="viridis", rasterized=True)
        ax[2].set_aspect("equal")
        ax[2].set_title(f"closed valve from above, t = {t:.3f} s", fontsize=10)
        ax[2].set_xlabel("toward the commissure (cm)")
        ax[2].set_ylabel("axis x reference (cm)")
        fig.colorbar(sc, ax=ax[2], shrink=0.8, label="height above the annulus (cm)")
        fig.suptitle(f"{c['name']}: mid-systole flow and the closed valve")
        p = f"flow_{c['name']}.png"
        save_fig(fig, os.path.join(out, p))
        pngs.append(p)
    return pngs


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


DESIGN_F_OVER_D = re.compile(r"_(\d+(?:\.\d+)?)d(?:-|$)")  # bicuspid_1.57d-coarse -> 1.57
STENOSIS_MMHG = 12.0     # the paper's stenosis threshold (mean gradient)
LOW_GRADIENT_MMHG = 8.0  # "sustained gradients below 8 mmHg" for 1.57d and longer
LEAK_PERCENT = 2.0       # leakage (closed valve) above 2 % of the forward volume counts as regurgitation


def design_f_over_d(name):
    """The free-edge rest length over d that a paper case is named for (None for the variants)."""
    m = DESIGN_F_OVER_D.search(name)
    return float(m.group(1)) if m else None


def mean_leaflets(m, key):
    vals = [get(m, "diastole", f"leaflet_{c}", key) for c in (1, 2)]
    vals = [v for v in vals if isinstance(v, (int, float)) and v == v]
    return sum(vals) / len(vals) if vals else float("nan")


def paper_conclusions(cases):
    """The paper's four conclusions, each checked against the cases present: a markdown list of
    (conclusion, verdict, the numbers). A verdict is 'reproduced', 'not reproduced' or 'not
    tested' (no case of that kind ran yet)."""
    rows = []
    by_fd = sorted(((design_f_over_d(c["name"]), c) for c in cases if design_f_over_d(c["name"])),
                   key=lambda x: x[0])
    grad = lambda c: get(c["metrics"], "systole", "mean_gradient_mmHg")
    listing = lambda cs: ", ".join(f"{fd:g}d {grad(c):.1f}" for fd, c in cs)

    short = [(fd, c) for fd, c in by_fd if fd <= 1.3]
    long_ = [(fd, c) for fd, c in by_fd if fd >= 1.57]
    if short:
        ok = all(grad(c) > STENOSIS_MMHG for _, c in short)
        rows.append(("Stenosis (mean gradient > 12 mmHg) at free-edge lengths of 1.3d or less",
                     "reproduced" if ok else "not reproduced", f"mean gradient (mmHg): {listing(short)}"))
    else:
        rows.append(("Stenosis (mean gradient > 12 mmHg) at free-edge lengths of 1.3d or less",
                     "not tested", "no case of 1.3d or less"))
    if long_:
        ok = all(grad(c) < LOW_GRADIENT_MMHG for _, c in long_)
        g = [grad(c) for _, c in long_]
        rows.append(("Sustained gradients below 8 mmHg, and little change, at 1.57d and longer",
                     "reproduced" if ok else "not reproduced",
                     f"mean gradient (mmHg): {listing(long_)}; spread {max(g) - min(g):.1f}"))
    else:
        rows.append(("Sustained gradients below 8 mmHg, and little change, at 1.57d and longer",
                     "not tested", "no case of 1.57d or longer"))
    c14 = [(fd, c) for fd, c in by_fd if abs(fd - 1.4) < 1e-9]
    if c14 and long_:
        g14 = grad(c14[0][1])
        ok = max(grad(c) for _, c in long_) < g14 <= STENOSIS_MMHG
        rows.append(("1.4d slightly higher than the longer valves (not stenotic)",
                     "reproduced" if ok else "not reproduced",
                     f"1.4d {g14:.1f} mmHg against {listing(long_)}"))
    else:
        rows.append(("1.4d slightly higher than the longer valves (not stenotic)", "not tested",
                     "needs 1.4d and a case of 1.57d or longer"))
    depth = [(fd, -mean_leaflets(c["metrics"], "billow_cm")) for fd, c in by_fd]
    if len(depth) >= 3:
        ok = all(b2 >= b1 for (_, b1), (_, b2) in zip(depth, depth[1:]))
        rows.append(("Billow grows with the free-edge length",
                     "reproduced" if ok else "not reproduced",
                     "billow below the annulus (cm, mean of the leaflets): " +
                     ", ".join(f"{fd:g}d {b:.2f}" for fd, b in depth)))
    else:
        rows.append(("Billow grows with the free-edge length", "not tested", "needs three F/d cases"))
    leak = [(c["name"], get(c["metrics"], "regurgitation", "leakage_volume_ml"),
             get(c["metrics"], "regurgitation", "leakage_volume_percent_of_forward")) for c in cases]
    leak = [x for x in leak if x[2] == x[2]]
    if leak:
        ok = all(p <= LEAK_PERCENT for _, _, p in leak)
        rows.append(("No apparent regurgitation in any case (leakage through the closed valve at "
                     f"most {LEAK_PERCENT:g} % of the forward volume)",
                     "reproduced" if ok else "not reproduced",
                     "leakage: " + ", ".join(f"{n} {v:.2f} ml ({p:.1f} %)" for n, v, p in leak)))
    return ["## The paper's conclusions, checked", "",
            "Each of the paper's conclusions against the cases in this report (design F/d from the "
            "case name; the thresholds are the paper's).", "",
            md_table(["Conclusion", "Here", "Numbers"], [list(r) for r in rows]), ""]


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
    reg_headers = ["Case"] + [h for _, h, _ in REGURGITATION]
    reg_rows = [[c["name"]] + [fmt(get(c["metrics"], "regurgitation", k), f) for k, _, f in REGURGITATION]
                for c in cases]
    md += ["## Regurgitation", "",
           "The backflow of the diastole before the metric systole, split as in valve testing: the "
           "closing volume flows back while the valve closes, the leakage volume through the closed "
           "valve (valvemetrics `flow.closed_below_ml_per_s`).", "",
           md_table(reg_headers, reg_rows), ""]
    md += paper_conclusions(cases)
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
    plot_trends(cases, os.path.join(out, "trends_vs_Fd.png"))
    pngs.insert(0, "trends_vs_Fd.png")
    if any(c["series"] is not None for c in cases):
        plot_systolic_waveforms(cases, os.path.join(out, "systolic_waveforms.png"))
        pngs.insert(1, "systolic_waveforms.png")
    pngs += plot_flow_slices(cases, run_dirs, out)
    md += [f"![{p}]({p})" for p in pngs] + [""]
    atomic_write(os.path.join(out, "report.md"), "\n".join(md))

    write_csv(os.path.join(out, "systole.csv"), ["case"] + [k for k, _, _, _ in SYSTOLE],
              [[c["name"]] + [get(c["metrics"], *p) for _, _, p, _ in SYSTOLE] for c in cases])
    dia_cols = [f"leaflet{leaf}_{k}" for leaf in range(1, nleaf + 1) for k, _, _ in DIASTOLE]
    dia_vals = [[get(c["metrics"], "diastole", f"leaflet_{leaf}", k) for leaf in range(1, nleaf + 1)
                 for k, _, _ in DIASTOLE] for c in cases]
    write_csv(os.path.join(out, "diastole.csv"), ["case"] + dia_cols,
              [[c["name"]] + v for c, v in zip(cases, dia_vals)])
    all_headers = (["case"] + [k for k, _, _, _ in SYSTOLE] + [k for k, _, _ in REGURGITATION] + dia_cols +
                   [k for k, _ in SETTINGS])
    all_rows = [[c["name"]] + [get(c["metrics"], *p) for _, _, p, _ in SYSTOLE] +
                [get(c["metrics"], "regurgitation", k) for k, _, _ in REGURGITATION] + v +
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
