"""Exact scaling by powers of two: how the planner is made scale-invariant.

The planner's float accelerators (shapely, numpy) work in doubles, whose exponent range ends near 10^±308 and whose
squares end near 10^±154; an instance at radius 10⁻²⁰⁰ or 10²⁰⁰ would feed them underflows and infinities.  The
problem is invariant under scaling, so :func:`unit_scale` finds 2^k bringing the radius into [1, 2): the instance
scaled by 2^k is planned and the plan scaled back by 2^−k — both exactly (a power of two times a rational is exact,
and the exact kernel's numbers scale exactly).  What stays out of reach is the *spread*: coordinates more than
:data:`MAX_SPREAD` radii from the origin cannot be told apart at the radius's scale in doubles; such instances
are refused with a message naming the range.
"""

from __future__ import annotations

import dataclasses

import gmpy2
from gmpy2 import mpq

from ..errors import MalformedInput

#: radii in [2^-RADIUS_EXPONENT_RANGE, 2^RADIUS_EXPONENT_RANGE] are planned as given (no rescaling, trace as is)
RADIUS_EXPONENT_RANGE = 20
#: largest |coordinate| / radius the planner's doubles can resolve at the radius's scale
MAX_SPREAD_EXPONENT = 40
MAX_SPREAD = mpq(2) ** MAX_SPREAD_EXPONENT


def _exponent(q) -> int:
    """floor(log2 |q|) of a non-zero rational, exactly."""
    q = abs(mpq(q))
    e = int(gmpy2.mpz(q.numerator).bit_length()) - int(gmpy2.mpz(q.denominator).bit_length())
    while mpq(2) ** e > q:  # bit lengths bound the exponent to ±1; settle it exactly
        e -= 1
    while mpq(2) ** (e + 1) <= q:
        e += 1
    return e


def _coordinates(instance):
    for p in list(instance.starts) + list(instance.goals):
        yield from p
    for poly in instance.obstacles:
        for v in poly:
            yield from v
    if instance.bounds is not None:
        for p in instance.bounds:
            yield from p


def unit_scale(instance, where: str = "instance") -> int:
    """k such that the instance scaled by 2^k is in the planner's range (0 when it already is).  Raises
    MalformedInput when the coordinates spread beyond ±2^MAX_SPREAD_EXPONENT radii."""
    r = mpq(instance.radius)
    bound = MAX_SPREAD * r
    for c in _coordinates(instance):
        if abs(mpq(c)) > bound:
            raise MalformedInput(
                f"a coordinate of magnitude about 2^{_exponent(c)} is beyond the planner's representable range: "
                f"coordinates must lie within ±2^{MAX_SPREAD_EXPONENT} (≈1.1·10^12) radii of the origin (here the "
                f"radius is about 2^{_exponent(r)}); the certifier (check) and validate have no such limit",
                where)
    e = _exponent(r)
    return 0 if abs(e) <= RADIUS_EXPONENT_RANGE else -e


def scale_instance(instance, k: int):
    """The instance with every coordinate and the radius multiplied by 2^k (exactly)."""
    f = mpq(2) ** k

    def pts(ps):
        return [(x * f, y * f) for x, y in ps]

    bounds = None if instance.bounds is None else tuple(pts(instance.bounds))
    extra = {}
    if getattr(instance, "shapes", None) is not None:  # polygons with holes, as given
        from .instance import Shape

        extra["shapes"] = tuple(Shape(pts(s.shell), [pts(h) for h in s.holes]) for s in instance.shapes)
    return dataclasses.replace(instance, starts=pts(instance.starts), goals=pts(instance.goals),
                               obstacles=[pts(p) for p in instance.obstacles], radius=instance.radius * f,
                               bounds=bounds, **extra)


def scale_plan(plan, k: int):
    """The plan with every point multiplied by 2^k (exactly in the exact kernel; doubles by a power of two are
    exact too unless they underflow, and a float plan is certified exactly anyway).  Times are unchanged, so a timed
plan's speed bound scales too."""
    from .plan import Arc, Move, Path, Plan

    f = mpq(2) ** k
    if plan.kernel == "float":
        f = float(f)

    def pt(p):
        return (p[0] * f, p[1] * f)

    moves = []
    for mv in plan.moves:
        pieces = [Arc(pt(pc.center), pt(pc.to), pc.ccw) if isinstance(pc, Arc) else type(pc)(pt(pc.to))
                  for pc in mv.path.pieces]
        moves.append(Move(mv.agent, mv.goal, Path(pt(mv.path.start), pieces), mv.times, dict(mv.info)))
    return Plan(moves=moves, radius=plan.radius * f, kind=plan.kind, algorithm=plan.algorithm, kernel=plan.kernel,
                agents=plan.agents, at_goal=plan.at_goal,
                max_speed=plan.max_speed * f if plan.kind == "timed" else plan.max_speed)
