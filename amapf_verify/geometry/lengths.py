"""Rigorous enclosures of lengths and turns (arb balls, python-flint): what Theorem 6's cost bound, the
optimality certificate and the schedule's exact durations are decided with, and the arc turns the timed certifier
rotates by.

A segment's length is √(dx² + dy²) of exact numbers; an arc's is ρ·θ with θ an angle — transcendental, so not an
exact-kernel number.  Each exact number enters as an arb ball containing it (:mod:`amapf_verify.numbers.arb`), and arb's operations keep
containment, so the sum over a plan is a ball that contains the true cost.  The turn of an arc takes its numbers at
their exact value (:func:`~amapf_verify.numbers.arb.to_arb`); the plan cost and the schedule's lengths take their
non-rational inputs from the kernel's double enclosure (:func:`~amapf_verify.numbers.arb.interval_to_arb`), the
construction the reference report's digits were made with.
"""

from __future__ import annotations

from flint import arb
from gmpy2 import mpq

from ..numbers import get_kernel
from ..numbers.arb import interval_to_arb, to_arb
from .pieces import Segment
from .predicates import cross, dot, vsub


def turn_ball(K, arc) -> arb:
    """The signed angle an :class:`~.pieces.Arc` (``start``, ``end``, ``center``, ``ccw``) turns, counter-clockwise
    positive, as a ball: in [0, 2π) counter-clockwise, (−2π, 0] clockwise.  The quadrant is decided exactly, so
    atan2 is only ever asked for an angle in [0, π] (no branch cut inside a ball)."""
    u, w = vsub(arc.start, arc.center), vsub(arc.end, arc.center)
    c, d = cross(u, w), dot(u, w)
    sc, sd = K.sign(c), K.sign(d)
    if sc == 0:  # a zero turn (or a zero radius) or exactly a half turn
        phi = arb.pi() if sd < 0 else arb(0)
    else:
        phi = arb.atan2(abs(to_arb(c)), to_arb(d))  # the unsigned angle from u to w, in (0, π)
    two_pi = 2 * arb.pi()
    if arc.ccw:  # turn in [0, 2π)
        return phi if sc >= 0 else two_pi - phi
    return -phi if sc <= 0 else phi - two_pi  # clockwise: turn in (−2π, 0]


def piece_length_ball(K, piece) -> arb:
    """A rigorous enclosure of a piece's length (:class:`~.pieces.Segment` or :class:`~.pieces.Arc`): a segment
    √(dx² + dy²), an arc ρ·|θ| with the turn's quadrant decided exactly."""
    def enclosed(x):  # the schedule's construction: the exact ball of the double enclosure
        return interval_to_arb(*K.interval(x))

    if isinstance(piece, Segment):
        dx, dy = enclosed(piece.end[0] - piece.start[0]), enclosed(piece.end[1] - piece.start[1])
        return (dx * dx + dy * dy).nonnegative_part().sqrt()
    return enclosed(piece.radius_sq).nonnegative_part().sqrt() * abs(turn_ball(K, piece))


def path_length(pieces, kernel="exact") -> arb:
    """Length of a path given as the geometry's pieces (:class:`~.pieces.Segment` / :class:`~.pieces.Arc`, numbers
    of kernel ``kernel``, e.g. ``model.plan.Path.pieces_in(K)``) as a ball containing it.  An arc whose turn the
    ball cannot sign is a zero arc when its ends coincide exactly, else covered both ways."""
    K = get_kernel(kernel)

    def enclosed(x):  # rationals exactly, other numbers from their double enclosure (midpoint form)
        return to_arb(x) if isinstance(x, (int, mpq)) else interval_to_arb(*K.interval(x), rounded_midpoint=True)

    total = arb(0)
    for pc in pieces:
        cur, to = pc.start, pc.end
        if isinstance(pc, Segment):
            dx, dy = enclosed(to[0] - cur[0]), enclosed(to[1] - cur[1])
            total += (dx * dx + dy * dy).nonnegative_part().sqrt()
            continue
        c = pc.center
        ax, ay = enclosed(cur[0] - c[0]), enclosed(cur[1] - c[1])
        bx, by = enclosed(to[0] - c[0]), enclosed(to[1] - c[1])
        rho = (ax * ax + ay * ay).nonnegative_part().sqrt()
        cross_, dot_ = ax * by - ay * bx, ax * bx + ay * by
        theta = arb.atan2(cross_ if pc.ccw else -cross_, dot_)  # turn in the arc's sense, in (−π, π]
        if theta < 0:  # certainly negative: the arc turns more than π
            theta = theta + 2 * arb.pi()
        elif not theta > 0:  # the ball holds 0: a zero arc if the ends coincide exactly, else either way
            same = K.sign(to[0] - cur[0]) == 0 and K.sign(to[1] - cur[1]) == 0
            theta = arb(0) if same else theta.union(theta + 2 * arb.pi())
        total += rho * theta
    return total


def bounds(b: arb) -> tuple:
    """(lo, hi) doubles with lo ≤ b ≤ hi (rounded outward)."""
    import math

    lo, hi = b.lower(), b.upper()
    return (math.nextafter(float(lo), -math.inf), math.nextafter(float(hi), math.inf))
