"""Speed (issue 20): in a timed plan no piece is faster than the plan's ``max_speed`` V, decided exactly.

A piece on [t0, t1] of length L keeps the bound when L ≤ V·(t1 − t0), i.e. its duration is ≥ L/V.  A segment's
L² is an exact number, so squares are compared exactly.  An arc's length ρ·θ is transcendental when θ ≠ 0 (cos θ =
u·w/ρ² is algebraic, and a non-zero algebraic angle has a transcendental cosine: Lindemann–Weierstrass), so it is
never equal to the algebraic V·(t1 − t0): arb enclosures at rising precision decide it, and only the precision cap
can leave it ``undecided`` (never "within the bound").  A positive length in zero time is the ``timing`` check's.
"""

from __future__ import annotations

import flint

from .certificate import Violation
from ..geometry.pieces import Segment
from ..geometry.predicates import squared_distance

#: arb working precisions (bits) tried in turn for an arc's length against V·(t1 − t0)
ARC_PRECISIONS = (128, 512, 2048)


def check_speed(K, plan, all_pieces, r, out, slack=None) -> int:
    """Every usable piece of every timed move against ``plan.max_speed``; ``slack`` (a kernel number or None): a
    piece may be ahead of the bound by that much distance (``--tolerance``).  Returns the exact decisions made."""
    V = K.num(plan.max_speed)
    count = 0
    for i, pieces, usable in all_pieces:
        mv = plan.moves[i]
        times = [K.num(t) for t in mv.times]
        for k, p in enumerate(pieces):
            dt = times[k + 1] - times[k]
            if not usable[k] or K.sign(dt) == 0:
                continue
            reach = V * dt if slack is None else V * dt + slack
            count += 1
            if isinstance(p, Segment):
                length_sq = squared_distance(K, p.start, p.end)
                if K.cmp(length_sq, reach * reach) > 0:
                    length = K.sqrt(length_sq)
                    out.append(_violation(K, i, mv, k, times, V, K.to_float(length), K.to_float(length - reach),
                                          r))
                continue
            verdict = _arc_within(K, p, reach)
            if verdict is True:
                continue
            if verdict is None:
                out.append(Violation("undecided", f"piece {k} of move {i}: the arc's length against max_speed × "
                                     f"duration undecided at {ARC_PRECISIONS[-1]} bits", move=i, agent=mv.agent,
                                     piece=k, time=[K.to_float(times[k]), K.to_float(times[k + 1])]))
                continue
            length, excess = verdict
            out.append(_violation(K, i, mv, k, times, V, length, excess, r))
    return count


def _arc_within(K, arc, reach):
    """True when the arc's length ρ·|θ| ≤ reach, (length, excess) floats when it is certainly longer, None when
    undecided at the highest precision."""
    from ..geometry.lengths import turn_ball
    from ..numbers.arb import to_arb

    old = flint.ctx.prec
    try:
        for prec in ARC_PRECISIONS:
            flint.ctx.prec = prec
            length = to_arb(arc.radius_sq).nonnegative_part().sqrt() * abs(turn_ball(K, arc))
            diff = length - to_arb(reach)
            if diff <= 0:
                return True
            if diff > 0:
                return float(length.mid()), float(diff.mid())
        return None
    finally:
        flint.ctx.prec = old


def _violation(K, i, mv, k, times, V, length, excess, r) -> Violation:
    t0, t1 = K.to_float(times[k]), K.to_float(times[k + 1])
    depth = excess / K.to_float(r)
    return Violation("speed", f"piece {k} of move {i} covers {length:.17g} in time {t1 - t0:.17g}, faster than "
                     f"max_speed {K.to_str(V)} (needs duration ≥ length / max_speed; ahead by {excess:.2g} = "
                     f"{depth:.2g} r)", move=i, agent=mv.agent, piece=k, time=[t0, t1], depth_r=depth)
