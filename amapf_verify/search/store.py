"""The counterexample store: every counterexample as exact instance JSON, its plan / trace / verdict, and a PNG.

Layout under the ``--out`` folder::

    counterexamples/<target>/<id>/instance.json     the exact instance (re-run it: amapf-verify plan / check)
                                  verdict.json      what was found (kind, summary, details), without artifacts
                                  plan.json         the planner's plan (or the prefix planned before it stopped)
                                  trace.json        the planner's trace
                                  certificate.json  collision: the certifier's verdict
                                  recheck.json      decision: the exact re-check of the float trace
                                  state.json        theorem5: the planner's full state with no standalone goal
                                  lemma_checks.json lemma: the per-run lemma checks
                                  picture.png       obstacles, starts, goals, the paths
X

``<id>`` is a hash of the instance JSON, so the same counterexample is stored once.  Every file is written
atomically (temporary file + rename).
"""

from __future__ import annotations

import hashlib
import io
import math
from pathlib import Path

from ..jsonio import write_atomic, write_json


class CounterexampleStore:
    def __init__(self, root):
        self.root = Path(root)

    def database_dir(self, target: str, separation_sq_text: str) -> Path:
        tag = hashlib.sha256(separation_sq_text.encode()).hexdigest()[:8]
        path = self.root / "hypothesis" / f"{target}-{tag}"
        path.mkdir(parents=True, exist_ok=True)
        return path

    def folder(self, target: str, key: str) -> Path:
        return self.root / "counterexamples" / target / key

    def save(self, target: str, key: str, instance_json: dict, verdict: dict) -> dict:
        """Write one counterexample; returns {name: path} of the files written."""
        folder = self.folder(target, key)
        files = {}

        def put(name, obj):
            path = folder / f"{name}.json"
            write_json(path, obj)
            files[name] = str(path)

        put("instance", instance_json)
        put("verdict", {k: v for k, v in verdict.items() if k not in ("artifacts", "seconds")})
        for name, obj in sorted(verdict.get("artifacts", {}).items()):
            put(name, obj)
        png = folder / "picture.png"
        write_atomic(png, render_png(instance_json, verdict))
        files["picture"] = str(png)
        return files


def _xy(p):
    from ..numbers import get_kernel

    K = get_kernel("float")
    return (K.to_float(K.num(p[0]) if isinstance(p[0], str) else p[0]),
            K.to_float(K.num(p[1]) if isinstance(p[1], str) else p[1]))


def _path_polyline(path: dict, samples: int = 24):
    """A path (plan JSON) as a float polyline for drawing (arcs sampled)."""
    cur = _xy(path["start"])
    pts = [cur]
    for pc in path["pieces"]:
        if "line" in pc:
            cur = _xy(pc["line"])
            pts.append(cur)
            continue
        a = pc["arc"]
        c, end = _xy(a["center"]), _xy(a["to"])
        a0 = math.atan2(cur[1] - c[1], cur[0] - c[0])
        a1 = math.atan2(end[1] - c[1], end[0] - c[0])
        rho = math.hypot(cur[0] - c[0], cur[1] - c[1])
        turn = (a1 - a0) % (2 * math.pi) if a["ccw"] else -((a0 - a1) % (2 * math.pi))
        for k in range(1, samples + 1):
            t = a0 + turn * k / samples
            pts.append((c[0] + rho * math.cos(t), c[1] + rho * math.sin(t)))
        cur = end
    return pts


def render_png(instance_json: dict, verdict: dict) -> bytes:
    """A picture of the counterexample: obstacles (grey), starts (green discs of radius r, numbered), goals
    (violet), the plan's paths (or, for Theorem 5, the assignment without a standalone goal) and the summary."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, Polygon

    r = _xy([instance_json.get("radius", 1), 0])[0]
    fig = Figure(figsize=(7, 7), dpi=100)
    ax = fig.add_subplot(1, 1, 1)
    ax.set_aspect("equal")
    for poly in instance_json.get("obstacles", []):
        for k, ring in enumerate([poly["shell"], *poly.get("holes", [])] if isinstance(poly, dict) else [poly]):
            # a polygon with holes: its shell, and its holes drawn over it in white
            ax.add_patch(Polygon([_xy(p) for p in ring], closed=True, facecolor="0.75" if k == 0 else "white",
                                 edgecolor="0.3"))
    xs, ys = [], []
    for kind, colour in (("starts", "tab:green"), ("goals", "tab:purple")):
        for i, p in enumerate(instance_json[kind]):
            x, y = _xy(p)
            xs.append(x)
            ys.append(y)
            ax.add_patch(Circle((x, y), r, facecolor=colour, alpha=0.35, edgecolor=colour))
            ax.text(x, y, ("s" if kind == "starts" else "g") + str(i), ha="center", va="center", fontsize=7)
    arts = verdict.get("artifacts", {})
    paths = []
    if "state" in arts:
        paths = [(e["agent"], e["path"]) for e in arts["state"].get("assignment", [])]
    elif "plan" in arts:
        paths = [(mv["agent"], mv["path"]) for mv in arts["plan"].get("moves", [])]
    for agent, path in paths:
        line = _path_polyline(path)
        ax.plot([p[0] for p in line], [p[1] for p in line], "-", lw=1.2, color=f"C{agent % 10}")
        xs += [p[0] for p in line]
        ys += [p[1] for p in line]
    pad = 3 * r
    if xs:
        ax.set_xlim(min(xs) - pad, max(xs) + pad)
        ax.set_ylim(min(ys) - pad, max(ys) + pad)
    title = f"{verdict.get('target')}: {verdict.get('kind')}"
    ax.set_title(title, fontsize=10)
    summary = verdict.get("summary", "")
    fig.text(0.02, 0.01, summary[:160], fontsize=6, wrap=True)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    return buf.getvalue()
