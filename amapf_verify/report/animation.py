"""Plans that move: positions over time, a schedule figure (paths coloured by start time, with frames), and an
animation file (a GIF written with Pillow, matplotlib's own image library, or a self-contained HTML page with a time slider).

Drawing only — every position here is a double.  A sequential plan is drawn on its own time line: move k runs
after move k − 1 ends, at unit speed (durations are the floats of the path lengths).  Violations found by
``check`` are marked: the agents involved are drawn red, and at a violation's time a red ring marks them.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from ..model import Instance, Plan
from ..model.plan import Arc
from .figures import _draw_world, _extent, _figsize, arc_points, fnum, fpt

VIOLATION_COLOR = "#d62728"
AGENT_COLOR = "#1f77b4"


def _turn(a, c, b, ccw) -> float:
    """The signed angle an arc turns from a to b round c (counter-clockwise positive)."""
    a0, a1 = math.atan2(a[1] - c[1], a[0] - c[0]), math.atan2(b[1] - c[1], b[0] - c[0])
    return (a1 - a0) % (2 * math.pi) if ccw else -((a0 - a1) % (2 * math.pi))


def _piece_length(cur, pc) -> float:
    to = fpt(pc.to)
    if isinstance(pc, Arc):
        c = fpt(pc.center)
        return math.hypot(cur[0] - c[0], cur[1] - c[1]) * abs(_turn(cur, c, to, pc.ccw))
    return math.hypot(to[0] - cur[0], to[1] - cur[1])


def motion_table(plan: Plan) -> list:
    """Per move: (agent, [piece start times], [(kind, start, end, centre, ccw)]) in float, on the plan's time line
    (a sequential plan's moves one after the other at unit speed)."""
    out, clock = [], 0.0
    for mv in plan.moves:
        cur, pieces = fpt(mv.path.start), []
        for pc in mv.path.pieces:
            to = fpt(pc.to)
            pieces.append(("arc", cur, to, fpt(pc.center), pc.ccw) if isinstance(pc, Arc)
                          else ("line", cur, to, None, None))
            cur = to
        if mv.times is not None:
            times = [fnum(t) for t in mv.times]
        else:
            times, t, cur = [clock], clock, fpt(mv.path.start)
            for pc in mv.path.pieces:
                t += _piece_length(cur, pc)
                times.append(t)
                cur = fpt(pc.to)
            clock = t
        out.append((mv.agent, times, pieces))
    return out


def _point_on(piece, f: float) -> tuple:
    kind, a, b, c, ccw = piece
    if kind == "line":
        return (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
    rho = math.hypot(a[0] - c[0], a[1] - c[1])
    ang = math.atan2(a[1] - c[1], a[0] - c[0]) + f * _turn(a, c, b, ccw)
    return (c[0] + rho * math.cos(ang), c[1] + rho * math.sin(ang))


def positions_at(instance: Instance, table: list, t: float) -> np.ndarray:
    """Every agent's centre at time t (agents without a move stand at their starts)."""
    pos = np.array([fpt(p) for p in instance.starts], dtype=float).reshape(-1, 2)
    for agent, times, pieces in table:
        if not pieces or t <= times[0]:
            pos[agent] = pieces[0][1] if pieces else pos[agent]
            continue
        if t >= times[-1]:
            pos[agent] = pieces[-1][2]
            continue
        k = int(np.searchsorted(times, t, side="right")) - 1
        k = min(max(k, 0), len(pieces) - 1)
        span = times[k + 1] - times[k]
        pos[agent] = _point_on(pieces[k], (t - times[k]) / span if span > 0 else 1.0)
    return pos


def _violators(certificate) -> tuple:
    """(agents involved in a violation, [(time, agents)] of violations with a time)."""
    if certificate is None:
        return set(), []
    agents, timed = set(), []
    for v in certificate.violations:
        who = {a for a in (v.agent, v.other_agent) if a is not None}
        agents |= who
        if v.time is not None:
            timed.append((0.5 * (v.time[0] + v.time[1]), who))
    return agents, timed


def _frame_axes(ax, instance, table, colors, ext, title):
    _draw_world(ax, instance, margins=False, labels=False, faint=True)
    for (agent, times, pieces), col in zip(table, colors):
        for kind, a, b, c, ccw in pieces:
            xy = arc_points(a, c, b, ccw) if kind == "arc" else [a, b]
            ax.plot([p[0] for p in xy], [p[1] for p in xy], color=col, lw=1.5, alpha=0.8, zorder=3)
    ax.set_xlim(ext[0], ext[1])
    ax.set_ylim(ext[2], ext[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(title, fontsize=10)


def _start_colors(table):
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    starts = [times[0] for _a, times, _p in table]
    hi = max(starts, default=0.0) or 1.0
    return [cmap(0.9 * s / hi) for s in starts], hi


def schedule_figure(instance: Instance, plan: Plan, title: str, frames: int = 4) -> Figure:
    """Paths coloured by their start time (viridis: dark starts first), and ``frames`` snapshots of every
    agent's disc at evenly spaced instants of the makespan."""
    table = motion_table(plan)
    colors, _ = _start_colors(table)
    end = max((times[-1] for _a, times, _p in table), default=0.0)
    ext = _extent(instance)
    w, h = _figsize(ext, width=3.2)
    fig = Figure(figsize=(w * frames, h - 0.8), layout="constrained")
    r = fnum(instance.radius)
    for k in range(frames):
        ax = fig.add_subplot(1, frames, k + 1)
        t = end * k / max(frames - 1, 1)
        _frame_axes(ax, instance, table, colors, ext, f"t = {t:.3g}")
        moving = {a for a, times, _p in table if times[0] < t < times[-1]}
        for a, p in enumerate(positions_at(instance, table, t)):
            ax.add_patch(Circle(p, r, facecolor=AGENT_COLOR if a in moving else "#9ecae1", edgecolor="black",
                                lw=0.5, alpha=0.85, zorder=5))
    fig.suptitle(title, fontsize=11)
    return fig


def render_frames(instance: Instance, plan: Plan, certificate=None, frames: int = 120, title: str = "",
                  dpi: int = 80) -> tuple:
    """(RGB frames as numpy arrays, their times).  The world and the paths are drawn once; each frame restores
    that background and draws only the discs, rings and clock (matplotlib's blitting, done by hand because
    ``FuncAnimation.save`` redraws the whole figure for every frame)."""
    table = motion_table(plan)
    colors, _ = _start_colors(table)
    end = max((times[-1] for _a, times, _p in table), default=0.0)
    bad_agents, bad_times = _violators(certificate)
    ext = _extent(instance)
    w, h = _figsize(ext, width=6.0)
    fig = Figure(figsize=(w, h - 1.0), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0.07, 0.06, 0.9, 0.86))
    kind = "timed" if plan.kind == "timed" else "sequential (one robot at a time)"
    _frame_axes(ax, instance, table, colors, ext, title or f"{kind} plan, {len(plan.moves)} moves")
    r = fnum(instance.radius)
    discs = [ax.add_patch(Circle(p, r, facecolor=VIOLATION_COLOR if a in bad_agents else AGENT_COLOR,
                                 edgecolor="black", lw=0.5, alpha=0.85, zorder=5, animated=True))
             for a, p in enumerate(positions_at(instance, table, 0.0))]
    rings = [ax.add_patch(Circle((0, 0), 1.3 * r, fill=False, edgecolor=VIOLATION_COLOR, lw=2, zorder=6,
                                 animated=True)) for _ in range(len(instance.starts))]
    clock = ax.text(0.01, 0.99, "", transform=ax.transAxes, va="top", fontsize=9, animated=True)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    step = end / max(frames - 1, 1)
    images, times = [], []
    for k in range(frames):
        t = step * k
        canvas.restore_region(background)
        pos = positions_at(instance, table, t)
        near = set()
        for tv, who in bad_times:
            if abs(tv - t) <= step:
                near |= who
        for a, disc in enumerate(discs):
            disc.center = tuple(pos[a])
            ax.draw_artist(disc)
        for a in near:
            rings[a].center = tuple(pos[a])
            ax.draw_artist(rings[a])
        clock.set_text(f"t = {t:.3f} / {end:.3f}" + ("   VIOLATION" if near else ""))
        ax.draw_artist(clock)
        images.append(np.asarray(canvas.buffer_rgba())[..., :3].copy())
        times.append(t)
    return images, times


def animate(instance: Instance, plan: Plan, path, certificate=None, frames: int = 120, fps: int = 20,
            title: str = "") -> str:
    """Write an animation of ``plan`` to ``path``: a GIF (Pillow, matplotlib's own image dependency) for
    ``.gif``, else one self-contained HTML page of PNG frames with a time slider and a play button.  Written
    whole, then renamed.  Returns the format written."""
    import base64
    import io

    from PIL import Image

    from ..jsonio import write_atomic

    images, times = render_frames(instance, plan, certificate, frames, title)
    pil = [Image.fromarray(im) for im in images]
    if str(path).lower().endswith(".gif"):
        buf = io.BytesIO()
        pil[0].save(buf, format="GIF", save_all=True, append_images=pil[1:], duration=int(1000 / fps), loop=0)
        write_atomic(path, buf.getvalue())
        return "gif"
    pngs = []
    for im in pil:
        b = io.BytesIO()
        im.save(b, format="PNG")
        pngs.append(base64.b64encode(b.getvalue()).decode("ascii"))
    frames_js = ",".join(f'"data:image/png;base64,{p}"' for p in pngs)
    times_js = ",".join(f"{t:.6g}" for t in times)
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>amapf-verify animation</title></head><body>
<img id="frame" alt="plan at time t" src="data:image/png;base64,{pngs[0]}"><br>
<input id="slider" type="range" min="0" max="{len(pngs) - 1}" value="0" style="width:60%">
<button id="play">play</button> <span id="time">t = 0</span>
<script>
const frames = [{frames_js}], times = [{times_js}];
const img = document.getElementById("frame"), slider = document.getElementById("slider"),
      label = document.getElementById("time"), play = document.getElementById("play");
function show(k) {{ img.src = frames[k]; slider.value = k; label.textContent = "t = " + times[k]; }}
slider.oninput = () => show(+slider.value);
let timer = null;
play.onclick = () => {{
  if (timer) {{ clearInterval(timer); timer = null; play.textContent = "play"; return; }}
  play.textContent = "pause";
  timer = setInterval(() => show((+slider.value + 1) % frames.length), {int(1000 / fps)});
}};
</script></body></html>
"""
    write_atomic(path, page)
    return "html"
