"""Timed agent gaps: moves overlap in time; every two agents ≥ 2r apart at every instant (eq. 2 of the paper).

Each agent's motion is a list of *phases* over time: standing before its first time and after its last, then one
phase per piece at constant speed.  For two agents the common time line is cut at every phase boundary; on each
closed common interval:

* both standing or on straight pieces: the relative position is affine in t, the squared distance a quadratic,
  and its minimum on the interval is decided exactly (vertex −P·Q/|Q|² clamped to the interval);
* an arc involved: first the static test — the two pieces' point sets (a standing point, a segment, an arc) are
  ≥ 2r apart everywhere, decided exactly; otherwise rigorous branch-and-bound over time with arb balls
  (python-flint): positions over a time ball are enclosed by evaluating the rotation with ball arithmetic, a ball
  whose squared distance is decided ≥ 4r² is safe, a time *strictly inside* the interval whose distance ball is
  decided < 4r² is a violation, and what stays undecided within the budget is reported ``undecided`` (not
  certified) — never "safe".

A piece of positive length in zero time is a ``timing`` violation (the agent would jump).  An agent may move at
most once in a timed plan as in a sequential one.
"""

from __future__ import annotations

import math

import flint
import numpy as np

from ..geometry.distances import sq_dist_arc_arc, sq_dist_point_arc, sq_dist_segment_arc
from ..geometry.lengths import turn_ball
from ..geometry.pieces import Segment
from ..geometry.predicates import cross, dot, points_equal, squared_distance, vsub
from ..numbers.arb import to_arb
from .certificate import Violation, depth_in_r, gap_violation, measure, shortfall

#: branch-and-bound budget per pair of phases (boxes examined) and the working precision of the balls
BNB_BOXES = 4000
BNB_PREC = 128
#: undecided as soon as this many disjoint boxes straddle the bound at once: the distance then runs along it (an
#: exact contact held over a stretch of time), which no bisection decides — the exact fallbacks do
BNB_MAX_STRADDLING = 64


class Phase:
    """Agent position on [t0, t1]: ``kind`` "stand" (point ``a``), "line" (a → b) or "arc" (``piece``)."""

    __slots__ = ("t0", "t1", "kind", "a", "b", "piece", "piece_index", "move", "box", "balls", "span",
                 "aff")

    def __init__(self, t0, t1, kind, a, b=None, piece=None, piece_index=None, move=None, K=None):
        self.t0, self.t1, self.kind, self.a, self.b, self.box, self.balls, self.aff = t0, t1, kind, a, b, None, None, None
        self.piece, self.piece_index, self.move = piece, piece_index, move
        # double bounds of the time interval, to skip phases that cannot share time without exact comparisons
        lo = -np.inf if t0 is None else (K.interval(t0)[0] if K is not None and K.exact else float(t0))
        hi = np.inf if t1 is None else (K.interval(t1)[1] if K is not None and K.exact else float(t1))
        self.span = (lo, hi)


def _phases(K, start, timed_move, out, vanish=False):
    """Phases of one agent (None = ±∞ time ends).  A wait (a piece of length zero) is a standing phase; with
    ``vanish`` an agent that has moved is gone after its last time (``"at_goal": "vanish"``)."""
    if timed_move is None:
        return [Phase(None, None, "stand", start, K=K)]
    i, mv, pieces, usable = timed_move
    times = [K.num(t) for t in mv.times]
    phases = [Phase(None, times[0], "stand", pieces[0].start if pieces else start, move=i, K=K)]
    for k, p in enumerate(pieces):
        t0, t1 = times[k], times[k + 1]
        if not usable[k]:
            continue
        if K.cmp(t0, t1) == 0:
            if not points_equal(K, p.start, p.end):
                out.append(Violation("timing", f"piece {k} of move {i} has positive length but takes no time",
                                     move=i, agent=mv.agent, piece=k))
            continue
        if isinstance(p, Segment) and points_equal(K, p.start, p.end):
            phases.append(Phase(t0, t1, "stand", p.start, piece_index=k, move=i, K=K))
        elif isinstance(p, Segment):
            phases.append(Phase(t0, t1, "line", p.start, p.end, p, k, i, K=K))
        else:
            phases.append(Phase(t0, t1, "arc", p.start, p.end, p, k, i, K=K))
    if not vanish:
        end = pieces[-1].end if pieces else start
        phases.append(Phase(times[-1], None, "stand", end, move=i, K=K))
    return phases


def _affine(K, ph):
    """(α, β) with position α + β·t on the phase (stand: β = 0); made once per phase."""
    if ph.aff is None:
        if ph.kind == "stand":
            ph.aff = (ph.a, (K.zero, K.zero))
        else:
            span = ph.t1 - ph.t0
            beta = ((ph.b[0] - ph.a[0]) / span, (ph.b[1] - ph.a[1]) / span)
            ph.aff = ((ph.a[0] - beta[0] * ph.t0, ph.a[1] - beta[1] * ph.t0), beta)
    return ph.aff


def min_sq_affine(K, pa, pb, u, v, memo=None):
    """Exact min over t ∈ [u, v] (None = unbounded) of |position_a(t) − position_b(t)|², and the minimising t.

    A minimum at an end of [u, v] is the squared distance of two points the plan holds (piece ends, standing
    points); with ``memo`` it is computed once per pair of point objects, so the same minimum met again from the
    neighbouring phase is the same number and compares with itself for free."""
    (aa, ba), (ab, bb) = _affine(K, pa), _affine(K, pb)
    P = (aa[0] - ab[0], aa[1] - ab[1])
    Q = (ba[0] - bb[0], ba[1] - bb[1])
    qq = dot(Q, Q)
    if K.sign(qq) == 0:
        t = u if u is not None else v
        return _sq_at(K, pa, pb, t, P, memo), t
    t = -dot(P, Q) / qq
    if u is not None and K.cmp(t, u) <= 0:
        return _sq_at(K, pa, pb, u, P, memo), u
    if v is not None and K.cmp(t, v) >= 0:
        return _sq_at(K, pa, pb, v, P, memo), v
    x = (P[0] + Q[0] * t, P[1] + Q[1] * t)
    return dot(x, x), t


def _sq_at(K, pa, pb, t, P, memo):
    """|a(t) − b(t)|² at an end t of the common interval (P: the relative position at t = 0, for a constant one)."""
    xa = position_at(K, pa, t) if t is not None else pa.a
    xb = position_at(K, pb, t) if t is not None else pb.a
    if memo is None or not (xa is pa.a or xa is pa.b) or not (xb is pb.a or xb is pb.b):
        return squared_distance(K, xa, xb)
    key = (id(xa), id(xb))
    hit = memo.get(key)
    if hit is None:
        hit = memo[key] = (squared_distance(K, xa, xb), xa, xb)  # the points kept alive: their ids stay theirs
    return hit[0]


def position_at(K, ph, t):
    """The exact position of a phase at time t, or None when it is not an algebraic number we hold: an arc's
    interior instant (its angle is a transcendental fraction of the turn)."""
    if ph.kind == "stand":
        return ph.a
    if ph.t0 is not None and K.cmp(t, ph.t0) == 0:
        return ph.a
    if ph.t1 is not None and K.cmp(t, ph.t1) == 0:
        return ph.b
    if ph.kind == "arc":
        return None
    f = (t - ph.t0) / (ph.t1 - ph.t0)
    return (ph.a[0] + f * (ph.b[0] - ph.a[0]), ph.a[1] + f * (ph.b[1] - ph.a[1]))


def _static_sq(K, pa, pb, u, v):
    """Exact squared distance between the point sets the two phases sweep on [u, v] — a line's exact
    sub-segment, an arc's whole piece — a lower bound of their distance at every common instant."""
    def point_set(ph):
        if ph.kind == "line":
            return Segment(position_at(K, ph, u), position_at(K, ph, v))
        return ph.piece if ph.kind == "arc" else ph.a

    if pa.kind != "arc":
        pa, pb = pb, pa
    A, B = point_set(pa), point_set(pb)
    if pb.kind == "arc":
        return sq_dist_arc_arc(K, A, B)
    if pb.kind == "stand":
        return sq_dist_point_arc(K, B, A)
    return sq_dist_segment_arc(K, B.start, B.end, A)


def rigid_rotation_sq(K, pa, pb):
    """Two arc phases round one centre, turning the same angle in the same time over the same start (or end)
    instant: a rigid rotation, so their distance is constant — returned exactly (from their common ends) — and
    None otherwise."""
    if pa.kind != "arc" or pb.kind != "arc":
        return None
    A, B = pa.piece, pb.piece
    if not points_equal(K, A.center, B.center) or A.ccw != B.ccw or K.cmp(pa.t1 - pa.t0, pb.t1 - pb.t0) != 0:
        return None
    ua, wa = vsub(A.start, A.center), vsub(A.end, A.center)
    ub, wb = vsub(B.start, B.center), vsub(B.end, B.center)
    same_turn = (K.cmp(cross(ua, wa) * B.radius_sq, cross(ub, wb) * A.radius_sq) == 0
                 and K.cmp(dot(ua, wa) * B.radius_sq, dot(ub, wb) * A.radius_sq) == 0)
    if not same_turn:
        return None
    if K.cmp(pa.t0, pb.t0) == 0:
        return squared_distance(K, A.start, B.start)
    if K.cmp(pa.t1, pb.t1) == 0:
        return squared_distance(K, A.end, B.end)
    return None


# ----- branch and bound with arb balls ---------------------------------------------------------------------
class _BallPhase:
    """A phase with its data as arb balls, to enclose positions over a time ball."""

    def __init__(self, K, ph):
        self.kind = ph.kind
        self.a = (to_arb(ph.a[0]), to_arb(ph.a[1]))
        if ph.kind == "stand":
            return
        self.t0 = to_arb(ph.t0)
        span = to_arb(ph.t1) - self.t0
        if ph.kind == "line":
            self.rate = ((to_arb(ph.b[0]) - self.a[0]) / span, (to_arb(ph.b[1]) - self.a[1]) / span)
            return
        arc = ph.piece
        self.c = (to_arb(arc.center[0]), to_arb(arc.center[1]))
        u = vsub(arc.start, arc.center)
        self.rel = (to_arb(u[0]), to_arb(u[1]))
        self.omega = turn_ball(K, arc) / span

    def velocity(self, T):
        """Enclosure of the velocity over the time ball T (constant on a line, rotating on an arc)."""
        if self.kind == "stand":
            return (flint.arb(0), flint.arb(0))
        if self.kind == "line":
            return self.rate
        psi = self.omega * (T - self.t0)
        cs, sn = psi.cos(), psi.sin()
        x, y = self.rel
        return (self.omega * (-x * sn - y * cs), self.omega * (x * cs - y * sn))

    def at(self, T):
        if self.kind == "stand":
            return self.a
        dt = T - self.t0
        if self.kind == "line":
            return (self.a[0] + self.rate[0] * dt, self.a[1] + self.rate[1] * dt)
        psi = self.omega * dt
        cs, sn = psi.cos(), psi.sin()
        x, y = self.rel
        return (self.c[0] + x * cs - y * sn, self.c[1] + x * sn + y * cs)


def ball_phase(K, ph) -> "_BallPhase":
    """The phase's balls at the branch-and-bound precision, made once per phase."""
    if ph.balls is None:
        old = flint.ctx.prec
        flint.ctx.prec = BNB_PREC
        try:
            ph.balls = _BallPhase(K, ph)
        finally:
            flint.ctx.prec = old
    return ph.balls


def _sq_enclosure(K, pa, pb, u, v, memo):
    """An arb ball holding |a(t) − b(t)|² for every t ∈ [u, v]: both positions enclosed over the time ball."""
    old = flint.ctx.prec
    flint.ctx.prec = BNB_PREC
    try:
        A, B = ball_phase(K, pa), ball_phase(K, pb)
        balls = []
        for t in (u, v):  # u, v are phase ends: the same few numbers again and again
            hit = memo.get(("ball", id(t)))
            if hit is None or hit[1] is not t:
                hit = memo[("ball", id(t))] = (to_arb(t), t)
            balls.append(hit[0])
        T = balls[0].union(balls[1])
        (ax, ay), (bx, by) = A.at(T), B.at(T)
        return _square(ax - bx) + _square(ay - by)
    finally:
        flint.ctx.prec = old


def _square(x):
    """x² as a ball.  Not ``x ** 2``: python-flint computes that as a real power, which is nan for a ball holding 0
    (two mirrored agents' y difference, say) — every box was then undecided.  x·x does not know its factors are one
    number, so the negative part it may hold is cut off."""
    return (x * x).nonnegative_part()


def branch_and_bound(K, pa, pb, u, v, bound_sq):
    """Decide min over t ∈ [u, v] of |a(t) − b(t)|² ≥ bound (u, v finite kernel numbers).

    Returns ("safe", lo, hi, touch) — lo a double lower bound of the minimum (every box decided ≥ bound), hi the
    smallest squared distance enclosure's upper end seen at a sampled instant, touch True when an end of [u, v] is
    an exact contact —, ("violated", t, d, lo, where) with t an instant of [u, v] where the squared distance is
    decided < bound (d its ball; lo an arb lower bound of the minimum over [u, v], ``where`` the two centres at t
    as float pairs), or ("undecided", t_lo, t_hi).

    Best first: the box of smallest lower bound is split next, so the search goes where the agents are closest and
    never bisects towards a well-separated end (depth first, it once split [0, 2] down to [0, 5·10⁻³²⁴] next to an
    end 2.8 apart).  No box is split below 2⁻⁶⁰ of the interval; an unsafe box that small, the budget spent, or more
    than ``BNB_MAX_STRADDLING`` unsafe boxes at once (a contact held over time) is undecided.  After a violation the search goes on a little, only to bound the minimum for the reported depth.

    An end whose distance ball straddles the bound is decided exactly when both positions there are exact (piece
    ends, lines): below the bound is a violation; exactly at it — a contact, safe for open discs — the boxes next
    to it are safe when the derivative enclosure shows the distance growing away from it (the mean value
    theorem).  The derivative there is a linear form in the angular speeds with algebraic coefficients; against
    a line or a standing point it cannot vanish unless its coefficient does (a non-zero algebraic angle has a
    transcendental cosine, Lindemann–Weierstrass), so bisection reaches a box that proves it.  Safe boxes are
    refined a little further only to tighten the reported minimum; the safety decision never depends on it."""
    import heapq

    old = flint.ctx.prec
    flint.ctx.prec = BNB_PREC
    try:
        A, B = ball_phase(K, pa), ball_phase(K, pb)
        bound = to_arb(bound_sq)
        u_lo, u_hi = K.interval(u) if K.exact else (float(u), float(u))
        v_lo, v_hi = K.interval(v) if K.exact else (float(v), float(v))

        def dist_sq(T):
            (ax, ay), (bx, by) = A.at(T), B.at(T)
            return _square(ax - bx) + _square(ay - by)

        def slope_box(T):
            (ax, ay), (bx, by) = A.at(T), B.at(T)
            (vax, vay), (vbx, vby) = A.velocity(T), B.velocity(T)
            return 2 * ((ax - bx) * (vax - vbx) + (ay - by) * (vay - vby))

        def dist_sq_box(lo, hi):
            """Natural enclosure over [lo, hi] intersected with the mean-value form
            g(m) + g'([lo, hi])·([lo, hi] − m), g' = 2 (a − b)·(a' − b') — both contain every value."""
            T = flint.arb(lo).union(flint.arb(hi))
            natural = dist_sq(T)
            m = lo + (hi - lo) / 2
            mean_value = dist_sq(flint.arb(m)) + slope_box(T) * (T - flint.arb(m))
            if natural.overlaps(mean_value):
                return natural.intersection(mean_value)
            return natural

        def lower(d) -> float:
            """The largest double ≤ every value of the ball (a 4 stays 4: contacts must not look closer)."""
            low = d.lower()
            x = float(low)
            if not math.isfinite(x):
                return -math.inf
            return x if flint.arb(x) <= low else math.nextafter(x, -math.inf)

        b_mid = bound.mid()

        def key(d) -> float:
            """Heap order: the lower end relative to the bound, so that 10⁻¹⁵ below 4 still orders boxes."""
            x = float((d.lower() - b_mid).lower())
            return x if math.isfinite(x) else -math.inf

        best_up = np.inf
        worst = None  # (squared distance ball, instant, time ball) of the closest sampled instant below the bound
        touch = {}  # "u" / "v": the end is an exact contact (distance exactly the bound)
        for name, t, ball, exact_t in (("u", u_lo, to_arb(u), u), ("v", v_lo, to_arb(v), v)):
            d = dist_sq(ball)
            if d < bound:
                worst = (d, t, ball)
            elif not d >= bound:  # straddles: decide exactly where the positions are exact
                pa_t, pb_t = position_at(K, pa, exact_t), position_at(K, pb, exact_t)
                if pa_t is not None and pb_t is not None:
                    end_sq = squared_distance(K, pa_t, pb_t)
                    c = K.cmp(end_sq, bound_sq)
                    if c < 0:  # below, exactly: its own ball (128 bits) carries the depth
                        worst = (to_arb(end_sq), t, ball)
                    if c == 0:
                        touch[name] = True
            best_up = min(best_up, float(d.upper()))
        min_width = (v_hi - u_lo) * 2.0 ** -60
        heap, boxes, unsafe, settled = [], 0, 0, []  # settled: lower ends (arb) of boxes no longer split

        def push(lo, hi):
            nonlocal boxes, unsafe
            boxes += 1
            dsq = dist_sq_box(lo, hi)
            safe = dsq >= bound
            if not safe and (("u" in touch and lo == u_lo) or ("v" in touch and hi == v_hi)):
                g = slope_box(flint.arb(lo).union(flint.arb(hi)))
                # growing away from the contact end over the whole box: every value ≥ the end's, = the bound
                if (lo == u_lo and "u" in touch and g >= 0) or (hi == v_hi and "v" in touch and g <= 0):
                    return  # its minimum is the contact's, exactly the bound: the caller offers that (touch)
            unsafe += not safe
            heapq.heappush(heap, (key(dsq), boxes, lo, hi, safe, dsq.lower()))

        push(u_lo, v_hi)
        depth_budget = boxes + BNB_BOXES // 4  # after a violation: boxes spent on the reported depth only
        while heap:
            _, _, lo, hi, safe, low = heap[0]
            if worst is not None:  # the minimum is in [low, worst]: stop once that pins the depth to 0.1 %
                if boxes >= depth_budget or worst[0].upper() - low <= (bound - worst[0].upper()) * 1e-3:
                    break
            elif unsafe == 0 and (boxes >= BNB_BOXES // 2 or float(low) >= best_up * (1 - 1e-6)):
                break  # every box safe, and the reported minimum tight enough (display only)
            if worst is None and unsafe > BNB_MAX_STRADDLING:
                spans = [(h[2], h[3]) for h in heap if not h[4]]
                return ("undecided", min(a for a, _ in spans), max(b for _, b in spans))
            heapq.heappop(heap)
            unsafe -= not safe
            mid = lo + (hi - lo) / 2
            if not (lo < mid < hi and hi - lo > min_width) or boxes >= BNB_BOXES:
                if not safe and worst is None:
                    return ("undecided", lo, hi)
                settled.append(low)
                continue
            if u_hi < mid < v_lo:  # an instant truly inside the common interval
                dm = dist_sq(flint.arb(mid))
                if dm < bound and (worst is None or dm.upper() < worst[0].upper()):
                    if worst is None:
                        depth_budget = boxes + BNB_BOXES // 4
                    worst = (dm, mid, flint.arb(mid))
                best_up = min(best_up, float(dm.upper()))
            push(lo, mid)
            push(mid, hi)
        lows = settled + [h[5] for h in heap]
        if worst is not None:
            d, t, ball = worst
            lowest = d.lower()
            for x in lows:  # exact ends (radius 0): compared exactly, not as doubles that may tie
                if x < lowest:
                    lowest = x
            (ax, ay), (bx, by) = A.at(ball), B.at(ball)
            where = ([float(ax.mid()), float(ay.mid())], [float(bx.mid()), float(by.mid())])
            return ("violated", t, d, lowest, where)
        return ("safe", min([math.inf] + [lower(x) for x in lows]), best_up, bool(touch))
    finally:
        flint.ctx.prec = old


# ----- the pairwise check ------------------------------------------------------------------------------------
def _boxes(K, phases_per_agent):
    """Double boxes enclosing every position each agent ever takes (arcs: their whole circle's box)."""
    from ..numbers.interval import enclose

    out = np.empty((len(phases_per_agent), 4))
    for i, phases in enumerate(phases_per_agent):
        vals, radii = [], []
        for ph in phases:
            vals += [ph.a[0], ph.a[1]]
            if ph.kind != "stand":
                vals += [ph.b[0], ph.b[1]]
            if ph.kind == "arc":
                vals += [ph.piece.center[0], ph.piece.center[1]]
                radii.append(ph.piece.radius_sq)
        ia = enclose(K, vals)
        rho = float(enclose(K, radii).sqrt().hi.max()) if radii else 0.0
        xs_lo, xs_hi, ys_lo, ys_hi = ia.lo[0::2], ia.hi[0::2], ia.lo[1::2], ia.hi[1::2]
        out[i] = (xs_lo.min() - rho, ys_lo.min() - rho, xs_hi.max() + rho, ys_hi.max() + rho)
        if rho:
            out[i] = (np.nextafter(out[i, 0], -np.inf), np.nextafter(out[i, 1], -np.inf),
                      np.nextafter(out[i, 2], np.inf), np.nextafter(out[i, 3], np.inf))
    return out


def _box_gap_sq(boxes):
    """Double lower bounds of the squared distance between every two boxes (rounded down)."""
    def gap(lo, hi):
        g = np.maximum(np.nextafter(lo[None, :] - hi[:, None], -np.inf),
                       np.nextafter(lo[:, None] - hi[None, :], -np.inf))
        return np.maximum(g, 0.0)

    gx, gy = gap(boxes[:, 0], boxes[:, 2]), gap(boxes[:, 1], boxes[:, 3])
    return np.nextafter(np.nextafter(gx * gx, 0) + np.nextafter(gy * gy, 0), 0)


def _overlaps(K, pa, pb):
    """Common closed time interval [u, v] of two phases, or None (None ends = unbounded)."""
    u = pa.t0 if pb.t0 is None else pb.t0 if pa.t0 is None else (pa.t0 if K.cmp(pa.t0, pb.t0) >= 0 else pb.t0)
    v = pa.t1 if pb.t1 is None else pb.t1 if pa.t1 is None else (pa.t1 if K.cmp(pa.t1, pb.t1) <= 0 else pb.t1)
    if u is not None and v is not None and K.cmp(u, v) > 0:
        return None
    return u, v


def _phase_box(K, ph):
    """A double box enclosing every position of the phase (an arc: its circle's box), cached on the phase."""
    box = ph.box
    if box is None:
        from ..numbers.interval import enclose

        vals = [ph.a[0], ph.a[1]] + ([ph.b[0], ph.b[1]] if ph.kind != "stand" else [])
        rho = 0.0
        if ph.kind == "arc":
            vals += [ph.piece.center[0], ph.piece.center[1]]
            rho = float(enclose(K, [ph.piece.radius_sq]).sqrt().hi.max())
        ia = enclose(K, vals)
        box = tuple(float(x) for x in (
            np.nextafter(ia.lo[0::2].min() - rho, -np.inf), np.nextafter(ia.lo[1::2].min() - rho, -np.inf),
            np.nextafter(ia.hi[0::2].max() + rho, np.inf), np.nextafter(ia.hi[1::2].max() + rho, np.inf)))
        ph.box = box
    return box


def _box_gap_lower(ba, bb) -> float:
    """A double lower bound of the squared distance between two boxes (every rounding stepped down)."""
    gx = max(math.nextafter(ba[0] - bb[2], -math.inf), math.nextafter(bb[0] - ba[2], -math.inf), 0.0)
    gy = max(math.nextafter(ba[1] - bb[3], -math.inf), math.nextafter(bb[1] - ba[3], -math.inf), 0.0)
    return math.nextafter(math.nextafter(gx * gx, 0.0) + math.nextafter(gy * gy, 0.0), 0.0)


def check_pair(K, i, j, phases_i, phases_j, bound, required, minimum, out, memo=None):
    """Every two phases of agents i and j that share time.  Exact contacts (distance exactly 2r) are safe: they
    are decided exactly — straight motion by the quadratic's minimum, an arc by the exact distance of the point
    sets, by a rigid rotation's constant distance, or at an end of the common interval (see
    :func:`branch_and_bound`)."""
    exact_count = 0
    memo = {} if memo is None else memo
    b_hi = K.interval(bound)[1] if K.exact else float(bound)
    bound_ball = None
    for pa in phases_i:
        for pb in phases_j:
            if pa.span[1] < pb.span[0] or pb.span[1] < pa.span[0]:
                continue  # certainly no common instant
            common = _overlaps(K, pa, pb)
            if common is None:
                continue
            gap_lo = _box_gap_lower(_phase_box(K, pa), _phase_box(K, pb))
            if gap_lo >= b_hi and gap_lo > minimum.hi:
                continue  # safe, and too far apart to hold the minimum
            u, v = common
            if u is not None and v is not None:  # where both are during [u, v]: often far apart in time
                enc = _sq_enclosure(K, pa, pb, u, v, memo)
                if bound_ball is None:
                    bound_ball = to_arb(bound)
                if enc >= bound_ball and float(enc.lower()) > minimum.hi:
                    continue  # safe, and too far apart to hold the minimum
            where = {"move": pa.move if pa.move is not None else pb.move, "agent": i,
                     "piece": pa.piece_index, "other_agent": j}
            if pa.kind != "arc" and pb.kind != "arc":
                exact_count += 1
                sq_min, t = min_sq_affine(K, pa, pb, u, v, memo)
                c = memo.get(id(sq_min))
                if c is None or c[1] is not sq_min:
                    c = (K.cmp(sq_min, bound), sq_min)
                    memo[id(sq_min)] = c
                c = c[0]
                minimum.offer(bound if c == 0 else sq_min, where)  # a contact: the same number, cheaply compared
                if c < 0:
                    out.append(_affine_violation(K, i, j, pa, pb, sq_min, t, u, required, where))
                continue
            if u is None or v is None:  # cannot happen: an arc phase is bounded in time
                raise AssertionError("unbounded arc phase")
            exact_count += _check_arc_pair(K, i, j, pa, pb, u, v, bound, required, minimum, out, where)
    return exact_count


def _point_json(K, p) -> dict:
    return {"exact": [K.to_str(p[0]), K.to_str(p[1])], "float": [K.to_float(p[0]), K.to_float(p[1])]}


def _affine_violation(K, i, j, pa, pb, sq_min, t, u, required, where) -> Violation:
    """Two straight or standing agents closest at the exact instant t: distance, gap, depth and both centres."""
    d, gap = measure(K, sq_min, required)
    r = required / 2
    at = t if t is not None else u
    extra = {}
    if at is not None:
        extra = {"point": _point_json(K, position_at(K, pa, at)), "other_point": _point_json(K, position_at(K, pb, at))}
    when = "at every instant" if t is None else f"at t = {K.to_float(t):.17g}"
    return Violation("agent_gap", f"agents {i} and {j} are {K.to_float(d):.17g} apart {when} (need "
                     f"{K.to_str(required)}; {shortfall(K, gap, r)})", **where, distance=K.to_str(d),
                     distance_float=K.to_float(d), required=K.to_str(required), gap=K.to_str(gap),
                     gap_float=K.to_float(gap), depth_r=depth_in_r(K, gap, r),
                     time=None if t is None else [K.to_float(t), K.to_float(t)], **extra)


def _check_arc_pair(K, i, j, pa, pb, u, v, bound, required, minimum, out, where) -> int:
    """One pair of phases with an arc: a standing point first by the exact static distance (cheap, and where
    plans touch most), then branch and bound, then the exact fallbacks for what it could not decide."""
    exact_count = 0
    if pa.kind == "stand" or pb.kind == "stand":
        exact_count += 1
        static = _static_sq(K, pa, pb, u, v)
        if K.cmp(static, bound) >= 0:
            if (K.interval(static)[0] if K.exact else float(static)) > minimum.hi:
                return exact_count
            result = branch_and_bound(K, pa, pb, u, v, bound)
            if result[0] == "safe":
                minimum.offer_enclosure(result[1], result[2], where)
                if result[3]:
                    minimum.offer(bound, where)  # an exact contact at an end of the common interval
                return exact_count
            arc = pa if pa.kind == "arc" else pb
            if K.cmp(u, arc.t0) == 0 and K.cmp(v, arc.t1) == 0:  # the whole arc: its distance is the minimum
                minimum.offer(bound if K.cmp(static, bound) == 0 else static, where)
            else:
                _offer_lower(K, minimum, static, where)
            return exact_count
    result = branch_and_bound(K, pa, pb, u, v, bound)
    if result[0] == "safe":
        minimum.offer_enclosure(result[1], result[2], where)
        if result[3]:
            minimum.offer(bound, where)  # an exact contact at an end of the common interval
        return exact_count
    if result[0] == "violated":
        out.append(_enclosed_violation(K, i, j, result, required, minimum, where))
        return exact_count
    exact_count += 1
    if pa.kind != "stand" and pb.kind != "stand":
        static = _static_sq(K, pa, pb, u, v)
        if K.cmp(static, bound) >= 0:
            _offer_lower(K, minimum, static, where)
            return exact_count
    rigid = rigid_rotation_sq(K, pa, pb)
    if rigid is not None:
        c = K.cmp(rigid, bound)
        minimum.offer(bound if c == 0 else rigid, where)
        if c < 0:
            out.append(gap_violation(K, "agent_gap", lambda d: f"agents {i} and {j} turn rigidly {d} apart",
                                     where, rigid, required))
        return exact_count
    out.append(Violation("undecided", f"agents {i} and {j}: separation on t ∈ [{result[1]:.17g}, "
                         f"{result[2]:.17g}] undecided within the branch-and-bound budget", **where,
                         required=K.to_str(required), time=[result[1], result[2]]))
    return exact_count


def _enclosed_violation(K, i, j, result, required, minimum, where) -> Violation:
    """A violation branch and bound found: decided below 2r at one instant; the distance and the depth (in r) are
    reported as enclosures — the sampled instant's upper end and the search's lower bound of the minimum."""
    _, t, d, lowest, (p_i, p_j) = result
    old = flint.ctx.prec
    flint.ctx.prec = BNB_PREC
    try:
        two_r = to_arb(required)
        r = two_r / 2
        dist_hi, dist_lo = d.upper().sqrt(), lowest.nonnegative_part().sqrt()
        depth_lo, depth_hi = ((two_r - dist_hi) / r).lower(), ((two_r - dist_lo) / r).upper()
        short_lo, short_hi = float((two_r - dist_hi).lower()), float((two_r - dist_lo).upper())
        minimum.offer_enclosure(float(lowest.lower()), math.nextafter(float(d.upper()), math.inf), where)
    finally:
        flint.ctx.prec = old
    depth_lo, short_lo = max(depth_lo, flint.arb(0)), max(short_lo, 0.0)  # below the bound: decided, if not shown
    size = f"{short_lo:.2g}" if f"{short_lo:.2g}" == f"{short_hi:.2g}" else f"{short_lo:.2g} to {short_hi:.2g}"
    in_r = "" if K.cmp(K.num(required), K.num(2)) == 0 else f" = {float(depth_lo):.2g} r"
    return Violation("agent_gap", f"agents {i} and {j} are closer than {K.to_str(required)} at t ≈ {t:.17g}: "
                     f"distance in [{float(dist_lo):.17g}, {float(dist_hi):.17g}] (need {K.to_str(required)}; "
                     f"short by {size}{in_r})", **where, required=K.to_str(required), time=[t, t],
                     distance_float=float(dist_hi), gap_float=-short_lo, depth_r=float(depth_lo),
                     depth_r_bounds=[float(depth_lo), float(depth_hi)], point={"float": p_i},
                     other_point={"float": p_j})


def _offer_lower(K, minimum, sq_lower, where) -> None:
    """Only a lower bound of the pair's minimum is known (the distance of the point sets they sweep)."""
    minimum.offer_enclosure(K.interval(sq_lower)[0] if K.exact else float(sq_lower), np.inf, where)


def check_timed(K, plan, starts, all_pieces, bound, required, minimum, out) -> int:
    """All pairs of agents over the whole time line.  Pairs whose motion boxes are decided ≥ 2r apart are safe
    without looking further; for the minimum they are visited afterwards only while they could still beat it."""
    by_agent = {}
    for entry in all_pieces:
        i, pieces, usable = entry
        by_agent.setdefault(plan.moves[i].agent, (i, plan.moves[i], pieces, usable))  # a 2nd move is a violation
    vanish = plan.at_goal == "vanish"
    phases = [_phases(K, starts[a], by_agent.get(a), out, vanish) for a in range(len(starts))]
    n = len(starts)
    if n < 2:
        return 0
    gap_sq = _box_gap_sq(_boxes(K, phases))
    b_hi = K.interval(bound)[1] if K.exact else float(bound)
    iu, ju = np.triu_indices(n, 1)
    g = gap_sq[iu, ju]
    exact_count = 0
    memo: dict = {}
    near = g < b_hi
    for i, j in zip(iu[near], ju[near]):
        exact_count += check_pair(K, int(i), int(j), phases[i], phases[j], bound, required, minimum, out, memo)
    far = np.nonzero(~near)[0]
    for k in far[np.argsort(g[far], kind="stable")]:
        if g[k] > minimum.hi:
            break
        exact_count += check_pair(K, int(iu[k]), int(ju[k]), phases[iu[k]], phases[ju[k]], bound, required,
                                  minimum, [], memo)
    return exact_count
