"""Concurrent schedules from certified sequential plans (issue 13): the same paths, every robot moving as early as
it safely can, certified in space-time before anyone sees them.

**Exact times.**  An arc's length is ρ·θ, transcendental, so "exactly unit speed" has no exact time to write.
Every piece instead gets a *rational duration*: the smallest multiple of 10⁻⁹ at or above a rigorous arb upper
bound of its length.  A robot therefore moves at constant speed in (1 − 10⁻⁹/|piece|, 1] on each piece — unit
speed to nine digits, never faster — and every time in the output is a rational number: start times on a grid of
10⁻⁶, piece boundaries start + Σ durations.  The certifier then decides every pair exactly from rational times and
the path's own exact points; nothing here is trusted.

**Method: earliest-start list scheduling in plan order.**  Robots are scheduled in the order of the sequential
plan.  Robot j starts at the earliest s ≥ 0 at which it is clear of every robot scheduled before it, over all
time: each robot stands at its start until it starts, moves along its path, then stands at its goal.  Scheduling
``s_j ≥ end of every earlier robot`` is always safe — that is exactly the sequential plan's situation, which
``check`` certified — so the method never does worse than sequential execution and always terminates.

The bad start offsets δ = s_j − s_i of a pair come from samples of both paths every h = r/8 of time (speed ≤ 1:
samples are ≤ h apart in time and in space).  Two samples closer than 2r + h + μ forbid δ within ±h of the
difference of their times (a sample at the start of i stands for i waiting there, one at the end of j for j
standing at its goal: those forbid every earlier δ).  Outside the union the true distance is ≥ 2r + μ, μ = 10⁻⁶ r,
except against the two positions the sequential certificate already proved safe for every instant (the later
robot's start against the earlier one's path, the earlier one's goal against the later one's path).  The float
sampling only *chooses* the start; ``check`` decides it.  Should it ever reject (it has not on any benchmark), the
robot named in the first violation is pushed to the end of every earlier robot and the later ones rescheduled.

Hand-written: no library schedules continuous motions of discs along fixed paths; the near-pair search is
scipy's ``cKDTree``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import flint
import numpy as np
from scipy.spatial import cKDTree

from .certify import certify
from .certify.motion import move_pieces
from .geometry.pieces import Segment
from .geometry.predicates import points_equal
from .geometry.lengths import piece_length_ball, turn_ball
from .model.plan import Move, Plan
from .numbers import exact, get_kernel

#: piece durations are multiples of 1/DURATION_DENOMINATOR at or above the length
DURATION_DENOMINATOR = 10 ** 9
#: start times are multiples of 1/START_DENOMINATOR
START_DENOMINATOR = 10 ** 6
#: float safety margin of the chosen starts, relative to r (the certifier decides exactly anyway)
MARGIN = 1e-6
#: sampling step of the paths in time, relative to r
STEP = 0.125
#: how many times a rejected schedule is repaired before giving up (never needed so far)
MAX_REPAIRS = 50


class ScheduleRefused(Exception):
    """The input plan is not certified: no schedule is made.  ``certificate`` says why."""

    def __init__(self, message, certificate):
        super().__init__(message)
        self.certificate = certificate


@dataclass
class Schedule:
    plan: Plan  # the timed plan (kind "timed"), certified
    starts: list  # exact start time of every move (mpq), in plan order
    durations: list  # per move: exact piece durations (mpq)
    lengths: list  # per move: (lo, hi), the doubles of a rigorous enclosure's ends (for the table, not a verdict)
    certificate: object  # the timed plan's certificate
    seconds_schedule: float = 0.0
    seconds_certify: float = 0.0
    repairs: int = 0
    stats: dict = field(default_factory=dict)

    @property
    def makespan(self):
        """Exact: the latest end time (0 for an empty plan)."""
        ends = [s + sum(d, exact.rational(0)) for s, d in zip(self.starts, self.durations)]
        return max(ends) if ends else exact.rational(0)

    def summary(self) -> dict:
        """The makespan table's row: sequential time Σ|γ_i|, makespan, lower bound max|γ_i|, their ratios."""
        seq = sum(hi for _lo, hi in self.lengths) if self.lengths else 0.0
        lower = max((lo for lo, _hi in self.lengths), default=0.0)
        mk = float(self.makespan)
        K = get_kernel("exact")
        return {"moves": len(self.starts), "sequential_time": seq, "makespan": mk,
                "makespan_exact": K.to_str(self.makespan), "lower_bound": lower,
                "ratio": mk / lower if lower > 0 else 1.0, "speedup": seq / mk if mk > 0 else 1.0,
                "certified": self.certificate.certified, "repairs": self.repairs,
                "seconds_schedule": round(self.seconds_schedule, 6),
                "seconds_certify": round(self.seconds_certify, 6), **self.stats}


# ----- exact durations ---------------------------------------------------------------------------------------
def duration(K, piece):
    """The least multiple of 1/DURATION_DENOMINATOR at or above every value of a rigorous enclosure of the piece's
    length (so ≥ the length, by < 10⁻⁹ plus the enclosure's width); 0 for a point piece (an arc whose ends
    coincide turns 0: the format cannot express a full turn)."""
    if points_equal(K, piece.start, piece.end):
        return exact.rational(0)
    scaled = piece_length_ball(K, piece) * DURATION_DENOMINATOR
    n = max(1, math.ceil(float(scaled.upper())) - 1)  # a guess from below (the double may round either way)
    while not flint.arb(n) >= scaled:  # rigorous: n is at or above every value of the ball
        n += 1
    return exact.rational(n) / DURATION_DENOMINATOR


# ----- float sampling of the motions -----------------------------------------------------------------------
def _pieces_float(K, pieces):
    out = []
    for p in pieces:
        a = (K.to_float(p.start[0]), K.to_float(p.start[1]))
        b = (K.to_float(p.end[0]), K.to_float(p.end[1]))
        if isinstance(p, Segment):
            out.append(("line", a, b))
        else:
            c = (K.to_float(p.center[0]), K.to_float(p.center[1]))
            out.append(("arc", a, b, c, float(turn_ball(K, p).mid())))
    return out


def sample_path(fpieces, durations, step):
    """(local times, positions) of a path sampled at most ``step`` apart in time (piece ends included)."""
    ts, xs = [np.zeros(1)], [np.array([fpieces[0][1]]) if fpieces else np.zeros((0, 2))]
    t0 = 0.0
    for fp, d in zip(fpieces, durations):
        d = float(d)
        if d == 0.0:
            continue
        n = max(1, math.ceil(d / step))
        f = np.arange(1, n + 1) / n
        if fp[0] == "line":
            a, b = np.array(fp[1]), np.array(fp[2])
            pts = a[None, :] + f[:, None] * (b - a)[None, :]
        else:
            a, c, turn = np.array(fp[1]), np.array(fp[3]), fp[4]
            u = a - c
            ang = f * turn
            cs, sn = np.cos(ang), np.sin(ang)
            pts = np.stack([c[0] + u[0] * cs - u[1] * sn, c[1] + u[0] * sn + u[1] * cs], axis=1)
        ts.append(t0 + f * d)
        xs.append(pts)
        t0 += d
    return np.concatenate(ts), np.concatenate(xs)


# ----- the scheduler ---------------------------------------------------------------------------------------
def _earliest(intervals_lo, intervals_hi, floor: float) -> float:
    """The least s ≥ floor outside every closed interval [lo, hi] (vectorised sweep: sorted by lo, the first lo
    above everything covered so far)."""
    keep = intervals_hi >= floor
    if not keep.any():
        return floor
    order = np.argsort(intervals_lo[keep], kind="stable")
    lo, hi = intervals_lo[keep][order], intervals_hi[keep][order]
    covered = np.maximum(np.maximum.accumulate(hi), floor)  # covered up to here after interval k
    before = np.concatenate(([floor], covered[:-1]))
    gaps = np.nonzero(lo > before)[0]
    return float(before[gaps[0]]) if len(gaps) else float(covered[-1])


def _grid_up(x: float, strictly_above: bool):
    """An exact multiple of 1/START_DENOMINATOR at or above the double x (strictly, when x is a bad end)."""
    n = math.ceil(x * START_DENOMINATOR)
    q = exact.rational(n) / START_DENOMINATOR
    while q < exact.rational(x) or (strictly_above and q == exact.rational(x)):
        q += exact.rational(1) / START_DENOMINATOR
    return q


METHODS = ("intervals", "dag")


def schedule(instance, plan, step: "float | None" = None, margin: "float | None" = None,
             check_input: bool = True, progress=None, method: str = "intervals") -> Schedule:
    """A certified timed plan for a sequential ``plan`` (see the module docstring).  Raises
    :class:`ScheduleRefused` when ``check_input`` and ``check`` does not certify the input.

    ``method="dag"`` is the comparison the choice was made on (docs/planner.md): a robot starts only after every
    earlier robot whose swept tube comes within 2r + h + μ of its own has *ended* (precedence on the interaction
    graph) instead of at the earliest instant outside their conflict intervals."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}")
    K = get_kernel("exact")
    if plan.kind != "sequential":
        from .errors import MalformedInput

        raise MalformedInput("schedule needs a sequential plan (this one is timed)", "plan: kind")
    if check_input:
        cert = certify(instance, plan, kernel="exact")
        if not cert.certified:
            v = cert.violations[0]
            raise ScheduleRefused(f"the sequential plan is not certified: [{v.check}] {v.message}", cert)
    t_start = time.perf_counter()
    r = float(instance.radius)
    h = (STEP if step is None else step) * r
    mu = (MARGIN if margin is None else margin) * r
    n = len(plan.moves)
    pieces = [move_pieces(K, mv) for mv in plan.moves]
    durations = [[duration(K, p) for p in ps] for ps in pieces]
    lengths = []
    for ps in pieces:
        total = flint.arb(0)
        for p in ps:
            total += piece_length_ball(K, p)
        lengths.append((float(total.lower()), float(total.upper())))
    totals = [float(sum(d, exact.rational(0))) for d in durations]

    # every sample of every path; near pairs of samples of different moves, once
    owner, local, first, last, pts = [], [], [], [], []
    for i, ps in enumerate(pieces):
        ts, xs = sample_path(_pieces_float(K, ps), durations[i], h) if ps else (np.zeros(1), np.array(
            [[K.to_float(plan.moves[i].path.start[0]), K.to_float(plan.moves[i].path.start[1])]]))
        owner.append(np.full(len(ts), i))
        local.append(ts)
        first.append(np.arange(len(ts)) == 0)
        last.append(np.arange(len(ts)) == len(ts) - 1)
        pts.append(xs)
    if n == 0:  # nothing moves: the empty schedule (still certified below, like any other)
        owner, local, first, last, pts = (np.zeros(0, int), np.zeros(0), np.zeros(0, bool), np.zeros(0, bool),
                                          np.zeros((0, 2)))
    else:
        owner, local = np.concatenate(owner), np.concatenate(local)
        first, last, pts = np.concatenate(first), np.concatenate(last), np.concatenate(pts)
    pairs = (cKDTree(pts).query_pairs(2 * r + h + mu, output_type="ndarray") if len(pts)
             else np.zeros((0, 2), dtype=np.intp))
    p, q = pairs[:, 0], pairs[:, 1]
    keep = owner[p] != owner[q]
    p, q = p[keep], q[keep]
    swap = owner[p] > owner[q]  # p: the earlier move i, q: the later move j
    p, q = np.where(swap, q, p), np.where(swap, p, q)
    # bad offsets δ = s_j − s_i: [a − b − h, a − b + h]; unbounded below when i waits at its start (a = 0) or j
    # stands at its goal (b = L_j)
    a, b = local[p], local[q]
    lo = np.where(first[p] | last[q], -np.inf, a - b - h)
    hi = a - b + h
    by_j = np.argsort(owner[q], kind="stable")
    j_of = owner[q][by_j]
    bounds = np.searchsorted(j_of, np.arange(n + 1))
    stats = {"sample_points": int(len(pts)), "near_sample_pairs": int(len(p))}

    forced = [0.0] * n  # a floor on each start (raised only by a repair)
    starts: list = [None] * n
    starts_f = np.zeros(n)  # their doubles, for the float choice

    def place(j_from: int) -> None:
        for j in range(j_from, n):
            sel = by_j[bounds[j]:bounds[j + 1]]
            i = owner[p][sel]
            s_i = starts_f[i]
            if method == "dag":
                s = max([forced[j]] + [starts_f[k] + totals[k] for k in set(i.tolist())])
            else:
                s = _earliest(s_i + lo[sel], s_i + hi[sel], forced[j])
            starts[j] = _grid_up(s, strictly_above=s > forced[j])
            starts_f[j] = float(starts[j])
            if progress is not None:
                progress(j + 1, n)

    place(0)
    seconds_schedule = time.perf_counter() - t_start
    repairs, seconds_certify = 0, 0.0
    while True:
        timed = _timed_plan(plan, starts, durations)
        t0 = time.perf_counter()
        cert = certify(instance, timed, kernel="exact")
        seconds_certify += time.perf_counter() - t0
        if cert.certified or repairs >= MAX_REPAIRS:
            break
        # repair: the later move of the first failing pair waits for every earlier move to end (always safe)
        agent_move = {mv.agent: k for k, mv in enumerate(plan.moves)}
        bad = [max(agent_move.get(v.agent, -1), agent_move.get(v.other_agent, -1)) for v in cert.violations
               if v.agent is not None]
        j = min(k for k in bad if k >= 0) if any(k >= 0 for k in bad) else None
        if j is None:
            break
        ends = [starts_f[k] + totals[k] for k in range(j)]
        forced[j] = max(max(ends, default=0.0), forced[j] + h)
        t1 = time.perf_counter()
        place(j)
        seconds_schedule += time.perf_counter() - t1
        repairs += 1
    return Schedule(plan=timed, starts=list(starts), durations=durations, lengths=lengths, certificate=cert,
                    seconds_schedule=seconds_schedule, seconds_certify=seconds_certify, repairs=repairs,
                    stats=stats)


def _timed_plan(plan, starts, durations) -> Plan:
    moves = []
    for mv, s, ds in zip(plan.moves, starts, durations):
        times, t = [s], s
        for d in ds:
            t = t + d
            times.append(t)
        moves.append(Move(mv.agent, mv.goal, mv.path, times, dict(mv.info)))
    return Plan(moves=moves, radius=plan.radius, kind="timed", algorithm=plan.algorithm, kernel="exact")
