#!/usr/bin/python3
"""Plot an aortic run's series.csv (P_LV, P_Ao, P_Wk in mmHg; Q_inlet, Q_outlet, Q_valve in
ml/s) and print the flow summary: peak forward Q_outlet, forward (stroke) and backward volume
per column, integrated with the trapezoid rule over the rows present.

    /usr/bin/python3 fsirun/aortic/plot_series.py out/runs/demo [out.png]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/series.png"
    with open(run + "/series.csv") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:] if len(r) == len(rows[0])])
    col = {name: data[:, i] for i, name in enumerate(head)}
    t = col["t_s"]
    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for k in ("P_LV_mmHg", "P_Ao_mmHg", "P_Wk_mmHg"):
        a.plot(t, col[k], label=k)
    a.set_ylabel("mmHg")
    a.legend()
    for k in ("Q_inlet_ml_per_s", "Q_outlet_ml_per_s", "Q_valve_ml_per_s"):
        b.plot(t, col[k], label=k)
    b.set_ylabel("ml/s")
    b.set_xlabel("t (s)")
    b.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"{out}: {len(t)} rows, t {t[0]:.5f} .. {t[-1]:.5f} s")
    for k in ("Q_inlet_ml_per_s", "Q_outlet_ml_per_s", "Q_valve_ml_per_s"):
        q = col[k]
        fwd = np.trapz(np.maximum(q, 0), t)
        bwd = np.trapz(np.minimum(q, 0), t)
        print(f"  {k}: peak {q.max():.2f}, min {q.min():.2f} ml/s; forward volume {fwd:.3f} ml, backward {bwd:.3f} ml")


if __name__ == "__main__":
    main()
