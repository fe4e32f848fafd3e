"""The sweep's plots (matplotlib, Agg, no global pyplot state) and the fitted time exponent.

* ``rate_vs_separation.png``: solved / certified / verified rate against the separation, one line per m, with
  the relaxed algorithm's requirement 2√3 marked (runs below it are made with ``--allow-below-bound``);
* ``time_vs_m.png``: the run time (plan + checks) against m on log–log axes, with the least-squares fit
  t ≈ c·mᵏ to the median time at each m (the exponent k is also in ``sweep.json``);
* ``cost_gap_vs_m.png``: cost − lower bound, in units of m·r, against m (Theorem 6 bounds it by 4).
The numbers here are doubles for drawing; the verdicts behind them were decided exactly by the certifier.
"""

from __future__ import annotations

import math
from collections import defaultdict

from ..report.figures import png_bytes
from ..model.constants import RELAXED_SEPARATION_FLOAT

RELAXED_SEPARATION = RELAXED_SEPARATION_FLOAT


def _figure(width=6.4, height=4.2):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig, fig.add_subplot(1, 1, 1)


def fitted_exponent(rows: list, column: str = "t_total") -> "dict | None":
    """The exponent k of t ≈ c·mᵏ: least squares of log(median t at m) against log m over the runs that ran
    (medians, so that a run slowed down by a busy machine does not tilt the line); None with < 2 distinct m."""
    import numpy as np

    by_m: dict = defaultdict(list)
    for r in rows:
        if r.get("ran") and r.get(column) and r.get("m"):
            by_m[int(r["m"])].append(float(r[column]))
    if len(by_m) < 2:
        return None
    ms = sorted(by_m)
    k, logc = np.polyfit(np.log(ms), np.log([float(np.median(by_m[m])) for m in ms]), 1)
    return {"column": column, "exponent": round(float(k), 3), "coefficient": float(math.exp(logc)),
            "runs": sum(len(v) for v in by_m.values()), "m": ms, "fitted_to": "median per m"}


def _separations(rows: list) -> list:
    """The separations of the rows, in increasing value (text for rows without one last)."""
    values = {}
    for r in rows:
        values.setdefault(r.get("separation") or "", r.get("separation_value"))
    return sorted(values, key=lambda s: (values[s] is None, values[s] or 0, s))


def _m_axis(ax, rows: list, log: bool) -> None:
    from matplotlib.ticker import NullFormatter, NullLocator

    ms = sorted({int(r["m"]) for r in rows if r.get("m")})
    if log:
        ax.set_xscale("log")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())
    if ms:
        ax.set_xticks(ms, [str(m) for m in ms])


def rate_figure(rows: list):
    """Three panels — solved, certified (the exact certifier), verified (also every decision and lemma check) —
    each the fraction of runs against the separation, one line per m."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10.5, 3.8))
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 3, sharey=True)
    by = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r.get("separation_value") is None or r.get("status") == "lost":
            continue
        by[r["m"]][r["separation_value"]].append(r)
    for ax, column in zip(axes, ("solved", "certified", "verified")):
        for k, m in enumerate(sorted(by)):
            seps = sorted(by[m])
            rate = [sum(bool(r.get(column)) for r in by[m][s]) / len(by[m][s]) for s in seps]
            ax.plot(seps, rate, marker="o", color=f"C{k}", label=f"m={m}")
        ax.axvline(RELAXED_SEPARATION, color="0.4", linewidth=1)
        ax.text(RELAXED_SEPARATION, 1.04, " 2√3", color="0.3", va="bottom", fontsize=8)
        ax.set_xlabel("separation (units of r)")
        ax.set_ylim(-0.05, 1.12)
        ax.set_title(column, fontsize=10)
    axes[0].set_ylabel("fraction of runs")
    if by:
        axes[0].legend(fontsize=7, loc="lower right")
    fig.suptitle("success rate versus separation (below 2√3: --allow-below-bound)", fontsize=10)
    fig.tight_layout()
    return fig


def time_figure(rows: list, fit: "dict | None"):
    fig, ax = _figure()
    ran = [r for r in rows if r.get("ran") and r.get("t_total")]
    seps = _separations(ran)
    for k, sep in enumerate(seps):
        pts = [(r["m"], r["t_total"]) for r in ran if (r.get("separation") or "") == sep]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, color=f"C{k}", alpha=0.6,
                   label=f"separation {sep}" if sep else "runs")
    if fit is not None:
        lo, hi = min(fit["m"]), max(fit["m"])
        xs = [lo * (hi / lo) ** (i / 40) for i in range(41)]
        ax.plot(xs, [fit["coefficient"] * x ** fit["exponent"] for x in xs], color="k", linewidth=1,
                label=f"fit to the medians: t ≈ {fit['coefficient']:.2g}·m^{fit['exponent']:.2f}")
    _m_axis(ax, ran, log=True)
    ax.set_yscale("log")
    ax.set_xlabel("agents m")
    ax.set_ylabel("seconds per run (plan + checks)")
    ax.set_title("time versus m", fontsize=10)
    if ran:
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def cost_gap_figure(rows: list):
    fig, ax = _figure()
    solved = [r for r in rows if r.get("cost_gap_per_mr") is not None]
    seps = _separations(solved)
    for k, sep in enumerate(seps):
        pts = [(r["m"], r["cost_gap_per_mr"]) for r in solved if (r.get("separation") or "") == sep]
        # a small horizontal offset per separation so that the groups do not hide each other
        ax.scatter([p[0] * (1 + 0.02 * (k - (len(seps) - 1) / 2)) for p in pts], [p[1] for p in pts], s=10,
                   color=f"C{k}", alpha=0.6, label=f"separation {sep}" if sep else "runs")
    ax.axhline(4, color="0.4", linewidth=1)
    _m_axis(ax, solved, log=True)
    ax.text(ax.get_xlim()[0], 4, " Theorem 6: cost ≤ lower bound + 4mr", color="0.3", va="bottom", fontsize=8)
    ax.set_xlabel("agents m")
    ax.set_ylabel("(cost − lower bound) / (m·r)")
    ax.set_title("cost gap versus m", fontsize=10)
    if solved:
        ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def write_plots(rows: list, out_dir) -> dict:
    """Draw the three plots into ``out_dir/plots/``; returns ``{"files": [...], "time_fit": fit}``."""
    from pathlib import Path

    from ..jsonio import write_atomic

    plots = Path(out_dir) / "plots"
    fit = fitted_exponent(rows)
    files = []
    for name, fig in (("rate_vs_separation.png", rate_figure(rows)), ("time_vs_m.png", time_figure(rows, fit)),
                      ("cost_gap_vs_m.png", cost_gap_figure(rows))):
        write_atomic(plots / name, png_bytes(fig))
        files.append(f"plots/{name}")
    return {"files": files, "time_fit": fit}
