"""Rigorous enclosures of path lengths (arb balls, python-flint): what Theorem 6's cost bound is decided with.

A segment's length is √(dx² + dy²) of exact numbers; an arc's is ρ·θ with θ an angle — transcendental, so not an
exact-kernel number.  Each exact number enters as an arb ball containing it (from the kernel's rigorous double
enclosure), and arb's operations keep containment, so the sum over a plan is a ball that contains the true cost.
"""

from __future__ import annotations

from flint import arb

from ..numbers import get_kernel


def ball(K, x) -> arb:
    """An arb ball containing the kernel number x (rational: exact; otherwise its rigorous double enclosure)."""
    from gmpy2 import mpq

    if isinstance(x, (int, mpq)):
        q = mpq(x)
        return arb(int(q.numerator)) / int(q.denominator)
    lo, hi = K.interval(x)
    mid = (lo + hi) / 2
    rad = (hi - lo) / 2 + abs(mid) * 2.0 ** -52 + 2.0 ** -1074  # the midpoint's own rounding, outward
    return arb(mid, rad)


def path_length(start, pieces, kernel="exact") -> arb:
    """Length of a path (``model.plan`` Line / Arc pieces with exact numbers) as a ball containing it.  An arc
    whose turn the ball cannot sign is a zero arc when its ends coincide exactly, else covered both ways."""
    from ..model.plan import Arc

    K = get_kernel(kernel)
    total = arb(0)
    cur = (K.num(start[0]), K.num(start[1]))
    for pc in pieces:
        to = (K.num(pc.to[0]), K.num(pc.to[1]))
        if isinstance(pc, Arc):
            c = (K.num(pc.center[0]), K.num(pc.center[1]))
            ax, ay = ball(K, cur[0] - c[0]), ball(K, cur[1] - c[1])
            bx, by = ball(K, to[0] - c[0]), ball(K, to[1] - c[1])
            rho = (ax * ax + ay * ay).nonnegative_part().sqrt()
            cross, dot = ax * by - ay * bx, ax * bx + ay * by
            theta = arb.atan2(cross if pc.ccw else -cross, dot)  # turn in the arc's sense, in (−π, π]
            if theta < 0:  # certainly negative: the arc turns more than π
                theta = theta + 2 * arb.pi()
            elif not theta > 0:  # the ball holds 0: a zero arc if the ends coincide exactly, else either way
                same = K.sign(to[0] - cur[0]) == 0 and K.sign(to[1] - cur[1]) == 0
                theta = arb(0) if same else theta.union(theta + 2 * arb.pi())
            total += rho * theta
        else:
            dx, dy = ball(K, to[0] - cur[0]), ball(K, to[1] - cur[1])
            total += (dx * dx + dy * dy).nonnegative_part().sqrt()
        cur = to
    return total


def path_length_ball(path: dict) -> arb:
    """:func:`path_length` of a path JSON object (plan or trace), read exactly by ``model.read_path``."""
    from ..model.plan import read_path

    start, pieces = read_path(path, "path")
    return path_length(start, pieces)


def bounds(b: arb) -> tuple:
    """(lo, hi) doubles with lo ≤ b ≤ hi (rounded outward)."""
    import math

    lo, hi = b.lower(), b.upper()
    return (math.nextafter(float(lo), -math.inf), math.nextafter(float(hi), math.inf))
