"""Instances invalid by a hair: one distance just below its bound."""

from __future__ import annotations

from dataclasses import dataclass

from gmpy2 import mpq
from hypothesis import strategies as st

from ..model import Instance
from .exact import (CLEARANCE_SQ, directions, _margins, MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ, _rotate,
                    sqrt_lower, sqrt_upper, unit_vector)
from .clearance import _edge_normal, _rotated_rectangles


@dataclass(frozen=True)
class Hair:
    """An instance that violates exactly one bound by a hair, and which one.

    ``kind``: "separation" (two centres at distance in [bound − 10⁻ᵈ, bound)) or "clearance" (a centre at distance
    in [√5·r − 10⁻ᵈ, √5·r) from an obstacle); ``points``: the offending centres as ("starts"|"goals", index)
    pairs; ``digits``: d; ``twin``: the same configuration with the offending distance moved out just *above* the
    bound (by at most 10⁻ᵈ) — a validator must accept the twin and reject the instance."""

    instance: Instance
    kind: str
    points: tuple
    digits: int
    twin: Instance


@st.composite
def invalid_by_a_hair(draw, kind=None, separation_sq=RELAXED_SEPARATION_SQ, max_digits: int = MAX_MARGIN_DIGITS,
                      min_digits: int = 1, max_agents: int = 6) -> Hair:
    """Instances that miss one bound by at most 10⁻ᵈ (d ≤ 18) — for testing validators: a validator must reject
    every one (and accept the same configuration moved out by the hair, which the tests also build).

    * separation: goal 0 at distance just *below* √(sep)·r from start 0, every other pair well separated;
    * clearance: start 0 just below √5·r from an edge (or a corner) of a rectangle.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5, deadline=None)
        ... @given(invalid_by_a_hair("clearance"))
        ... def check(hair):
        ...     from amapf_verify.model import validate
        ...     assert not validate(hair.instance).valid and validate(hair.twin).valid
        >>> check()
    """
    kind = kind or draw(st.sampled_from(["separation", "clearance"]))
    r = draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    digits, extra = draw(_margins(max_digits, min_digits))
    spacing = sqrt_upper(bound_sq, 0, 2)  # comfortably ≥ the bound
    m = draw(st.integers(1, max_agents))
    # filler agents on a far row, comfortably separated
    starts = [(100 * r + 2 * k * spacing, 100 * r) for k in range(1, m)]
    goals = [(100 * r + (2 * k + 1) * spacing, 100 * r) for k in range(1, m)]
    obstacles = []
    d = draw(directions())
    if kind == "separation":
        s0 = (mpq(0), mpq(0))

        def place(length):
            return s0, (length * d[0], length * d[1])

        s0, g0 = place(sqrt_lower(bound_sq, digits + 1, extra))
        twin_s0, twin_g0 = place(sqrt_upper(bound_sq, digits + 1, extra))
        pts = (("starts", 0), ("goals", 0))
    elif kind == "clearance":
        poly, w, h, rot = draw(_rotated_rectangles((mpq(0), mpq(0)), r))
        obstacles = [poly]
        a, b = poly[0], poly[1]
        n = _edge_normal(a, b, 2 * w)
        if draw(st.booleans()):  # beside the middle of edge 0
            base, dd = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), n
        else:  # off corner b, inside its normal cone
            base, dd = b, _rotate(unit_vector(mpq(1, 2)), n)
        dist = sqrt_lower(CLEARANCE_SQ * r * r, digits + 1, extra)
        s0 = (base[0] + dist * dd[0], base[1] + dist * dd[1])
        dist = sqrt_upper(CLEARANCE_SQ * r * r, digits + 1, extra)
        twin_s0 = (base[0] + dist * dd[0], base[1] + dist * dd[1])
        g0 = twin_g0 = (-60 * r, -60 * r)
        pts = (("starts", 0),)
    else:
        raise ValueError(f"kind must be 'separation' or 'clearance', got {kind!r}")
    inst = Instance(starts=[s0] + starts, goals=[g0] + goals, obstacles=obstacles, radius=r,
                    name=f"invalid by a hair ({kind})")
    twin = Instance(starts=[twin_s0] + starts, goals=[twin_g0] + goals, obstacles=obstacles, radius=r,
                    name=f"valid by a hair ({kind})")
    return Hair(instance=inst, kind=kind, points=pts, digits=digits, twin=twin)
