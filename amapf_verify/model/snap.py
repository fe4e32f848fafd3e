"""Snapping what another planner wrote onto the exact values it stands for, within a stated tolerance.

``check --snap[=TOL]`` (and the timed plans' durations, which reuse :func:`parse_tolerance` and
:func:`snap_value`): a plan printed with a few significant digits (C++ streams print 6) has path ends 10⁻⁶ off
the instance's exact starts and goals, arc ends off their circles and a radius of 0.333333.  Each such number is
replaced by the exact value it stands for when it lies within ``TOL · r`` of it — decided exactly, never with a
float — and every replacement is recorded, so the report can say how far the largest one moved.  What lies
farther is left as written; the certifier then reports it as the violation it is.

The tolerance is in units of the radius r, :data:`DEFAULT_TOLERANCE` (10⁻³ r) unless given: that covers
coordinates printed with 6 significant digits up to about 100 r from the origin, and is far below any distance
that matters for safety (the certificate is of the snapped plan and says how much was moved).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import MalformedInput
from ..numbers import get_kernel

#: the default tolerance of ``--snap``, in units of the radius r
DEFAULT_TOLERANCE = "1e-3"
#: a tolerance of r or more is not rounding: refused
TOLERANCE_LIMIT = 1


def parse_tolerance(text: "str | None", where: str = "--snap"):
    """The exact tolerance (in units of r) of ``--snap[=TOL]``: ``None`` (the bare flag) is the default; ``TOL`` is
    read by the one number reader (``1e-6``, ``1/1000``) and must satisfy 0 ≤ TOL < 1."""
    from ..numbers.reading import read_exact_rational

    value = read_exact_rational(DEFAULT_TOLERANCE if text is None else text, where)
    if value < 0 or value >= TOLERANCE_LIMIT:
        raise MalformedInput(f"the tolerance is in units of the radius r and must be in [0, {TOLERANCE_LIMIT}); "
                             f"got {text}", where)
    return value


@dataclass(frozen=True)
class Moved:
    """One number --snap replaced: where (``move``, ``piece`` — None for the start; ``what``), by how much (exact
    and as a float, in the plan's length units)."""

    what: str  # "start", "end" (a path end onto a start/goal), "arc end" (onto its circle), "radius", "time"
    move: "int | None"
    piece: "int | None"
    distance: object
    distance_float: float


def snap_value(value, target, limit):
    """``target`` when |value − target| ≤ limit (exactly), else ``value``; and the distance moved (None when it was
    not moved or moved by 0).  ``limit`` None: only when value's double is target's (a float planner's own
    rounding)."""
    E = get_kernel("exact")
    value, target = E.num(value), E.num(target)
    diff = value - target
    if E.sign(diff) == 0:
        return target, None
    if limit is None:
        close = float(value) == float(target)
    else:
        close = E.cmp(abs(diff) if E.sign(diff) > 0 else -diff, E.num(limit)) <= 0
    return (target, abs(diff) if E.sign(diff) > 0 else -diff) if close else (value, None)


def snap_point(point, target, limit):
    """``target`` when |point − target| ≤ limit (exactly; compared squared), else ``point``; and the distance
    moved (exact, None when not moved).  ``limit`` None: only when both coordinates' doubles are the target's."""
    E = get_kernel("exact")
    p = (E.num(point[0]), E.num(point[1]))
    if target is None:
        return p, None
    t = (E.num(target[0]), E.num(target[1]))
    dx, dy = p[0] - t[0], p[1] - t[1]
    d_sq = dx * dx + dy * dy
    if E.sign(d_sq) == 0:
        return t, None
    if limit is None:
        close = all(float(a) == float(b) for a, b in zip(p, t))
    else:
        lim = E.num(limit)
        close = E.cmp(d_sq, lim * lim) <= 0
    return (t, E.sqrt(d_sq)) if close else (p, None)


def end_offsets(plan, instance) -> list:
    """[(move, "start" | "end", exact distance)] of every path end that is not exactly its agent's start or its
    goal — what --snap's report checks before it says "exact"."""
    E = get_kernel("exact")
    out = []
    for m, mv in enumerate(plan.moves):
        if mv.agent >= len(instance.starts) or mv.goal >= len(instance.goals):
            continue
        for what, p, t in (("start", mv.path.start, instance.starts[mv.agent]),
                           ("end", mv.path.end, instance.goals[mv.goal])):
            dx, dy = E.num(p[0]) - E.num(t[0]), E.num(p[1]) - E.num(t[1])
            d_sq = dx * dx + dy * dy
            if E.sign(d_sq) != 0:
                out.append((m, what, E.sqrt(d_sq)))
    return out


def summary(moved: list, radius, tolerance, left: list) -> str:
    """One line for the report: what --snap moved (largest move in units of r), and what it left because it lies
    beyond the tolerance.  Says "exact" only when every end was checked to be exact."""
    E = get_kernel("exact")
    r = float(E.num(radius))
    tol = f"tolerance {float(tolerance):.3g} r"
    if moved:
        big = max(moved, key=lambda t: t.distance_float)
        where = _where(big)
        text = (f"--snap ({tol}) moved {len(moved)} number(s), at most {big.distance_float / r:.3g} r ({where}); "
                "the certificate is of the snapped plan")
    elif not left:
        text = f"--snap ({tol}) moved nothing: every path end is exactly its start or goal and every arc ends on " \
               "its circle"
    else:
        text = f"--snap ({tol}) moved nothing"
    if left:
        m, what, d = max(left, key=lambda t: E.to_float(t[2]))
        text += (f"; {len(left)} path end(s) lie beyond the tolerance and were left as written (the farthest "
                 f"{E.to_float(d) / r:.3g} r, move {m} {what}): a larger --snap=TOL reaches them if that is rounding")
    return text


def _where(t: Moved) -> str:
    if t.what == "radius":
        return "the radius"
    head = f"move {t.move} "
    if t.what == "start":
        return head + "start"
    if t.what == "time":
        return head + f"time {t.piece}"
    return head + f"piece {t.piece} " + ("end" if t.what == "end" else "arc end")
