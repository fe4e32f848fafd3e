"""Point sets near the separation bound: near-bound pairs, tight point sets, hexagonal packings, swapped blocks."""

from __future__ import annotations

from gmpy2 import mpq
from hypothesis import strategies as st

from ..model import Instance
from .exact import (CLEARANCE_SQ, directions, _margins, MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ, _separated,
                    sqrt_upper, tight_lengths)


@st.composite
def near_bound_pairs(draw, separation_sq=RELAXED_SEPARATION_SQ, radius=None,
                     max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1) -> tuple:
    """Two rational points p, q with |p − q| ∈ [√(separation_sq)·r, √(separation_sq)·r + 10⁻ᵈ].

    Returns ``(p, q, radius)``; p has small rational coordinates, q = p + L·direction.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(near_bound_pairs())
        ... def check(pair):
        ...     p, q, r = pair
        ...     assert _sq(p, q) >= 12 * r * r
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    p = (mpq(draw(st.integers(-20, 20)), draw(st.integers(1, 8))),
         mpq(draw(st.integers(-20, 20)), draw(st.integers(1, 8))))
    length = draw(tight_lengths(separation_sq, r, max_digits, min_digits))
    d = draw(directions())
    return p, (p[0] + length * d[0], p[1] + length * d[1]), r


@st.composite
def tight_point_sets(draw, min_size: int = 2, max_size: int = 24, separation_sq=RELAXED_SEPARATION_SQ,
                     radius=1, max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1) -> list:
    """Points pairwise ≥ √(separation_sq)·r apart, each new one (but the fallbacks) at a tight distance from one
    drawn earlier point: a random tree of near-bound edges.  Size in [min_size, max_size]; shrinks to min_size.

    A candidate too close to another point is dropped (exact rational test); if the drawn attempts run out, the
    remaining points are put on a far line so the size is always reached.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(tight_point_sets(2, 6))
        ... def check(points):
        ...     assert all(_sq(p, q) >= 12 for i, p in enumerate(points) for q in points[:i])
        >>> check()
    """
    r = mpq(radius)
    bound_sq = mpq(separation_sq) * r * r
    n = draw(st.integers(min_size, max_size))
    points = [(mpq(0), mpq(0))]
    attempts = 0
    while len(points) < n and attempts < 4 * n:
        attempts += 1
        parent = points[draw(st.integers(0, len(points) - 1))]
        length = draw(tight_lengths(separation_sq, r, max_digits, min_digits))
        d = draw(directions())
        cand = (parent[0] + length * d[0], parent[1] + length * d[1])
        if _separated(cand, points, bound_sq):
            points.append(cand)
    if len(points) < n:  # fallback: a row far below, spaced generously (keeps min_size a guarantee)
        spacing = sqrt_upper(bound_sq, 0, 1)
        low = min(p[1] for p in points) - 2 * spacing
        x0 = min(p[0] for p in points)
        k = 0
        while len(points) < n:
            points.append((x0 + k * spacing, low))
            k += 1
    return points


def _hex_sites(rows: int, cols: int, a: mpq, c: mpq) -> list:
    """Staggered hexagonal lattice: row k at height k·c, shifted by a/2 on odd rows; spacing a along rows."""
    return [(i * a + (a / 2 if k % 2 else 0), k * c) for k in range(rows) for i in range(cols)]


def _hex_spacing(bound_sq, r, digits: int, extra: int, base: int = 10) -> tuple:
    """Row spacing a and row height c of a hexagonal lattice whose nearest-neighbour distances a and
    √(a²/4 + c²) both lie in [√(bound_sq)·r, √(bound_sq)·r + 10⁻ᵈⁱᵍⁱᵗˢ] (with the extra ulps used below).
    ``base=2``: binary digits (margin ≤ 2⁻ᵈⁱᵍⁱᵗˢ), dyadic a and c."""
    target = mpq(bound_sq) * r * r
    shift = 1 if base == 10 else 4
    a = sqrt_upper(target, digits + shift, extra, base)
    c = sqrt_upper(target - a * a / 4, digits + shift, extra, base)
    return a, c


def _walls_around(sites, r, h, length_pad) -> list:
    """Two horizontal walls (rectangles) below and above the sites, at exactly distance h from the lowest and
    highest row (a corridor whose clearance is tight)."""
    xs = [p[0] for p in sites]
    ys = [p[1] for p in sites]
    x0, x1 = min(xs) - length_pad, max(xs) + length_pad
    lo, hi = min(ys) - h, max(ys) + h
    thick = 2 * r
    return [[(x0, lo - thick), (x1, lo - thick), (x1, lo), (x0, lo)],
            [(x0, hi), (x1, hi), (x1, hi + thick), (x0, hi + thick)]]


@st.composite
def hexagonal_packings(draw, min_agents: int = 2, max_agents: int = 60, separation_sq=RELAXED_SEPARATION_SQ,
                       radius=None, max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1, walls=None,
                       base: int = 10) -> Instance:
    """A dense hexagonal packing at spacing just above √(separation_sq)·r, its sites split between starts and
    goals by a drawn permutation; optionally (``walls``: True/False/None = drawn) inside a corridor whose walls
    are at clearance in [√5·r, √5·r + 10⁻ᵈ] from the outer rows.  ``base=2``: margins 2⁻ᵈ and dyadic
    coordinates (every coordinate a double when d ≤ 44 — for float-kernel tests), no walls.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(hexagonal_packings(2, 8))
        ... def check(instance):
        ...     assert 2 <= instance.m <= 8
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    m = draw(st.integers(min_agents, max_agents))
    cols = draw(st.integers(1, max(1, min(2 * m, 24))))
    rows = -(-2 * m // cols)
    digits, extra = draw(_margins(max_digits, min_digits))
    a, c = _hex_spacing(separation_sq, r, digits, extra, base)
    sites = _hex_sites(rows, cols, a, c)[: 2 * m]
    order = draw(st.permutations(range(2 * m)))
    starts = [sites[k] for k in order[:m]]
    goals = [sites[k] for k in order[m:]]
    obstacles = []
    if base == 10 and (walls if walls is not None else draw(st.booleans())):
        h = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
        obstacles = _walls_around(sites, r, h, 3 * a)
    return Instance(starts=starts, goals=goals, obstacles=obstacles, radius=r, name="hexagonal packing")


@st.composite
def swapped_blocks(draw, max_rows: int = 6, max_cols: int = 6, separation_sq=RELAXED_SEPARATION_SQ, radius=None,
                   max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1, walls=None) -> Instance:
    """Two adjacent blocks of a tight hexagonal packing that swap: in the upper rows the agents of the left block
    go to the right block, in the lower rows the right block goes left — two dense streams that must pass each
    other.  rows × 2·cols sites, m = rows·cols agents; shrinks to one row of one column (a 1-agent shift).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(swapped_blocks(2, 2))
        ... def check(instance):
        ...     assert instance.m <= 4
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    rows = draw(st.integers(1, max_rows))
    cols = draw(st.integers(1, max_cols))
    digits, extra = draw(_margins(max_digits, min_digits))
    a, c = _hex_spacing(separation_sq, r, digits, extra)
    sites = _hex_sites(rows, 2 * cols, a, c)
    starts, goals = [], []
    upper = rows // 2
    for k in range(rows):
        left = sites[k * 2 * cols: k * 2 * cols + cols]
        right = sites[k * 2 * cols + cols: (k + 1) * 2 * cols]
        if k >= upper:
            starts += left
            goals += right
        else:
            starts += right
            goals += left
    obstacles = []
    if walls if walls is not None else draw(st.booleans()):
        h = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
        obstacles = _walls_around(sites, r, h, 3 * a)
    return Instance(starts=starts, goals=goals, obstacles=obstacles, radius=r, name="swapped blocks")
