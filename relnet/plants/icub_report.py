"""The iCub study's table and figure (:mod:`relnet.plants.icub_study`): the rotor beside
the iCub at each experiment and gain, from the stored trials."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, Iterable, List

import numpy as np
from matplotlib.figure import Figure

#: The columns of the table: (measure, heading, experiments it is shown for).
COLUMNS = (("rmse", "RMSE", ("step", "dtp", "sine")),
           ("rise_time_s", "rise time (s)", ("step",)),
           ("overshoot", "overshoot", ("step",)),
           ("steady_state_error", "rest error", ("step",)),
           ("saturated_fraction", "at 100 deg/s", ("step", "dtp", "sine")))


def _cell(values: List[Any]) -> str:
    """Mean ± standard deviation of the finite values (and how many were not)."""
    finite = [float(v) for v in values if v is not None and np.isfinite(v)]
    if not finite:
        return "n/a"
    lost = len(values) - len(finite)
    return f"{np.mean(finite):.3f} ± {np.std(finite):.3f}" + (f" ({lost} n/a)" if lost else "")


def table(rows: Iterable[Dict[str, Any]]) -> str:
    """One markdown table per experiment: rotor and iCub at each gain, mean ± sd over
    the chips and seeds."""
    rows = list(rows)
    out = []
    for experiment in ("step", "dtp", "sine"):
        shown = [c for c in COLUMNS if experiment in c[2]]
        n = len({(r["chip_seed"], r["seed"]) for r in rows if r["experiment"] == experiment})
        out.append(f"**{experiment}** (mean ± sd over {n} chip × seed trials)\n")
        out.append("| Kp | plant | " + " | ".join(h for _, h, _ in shown) + " |")
        out.append("|---|---|" + "---|" * len(shown))
        for kp in sorted({r["kp"] for r in rows}):
            for plant in ("rotor", "icub"):
                these = [r for r in rows if (r["experiment"], r["kp"], r["plant"]) ==
                         (experiment, kp, plant)]
                if these:
                    cells = [_cell([r.get(key) for r in these]) for key, _, _ in shown]
                    out.append(f"| {kp:g} | {plant} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out).rstrip()


def draw(rows: Iterable[Dict[str, Any]], path: Path, chip_seed: int = 1,
         seed: int = 1) -> Path:
    """The step at each gain and DTP at Kp 100, chip ``chip_seed``, seed ``seed``: the
    rotor dashed, the iCub solid, the target in black. Written to ``path`` (PNG)."""
    rows = [r for r in rows if (r["chip_seed"], r["seed"]) == (chip_seed, seed)]
    fig = Figure(figsize=(8.0, 3.0))
    step, dtp = fig.subplots(1, 2)
    for k, kp in enumerate(sorted({r["kp"] for r in rows})):
        for r in rows:
            if r["kp"] == kp and r["experiment"] == "step":
                icub = r["plant"] == "icub"
                step.plot(r["t"], r["position"], color=f"C{k}", ls="-" if icub else "--",
                          lw=1.0, label=f"{r['plant']} Kp {kp:g}")
            if r["kp"] == kp == 100 and r["experiment"] == "dtp":
                dtp.plot(r["t"], r["position"], color="C1", ls="-" if r["plant"] == "icub"
                         else "--", lw=1.0, label=r["plant"])
    for axes, experiment in ((step, "step"), (dtp, "dtp")):
        target = next((r for r in rows if r["experiment"] == experiment), None)
        if target is not None:
            axes.plot(target["t"], target["target"], color="k", lw=0.6)
        axes.set_xlabel("time (s)")
        axes.set_title(f"{experiment}, chip {chip_seed}, seed {seed}"
                       + (", Kp 100" if experiment == "dtp" else ""), fontsize=8)
        axes.legend(fontsize=6, ncol=2 if experiment == "step" else 1)
    step.set_ylabel("position (normalised)")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    return path
