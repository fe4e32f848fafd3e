"""Figures of the report (matplotlib, Agg, no global pyplot state): drawn from Instance / Plan / trace JSON only.

Floats appear here for drawing, never for a verdict: every number is converted with its kernel's ``to_float``.

* :func:`instance_figure` — obstacles, start discs, goal discs, optionally the √5·r clearance band and the
  √3·r half-separation circles (two of them are disjoint exactly when the points are ≥ 2√3·r apart);
* :func:`plan_figure` — every move's path, coloured by branch, the added segment of each 6(a)/6(b) move thick and
  its junction marked;
* :func:`lemma_figure` — the configurations of Lemmas 1, 2 and 4 at their tight points (the paper's Figs. 4 and 5,
  with Lemma 4's cap region and its corners C, D = (3, ±√3) for A = (0, 0), B = (2, 0));
* :func:`counterexample_figure` — a counterexample instance (search) or lemma configuration (proofs);
* :func:`cost_figure` — cost − lower bound against Theorem 6's 4mr per instance.
"""

from __future__ import annotations

import io
import math

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, Polygon, Rectangle

from ..model import Arc, Instance, Plan
from ..model.constants import CLEARANCE_FLOAT, LEMMA2_SHARP_SEPARATION_FLOAT, RELAXED_SEPARATION_FLOAT
from ..numbers import get_kernel
from .values import kernel_of

BRANCH_COLORS = {"5": "#1f77b4", "6a": "#ff7f0e", "6b": "#d62728"}
BRANCH_LABELS = {"5": "step 5 (own path γ_j)", "6a": "step 6(a): [s_i, γ_j(t)] + rest of γ_j",
                 "6b": "step 6(b): [s_i, γ_j(t′)] + rest of γ_j"}
START_COLOR, GOAL_COLOR, OBSTACLE_COLOR = "#2ca02c", "#9467bd", "#7f7f7f"
DPI = 110


def fnum(v) -> float:
    """A number of any kernel, or exact text of the number grammar, as a double (for drawing only)."""
    if isinstance(v, str):
        K = get_kernel("exact")
        return K.to_float(K.num(v))
    K = kernel_of(v)
    return K.to_float(K.num(v) if K.name == "exact" else v)


def fpt(p) -> tuple:
    return (fnum(p[0]), fnum(p[1]))


def png_bytes(fig: Figure) -> bytes:
    """PNG bytes; the ``Software`` metadata is dropped so the same figure gives the same bytes."""
    FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    return buf.getvalue()


# ----- pieces ------------------------------------------------------------------------------------------------
def arc_points(start, center, end, ccw: bool, n: int = 48) -> list:
    """Points along an arc from ``start`` round ``center`` to ``end`` (floats), turning ccw when ``ccw``."""
    (sx, sy), (cx, cy), (ex, ey) = start, center, end
    rho = math.hypot(sx - cx, sy - cy)
    a0, a1 = math.atan2(sy - cy, sx - cx), math.atan2(ey - cy, ex - cx)
    if ccw:
        while a1 < a0:
            a1 += 2 * math.pi
    else:
        while a1 > a0:
            a1 -= 2 * math.pi
    k = max(2, int(n * abs(a1 - a0) / math.pi) + 2)
    return [(cx + rho * math.cos(a0 + (a1 - a0) * i / (k - 1)), cy + rho * math.sin(a0 + (a1 - a0) * i / (k - 1)))
            for i in range(k)]


def path_pieces_xy(path) -> list:
    """A plan path as a list of polylines (floats), one per piece."""
    out, cur = [], fpt(path.start)
    for pc in path.pieces:
        to = fpt(pc.to)
        if isinstance(pc, Arc):
            out.append(arc_points(cur, fpt(pc.center), to, pc.ccw))
        else:
            out.append([cur, to])
        cur = to
    return out


def _extent(instance: Instance, extra=()) -> tuple:
    pts = [fpt(p) for p in instance.starts] + [fpt(p) for p in instance.goals] + list(extra)
    for poly in instance.obstacles:
        pts += [fpt(p) for p in poly]
    if instance.bounds is not None:
        pts += [fpt(instance.bounds[0]), fpt(instance.bounds[1])]
    if not pts:
        return (-1.0, 1.0, -1.0, 1.0)
    r = fnum(instance.radius)
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    pad = 2.0 * r  # room for the √3·r circles and the start/goal discs
    return (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)


def _figsize(ext: tuple, width: float = 8.0) -> tuple:
    w, h = ext[1] - ext[0], ext[3] - ext[2]
    ratio = min(1.6, max(0.3, h / w if w > 0 else 1.0))
    return (width, width * ratio + 1.3)  # room below for the legend


def _draw_world(ax, instance: Instance, margins: bool, labels: bool, faint: bool = False) -> None:
    r = fnum(instance.radius)
    for k, shape in enumerate(instance.obstacle_shapes()):  # as given: holes drawn as holes, not cut pieces
        style = dict(facecolor=OBSTACLE_COLOR, edgecolor="#404040", alpha=0.75, lw=0.8, zorder=1,
                     label="obstacle" if k == 0 else None)
        if not shape.holes:
            ax.add_patch(Polygon([fpt(p) for p in shape.shell], closed=True, **style))
            continue
        from matplotlib.path import Path as MplPath
        from matplotlib.patches import PathPatch

        verts, codes = [], []
        for h, ring in enumerate([shape.shell] + list(shape.holes)):
            pts = [fpt(p) for p in ring]
            area2 = sum(a[0] * b[1] - a[1] * b[0] for a, b in zip(pts, pts[1:] + pts[:1]))
            if (area2 > 0) == (h > 0):  # shell counter-clockwise, holes clockwise: matplotlib's fill rule
                pts = pts[::-1]
            verts += pts + [pts[0]]
            codes += [MplPath.MOVETO] + [MplPath.LINETO] * (len(pts) - 1) + [MplPath.CLOSEPOLY]
        ax.add_patch(PathPatch(MplPath(verts, codes), **style))
    if instance.bounds is not None:
        (x0, y0), (x1, y1) = fpt(instance.bounds[0]), fpt(instance.bounds[1])
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black", lw=1.2, zorder=1,
                               label="workspace bounds"))
    if margins and instance.obstacles:
        _clearance_band(ax, instance, r)
    alpha = 0.18 if faint else 0.35
    for i, s in enumerate(instance.starts):
        x, y = fpt(s)
        ax.add_patch(Circle((x, y), r, facecolor=START_COLOR, edgecolor=START_COLOR, alpha=alpha, lw=1, zorder=2,
                            label="start disc (radius r)" if i == 0 else None))
        if labels:
            ax.annotate(f"s{i}", (x, y), ha="center", va="center", fontsize=7, color="#0b4d0b", zorder=6)
    for i, g in enumerate(instance.goals):
        x, y = fpt(g)
        ax.add_patch(Circle((x, y), r, facecolor="none", edgecolor=GOAL_COLOR, lw=1.4, ls="-", zorder=2,
                            alpha=0.6 if faint else 1.0, label="goal disc (radius r)" if i == 0 else None))
        if labels:
            ax.annotate(f"τ{i}", (x, y - 0.45 * r), ha="center", va="center", fontsize=7, color="#4b2a70",
                        zorder=6)
    if margins:
        half = RELAXED_SEPARATION_FLOAT / 2 * r
        for i, p in enumerate(list(instance.starts) + list(instance.goals)):
            ax.add_patch(Circle(fpt(p), half, fill=False, edgecolor="#555555", lw=0.6, ls=":", zorder=1,
                                label="√3·r circles (disjoint ⇔ separation ≥ 2√3·r)" if i == 0 else None))


def _clearance_band(ax, instance: Instance, r: float) -> None:
    """The √5·r offset of the obstacles (shapely buffer, display only: validation decides clearance exactly)."""
    from shapely.geometry import Polygon as ShapelyPolygon
    from shapely.ops import unary_union

    union = unary_union([ShapelyPolygon([fpt(p) for p in poly]).buffer(0) for poly in instance.obstacles])
    band = union.buffer(CLEARANCE_FLOAT * r, quad_segs=32)
    geoms = list(getattr(band, "geoms", [band]))
    for k, g in enumerate(geoms):
        xs, ys = g.exterior.xy
        ax.plot(list(xs), list(ys), color="#8c564b", lw=0.8, ls="--", zorder=1,
                label="√5·r from obstacles (starts/goals must stay outside)" if k == 0 else None)
        for hole in g.interiors:  # the band inside a polygon's hole
            xs, ys = hole.xy
            ax.plot(list(xs), list(ys), color="#8c564b", lw=0.8, ls="--", zorder=1)


def _finish(ax, ext, title: str, legend_loc: str = "upper left") -> None:
    ax.set_xlim(ext[0], ext[1])
    ax.set_ylim(ext[2], ext[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(title, fontsize=11)
    ax.grid(True, lw=0.3, alpha=0.5)
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.figure.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=7.5, frameon=False)


# ----- the figures -----------------------------------------------------------------------------------------------
def instance_figure(instance: Instance, title: str, margins: bool = True) -> Figure:
    ext = _extent(instance)
    fig = Figure(figsize=_figsize(ext), layout="constrained")
    ax = fig.add_subplot()
    _draw_world(ax, instance, margins=margins, labels=instance.m <= 40)
    _finish(ax, ext, title)
    return fig


def branches_of(plan: Plan, trace: "dict | None") -> list:
    """The branch ("5" / "6a" / "6b") of each move: from the trace's iterations, else the plan's ``info``."""
    out = []
    iterations = (trace or {}).get("iterations", [])
    for k, mv in enumerate(plan.moves):
        branch = None
        if k < len(iterations):
            branch = iterations[k].get("branch")
        if branch is None:
            branch = (mv.info or {}).get("branch")
        out.append(str(branch) if branch is not None else "5")
    return out


def _gamma_j(trace: dict, iteration: dict):
    """γ_j of an iteration (the standalone agent's assigned path) as a model Path, or None if not recorded."""
    j = iteration.get("standalone_agent")
    for a in iteration.get("assignment", []) or []:
        if a.get("agent") == j and a.get("path") is not None:
            try:
                raw = trace["paths"][int(a["path"])]
                return Plan.from_json({"moves": [{"agent": 0, "goal": 0, "path": raw}]}, "trace").moves[0].path
            except (KeyError, IndexError, TypeError, ValueError):
                return None
    return None


def plan_figure(instance: Instance, plan: Plan, trace: "dict | None", title: str) -> Figure:
    """Paths of the plan; for 6(a)/6(b) moves the added straight piece [s_i, junction] is drawn thick."""
    all_xy = []
    per_move = []
    for mv in plan.moves:
        pieces = path_pieces_xy(mv.path)
        per_move.append(pieces)
        for poly in pieces:
            all_xy += poly
    ext = _extent(instance, all_xy)
    fig = Figure(figsize=_figsize(ext), layout="constrained")
    ax = fig.add_subplot()
    _draw_world(ax, instance, margins=False, labels=instance.m <= 40, faint=True)
    branches = branches_of(plan, trace)
    counts = {"5": 0, "6a": 0, "6b": 0}
    r = fnum(instance.radius)
    iterations = (trace or {}).get("iterations", [])
    for k, branch in enumerate(branches):
        if branch not in ("6a", "6b") or k >= len(iterations):
            continue
        gamma = _gamma_j(trace, iterations[k])
        if gamma is not None:  # the standalone agent's path γ_j that the mover joins
            for poly in path_pieces_xy(gamma):
                ax.plot([p[0] for p in poly], [p[1] for p in poly], color="#555555", lw=1.0, ls="--", zorder=3)
        tau = iterations[k].get("standalone_goal")
        if branch == "6b" and tau is not None and 0 <= int(tau) < len(instance.goals):  # eq. 9: |γ_j(t′) − τ| = 2r
            ax.add_patch(Circle(fpt(instance.goals[int(tau)]), 2 * r, fill=False, edgecolor=BRANCH_COLORS["6b"],
                                lw=0.9, ls=":", zorder=3))
    for order, (mv, pieces, branch) in enumerate(zip(plan.moves, per_move, branches), start=1):
        color = BRANCH_COLORS.get(branch, "black")
        counts[branch] = counts.get(branch, 0) + 1
        for k, poly in enumerate(pieces):
            xs, ys = [p[0] for p in poly], [p[1] for p in poly]
            added = branch in ("6a", "6b") and k == 0
            ax.plot(xs, ys, color=color, lw=3.2 if added else 1.3, alpha=0.95, zorder=4 if added else 3,
                    solid_capstyle="round")
        if pieces:
            end = pieces[-1][-1]
            ax.plot([end[0]], [end[1]], marker="o", ms=2.5, color=color, zorder=5)
            if len(plan.moves) <= 40:  # the order of the moves (sequential plan: one agent moves at a time)
                ax.annotate(f"#{order}", (end[0] + 0.35 * r, end[1] + 0.35 * r), fontsize=7, color=color,
                            fontweight="bold", zorder=7)
            if branch in ("6a", "6b"):
                j = pieces[0][-1]
                ax.plot([j[0]], [j[1]], marker="X", ms=7, color="black", mec="white", mew=0.6, zorder=6)
    handles = [Line2D([], [], color=BRANCH_COLORS[b], lw=1.5, label=f"{BRANCH_LABELS[b]} — {counts.get(b, 0)} moves")
               for b in ("5", "6a", "6b")]
    if counts.get("6a", 0) + counts.get("6b", 0):
        handles += [Line2D([], [], color="gray", lw=3.2, label="added segment of a 6(a)/6(b) move (thick)"),
                    Line2D([], [], color="#555555", lw=1.0, ls="--", label="γ_j, the path the 6(a)/6(b) mover joins"),
                    Line2D([], [], color="black", marker="X", ls="", label="junction γ_j(t) / γ_j(t′)")]
    if counts.get("6b", 0):
        handles.append(Line2D([], [], color=BRANCH_COLORS["6b"], lw=0.9, ls=":", label="6(b): |x − τ| = 2r (eq. 9)"))
    handles += [Patch(facecolor=START_COLOR, alpha=0.3, label="start disc"),
                Patch(facecolor="none", edgecolor=GOAL_COLOR, label="goal disc")]
    if instance.obstacles:
        handles.append(Patch(facecolor=OBSTACLE_COLOR, alpha=0.75, label="obstacle"))
    ax.set_xlim(ext[0], ext[1])
    ax.set_ylim(ext[2], ext[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(title, fontsize=11)
    ax.grid(True, lw=0.3, alpha=0.5)
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=7.5, frameon=False)
    return fig


def _circle(ax, c, rho, **kw):
    ax.add_patch(Circle(c, rho, **kw))


def _capsule(ax, a, b, rho, **kw):
    """Boundary of the set of points within ``rho`` of segment [a, b] (a stadium)."""
    (ax_, ay), (bx, by) = a, b
    ang = math.atan2(by - ay, bx - ax_)
    pts = []
    for i in range(41):
        t = ang + math.pi / 2 + math.pi * i / 40
        pts.append((ax_ + rho * math.cos(t), ay + rho * math.sin(t)))
    for i in range(41):
        t = ang - math.pi / 2 + math.pi * i / 40
        pts.append((bx + rho * math.cos(t), by + rho * math.sin(t)))
    pts.append(pts[0])
    ax.plot([p[0] for p in pts], [p[1] for p in pts], **kw)


def _label(ax, p, text, dx=0.12, dy=0.12, **kw):
    ax.plot([p[0]], [p[1]], "ko", ms=4, zorder=6)
    ax.annotate(text, (p[0] + dx, p[1] + dy), fontsize=9, zorder=7, **kw)


def lemma4_cap(n: int = 60) -> list:
    """Boundary of Lemma 4's cap for A = (0, 0), B = (2, 0): {|x − B| ≤ 2, |x − A| ≥ 2√3} (Fig. 5), as floats.

    The two circles meet where x² + y² = 12 and (x − 2)² + y² = 4, i.e. 4x = 12: the corners (3, ±√3), seen from
    B at ±60° and from A at ±30°.  The outer boundary is the arc of |x − B| = 2 from −60° to 60°, the inner one
    the arc of |x − A| = 2√3 back from 30° to −30°.
    """
    s3 = math.sqrt(3)
    outer = [(2 + 2 * math.cos(t), 2 * math.sin(t))
             for t in (-math.pi / 3 + 2 * math.pi / 3 * i / n for i in range(n + 1))]
    inner = [(2 * s3 * math.cos(t), 2 * s3 * math.sin(t))
             for t in (math.pi / 6 - math.pi / 3 * i / n for i in range(n + 1))]
    return outer + inner


def lemma_figure() -> Figure:
    """Lemmas 1, 2 and 4 at their tight configurations (unit radius)."""
    fig = Figure(figsize=(13.5, 5.2))
    s3, s5 = math.sqrt(3), math.sqrt(5)

    # Lemma 1: o an obstacle point, v at √5 from it, x at distance 1 from o and 2 from v: [v, x] is tangent to the
    # unit circle at x — the clearance √5 is exactly what keeps the segment at distance ≥ 1.
    ax = fig.add_subplot(1, 3, 1)
    o, x, v = (0.0, 0.0), (0.0, 1.0), (2.0, 1.0)
    _circle(ax, o, 1.0, facecolor="#bbbbbb", edgecolor="#404040", alpha=0.6, label="points within r = 1 of o")
    _circle(ax, o, s5, fill=False, edgecolor="#8c564b", ls="--", label="|v − o| = √5 (clearance)")
    _circle(ax, v, 2.0, fill=False, edgecolor=START_COLOR, ls=":", label="|x − v| ≤ 2 (discs of v and x meet)")
    ax.plot([v[0], x[0]], [v[1], x[1]], color=BRANCH_COLORS["6a"], lw=2.5, label="segment [v, x]")
    _label(ax, o, "o (obstacle point)", dx=-0.9, dy=-0.35)
    _label(ax, x, "x", dx=-0.25, dy=0.12)
    _label(ax, v, "v", dx=0.1, dy=0.1)
    ax.set_xlim(-2.6, 4.4)
    ax.set_ylim(-2.6, 3.6)
    ax.set_title("Lemma 1 (tight): |v−o| = √5, |x−o| = 1, |v−x| = 2\n[v, x] touches the r-disc of o at x",
                 fontsize=10)
    ax.legend(loc="lower right", fontsize=7)

    # Lemma 2 / Theorem 3 (Fig. 4): B = s_i moves to A = γ_j(t), |AB| = 2.  No agent within 2 of A nor within 2√3
    # of B; the radius-2 neighbourhood of [B, A] (dashed) lies in the union of those two discs.
    ax = fig.add_subplot(1, 3, 2)
    A, B = (0.0, 0.0), (2.0, 0.0)
    _circle(ax, A, 2.0, facecolor="#1f77b4", alpha=0.15, edgecolor="#1f77b4", label="|C − A| < 2: no agent")
    _circle(ax, B, 2 * s3, facecolor="#1f77b4", alpha=0.10, edgecolor="#1f77b4", ls="-",
            label="|C − B| < 2√3: no agent")
    _capsule(ax, A, B, 2.0, color="#d62728", ls="--", lw=1.2, label="points within 2 of [A, B]")
    _circle(ax, B, LEMMA2_SHARP_SEPARATION_FLOAT, fill=False, edgecolor="#555555", ls=":", lw=0.9,
            label="|C − B| = 2√2: the sharp constant")
    ax.plot([A[0], B[0]], [A[1], B[1]], color=BRANCH_COLORS["6a"], lw=3)
    _label(ax, A, "A = γ_j(t)", dx=-1.1, dy=0.2)
    _label(ax, B, "B = s_i", dx=0.1, dy=0.2)
    ax.set_xlim(-3.0, 6.0)
    ax.set_ylim(-4.3, 4.3)
    ax.set_title("Lemma 2 / Theorem 3 (Fig. 4): |AB| = 2, |AC| ≥ 2, |BC| ≥ 2√3\n⇒ dist(C, [A, B]) ≥ 2", fontsize=10)
    ax.legend(loc="lower right", fontsize=7)

    # Lemma 4 / Theorem 4 (Fig. 5): A = τ = (0,0), B = γ_j(t') = (2,0).  The blocking start C lies in the cap
    # {|C − B| ≤ 2, |C − A| ≥ 2√3}; its corners are (3, ±√3).  Tight: C = (3, √3), D = (3, −√3): |CD| = |AD| = 2√3,
    # |BD| = 2, so D touches the radius-2 neighbourhood of the polyline C–B–A.
    ax = fig.add_subplot(1, 3, 3)
    A, B = (0.0, 0.0), (2.0, 0.0)
    C, D = (3.0, s3), (3.0, -s3)
    cap = lemma4_cap()
    ax.add_patch(Polygon(cap, closed=True, facecolor="#d62728", alpha=0.3, edgecolor="#d62728",
                         label="cap: |C − B| ≤ 2, |C − A| ≥ 2√3 (where C = s_i can be)"))
    _circle(ax, B, 2.0, fill=False, edgecolor="#2ca02c", lw=1, label="|x − B| = 2")
    _circle(ax, A, 2 * s3, fill=False, edgecolor="#1f77b4", lw=1, ls="--", label="|x − A| = 2√3")
    _capsule(ax, C, B, 2.0, color="#555555", ls=":", lw=0.9, label="points within 2 of [C, B] ∪ [B, A]")
    _capsule(ax, B, A, 2.0, color="#555555", ls=":", lw=0.9)
    ax.plot([C[0], B[0], A[0]], [C[1], B[1], A[1]], color=BRANCH_COLORS["6b"], lw=3, label="polyline C–B–A (the move)")
    _label(ax, A, "A = τ", dx=-0.9, dy=0.2)
    _label(ax, B, "B = γ_j(t′)", dx=-0.5, dy=0.3)
    _label(ax, C, "C = (3, √3)", dx=0.15, dy=0.1)
    _label(ax, D, "D = (3, −√3)", dx=0.15, dy=-0.35)
    ax.set_xlim(-2.5, 6.0)
    ax.set_ylim(-4.2, 4.2)
    ax.set_title("Lemma 4 / Theorem 4 (Fig. 5): the cap and its tight corners\n|CD| = |AD| = 2√3, |BD| = 2",
                 fontsize=10)
    ax.legend(loc="lower right", fontsize=6.5)
    for a in fig.axes:
        a.set_aspect("equal", adjustable="box")
        a.grid(True, lw=0.3, alpha=0.5)
    fig.subplots_adjust(left=0.04, right=0.99, top=0.86, bottom=0.06, wspace=0.15)
    return fig


def counterexample_figure(title: str, instance: "Instance | None" = None, points: "dict | None" = None,
                          plan: "Plan | None" = None, trace: "dict | None" = None) -> Figure:
    """A counterexample: an instance (with its plan and trace when there are) or a lemma's named points."""
    if instance is not None:
        if plan is not None:
            return plan_figure(instance, plan, trace, title)
        return instance_figure(instance, title)
    fig = Figure(figsize=(7, 6))
    ax = fig.add_subplot()
    pts = {k: fpt(v) for k, v in (points or {}).items() if isinstance(v, (list, tuple)) and len(v) == 2}
    xs = [p[0] for p in pts.values()] or [0.0]
    ys = [p[1] for p in pts.values()] or [0.0]
    names = list(pts)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            (x0, y0), (x1, y1) = pts[a], pts[b]
            ax.plot([x0, x1], [y0, y1], color="#999999", lw=0.7, zorder=1)
            ax.annotate(f"{math.hypot(x1 - x0, y1 - y0):.6g}", ((x0 + x1) / 2, (y0 + y1) / 2), fontsize=7,
                        color="#555555")
    for k, p in pts.items():
        _label(ax, p, k)
    pad = 2.0
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.set_title(title + "\n(distances as floats; the exact values are in report.json)", fontsize=10)
    return fig


def cost_figure(rows: list) -> Figure:
    """Theorem 6: (cost − lower bound) / 4mr per instance — the bound holds where the bar stays left of 1.
    ``rows``: (name, excess, bound) as floats."""
    fig = Figure(figsize=(8, 1.8 + 0.4 * len(rows)), layout="constrained")
    ax = fig.add_subplot()
    y = list(range(len(rows)))
    ratios = [r[1] / r[2] if r[2] else 0.0 for r in rows]
    ax.barh(y, ratios, height=0.55, color="#1f77b4", label="(cost − lower bound) / 4mr")
    ax.axvline(1.0, color="#d62728", lw=1.5, ls="--", label="Theorem 6 bound (= 1)")
    for yi, (name, excess, bound), ratio in zip(y, rows, ratios):
        ax.annotate(f"{excess:.4g} of {bound:.4g}", (max(ratio, 0.0) + 0.01, yi), va="center", fontsize=7.5)
    ax.set_yticks(y)
    ax.set_yticklabels([r[0] for r in rows], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, max(1.15, max(ratios, default=0) * 1.15))
    ax.set_xlabel("cost above the first optimal assignment, as a fraction of 4mr")
    ax.set_title("Theorem 6: cost − lower bound vs the 4mr bound (relaxed, exact kernel)", fontsize=11)
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(True, axis="x", lw=0.3, alpha=0.5)
    return fig


def violations_figure(instance: Instance, plan: Plan, violations: list, title: str) -> Figure:
    """The plan with every located violation marked: the moving disc at its closest approach (red), numbered
    like the list ``check`` prints, so a human sees where a contact is too close."""
    fig = plan_figure(instance, plan, None, title)
    ax = fig.axes[0]
    r = fnum(instance.radius)
    first = True
    for n, v in enumerate(violations):
        point = getattr(v, "point", None) if not isinstance(v, dict) else v.get("point")
        if not point:
            continue
        x, y = point["float"]
        ax.add_patch(Circle((x, y), r, fill=False, ec="red", lw=1.4, ls="--", zorder=6,
                            label="closest approach of a violation" if first else None))
        ax.plot([x], [y], marker="x", color="red", ms=8, zorder=7)
        ax.annotate(str(n), (x, y), xytext=(4, 4), textcoords="offset points", color="red", fontsize=8, zorder=7)
        first = False
    if not first:
        handles, labels = ax.get_legend_handles_labels()
        for legend in list(fig.legends):
            legend.remove()
        fig.legend(handles, labels, loc="outside lower center", ncol=2, fontsize=7.5, frameon=False)
    return fig
