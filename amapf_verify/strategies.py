"""Hypothesis strategies for AMAPF-LA instances whose constraints are nearly tight — a public API.

Use them in your own tests to throw adversarial inputs at a planner or a validator::

    from hypothesis import given
    from amapf_verify import strategies as amapf_st

    @given(amapf_st.instances(max_agents=8))
    def test_my_planner(instance):
        ...

Every strategy draws **exact rational** coordinates (``gmpy2.mpq``) and returns
:class:`amapf_verify.model.Instance` objects (or points).  The constraints of the paper (section 4, Theorem 6) are

* *separation*: every two start/goal centres at distance ≥ 2√3·r (relaxed algorithm; 4·r for the original one);
* *clearance*: every start/goal centre at distance ≥ √5·r from every obstacle.

The strategies put many of these distances *just above* the bound — in [bound, bound + ε] with ε down to 10⁻¹⁸ —
and the ``invalid_by_a_hair`` strategies put one *just below*.  Bounds are given by their squares in units of r²
(``separation_sq=12`` means 2√3·r, ``16`` means 4·r, ``CLEARANCE_SQ = 5`` means √5·r), so every construction is
exact: a length L with L ≥ √X is a rational whose square is compared with the rational X, and directions are
rational unit vectors ((1−u²)/(1+u²), 2u/(1+u²)), so |L·direction|² = L² exactly.

Shrinking goes towards few agents, no obstacles, the direction (1, 0), radius 1 and short decimals (a margin of
10⁻¹ rather than 10⁻¹⁸), so a failing example shrinks to something a person can read.

Families (all documented below): :func:`near_bound_pairs`, :func:`tight_point_sets`, :func:`hexagonal_packings`,
:func:`swapped_blocks`, :func:`clearance_instances`, :func:`corner_wrap_instances`, :func:`fig5_instances`
(configurations aimed at steps 6(a) / 6(b)), :func:`grazing_instances` (the standalone test of eq. 6 on a knife's
edge), :func:`invalid_by_a_hair`, obstacles of any shape — :func:`convex_polygons`, :func:`rectilinear_polygons`
(L, U, comb), :func:`touching_obstacles` (grid cells, flush, overlapping), :func:`obstacle_groups` and the scenes
built from them, :func:`scene_instances` — and :func:`instances` (any of the valid families; also what
``st.from_type(Instance)`` draws).  Every public strategy's docstring ends with a runnable example.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache


def _register_instance_strategy() -> None:
    """``st.from_type(Instance)`` draws a valid near-bound instance of any family, obstacles of every shape
    included (:func:`instances` with up to 6 agents).  Called at the end of this module and through the
    ``hypothesis`` entry point (:mod:`amapf_verify.hypothesis_plugin`) whenever hypothesis starts.  Defined before
    hypothesis is imported: importing it runs the entry points, which may name this function."""
    from .hypothesis_plugin import register

    register()


import gmpy2
from gmpy2 import mpq, mpz
from hypothesis import strategies as st

from .geometry.distances import sq_dist_point_segment
from .geometry.polygons import sq_dist_point_polygon
from .model import Instance
from .numbers import get_kernel

_EXACT = get_kernel("exact")

#: (2√3)²: the relaxed algorithm's separation bound squared, in units of r² (paper, Theorem 6, condition 1)
RELAXED_SEPARATION_SQ = mpq(12)
#: 4²: the original algorithm's separation bound squared (paper, eq. 4)
ORIGINAL_SEPARATION_SQ = mpq(16)
#: (√5)²: the clearance bound squared (paper, eq. 5 and Theorem 6, condition 2)
CLEARANCE_SQ = mpq(5)
#: the tightest margin the strategies draw: 10⁻¹⁸ (in units of r)
MAX_MARGIN_DIGITS = 18

__all__ = [
    "CLEARANCE_SQ", "MAX_MARGIN_DIGITS", "ORIGINAL_SEPARATION_SQ", "RELAXED_SEPARATION_SQ", "Hair",
    "as_doubles", "clearance_instances", "convex_polygons", "corner_wrap_instances", "directions", "fig5_instances",
    "float_representable", "grazing_instances",
    "hexagonal_packings",
    "instances", "invalid_by_a_hair", "near_bound_pairs", "obstacle_groups", "radii", "rectilinear_polygons",
    "scene_instances", "sqrt_lower", "sqrt_upper", "swapped_blocks",
    "tight_lengths", "tight_point_sets", "touching_obstacles", "unit_vector",
]


# ----- exact helpers (rational arithmetic only) -------------------------------------------------------------------
def _ceil_isqrt(n: mpq) -> mpz:
    """The least integer s with s² ≥ n (n ≥ 0 rational)."""
    s = gmpy2.isqrt(gmpy2.f_div(n.numerator, n.denominator))
    while s * s < n:
        s += 1
    return s


def _floor_isqrt_strict(n: mpq) -> mpz:
    """The greatest integer s with s² < n (n > 0 rational)."""
    s = gmpy2.isqrt(gmpy2.f_div(n.numerator, n.denominator))
    while s * s >= n:
        s -= 1
    return s


def sqrt_upper(x, digits: int, extra: int = 0, base: int = 10) -> mpq:
    """A decimal L with ``digits`` decimals, L ≥ √x and L − √x ≤ (extra + 1)·10⁻ᵈⁱᵍⁱᵗˢ (exact).

    L is the ``extra``-th decimal of that grid above the least one ≥ √x; its square is compared with x exactly.
    ``base=2`` gives binary digits instead (a dyadic L, exactly a double when it has ≤ 53 significant bits).

    Example::

        >>> L = sqrt_upper(12, 3)
        >>> L, L * L >= 12, L - mpq(1, 1000) < 0 or (L - mpq(1, 1000)) ** 2 < 12
        (mpq(693,200), True, True)
    """
    scale = mpz(base) ** digits
    return mpq(_ceil_isqrt(mpq(x) * scale * scale) + extra, scale)


def sqrt_lower(x, digits: int, extra: int = 0) -> mpq:
    """A decimal L with ``digits`` decimals, L < √x strictly and √x − L ≤ (extra + 1)·10⁻ᵈⁱᵍⁱᵗˢ (exact).

    Example::

        >>> L = sqrt_lower(5, 4)
        >>> L, L * L < 5
        (mpq(559,250), True)
    """
    scale = mpz(10) ** digits
    return mpq(_floor_isqrt_strict(mpq(x) * scale * scale) - extra, scale)


def unit_vector(u, quadrant: int = 0) -> tuple:
    """The rational unit vector ((1−u²)/(1+u²), 2u/(1+u²)) (angle 2·atan u) turned by ``quadrant``·90°.

    With u ∈ [0, 1] and a quadrant every rational direction of the circle is reachable; x² + y² = 1 exactly.

    Example::

        >>> unit_vector(mpq(1, 2)), unit_vector(mpq(1, 2), quadrant=1)
        ((mpq(3,5), mpq(4,5)), (mpq(-4,5), mpq(3,5)))
    """
    u = mpq(u)
    d = 1 + u * u
    x, y = (1 - u * u) / d, 2 * u / d
    for _ in range(quadrant % 4):
        x, y = -y, x
    return (x, y)


def _rotate(v, w) -> tuple:
    """v turned by the angle of the unit vector w (complex product; rational in, rational out)."""
    return (v[0] * w[0] - v[1] * w[1], v[0] * w[1] + v[1] * w[0])


def _sq(p, q) -> mpq:
    dx, dy = p[0] - q[0], p[1] - q[1]
    return dx * dx + dy * dy


def _sq_clearance(p, poly) -> mpq:
    """Squared distance from p to the closed polygon (0 inside; any simple polygon), exactly: the geometry's exact
    kernel on rationals (rational in, rational out)."""
    return sq_dist_point_polygon(_EXACT, p, poly)


def _separated(p, points, bound_sq) -> bool:
    return all(_sq(p, q) >= bound_sq for q in points)


# ----- small building blocks --------------------------------------------------------------------------------------
@lru_cache(maxsize=None)  # strategies are immutable; building them inside draws is costly
def radii() -> st.SearchStrategy:
    """Disc radii r: shrinks to 1; also 1/2, 2, 3/4 and 7/3 so that nothing silently assumes r = 1.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(radii())
        ... def check(r):
        ...     assert r > 0
        >>> check()
    """
    return st.sampled_from([mpq(1), mpq(1, 2), mpq(2), mpq(3, 4), mpq(7, 3)])


@lru_cache(maxsize=None)  # strategies are immutable; building them inside draws is costly
def directions() -> st.SearchStrategy:
    """Rational unit vectors (see :func:`unit_vector`); shrinks to (1, 0).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(directions())
        ... def check(d):
        ...     assert d[0] ** 2 + d[1] ** 2 == 1  # exactly
        >>> check()
    """
    return st.builds(lambda p, q, quadrant: unit_vector(mpq(p, q) if p <= q else mpq(q, p), quadrant),
                     st.integers(0, 64), st.integers(1, 64), st.integers(0, 3))


@lru_cache(maxsize=None)  # strategies are immutable; building them inside draws is costly
def _margins(max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1) -> st.SearchStrategy:
    """(digits, extra): a margin of at most (extra + 1)·10⁻⁽ᵈⁱᵍⁱᵗˢ⁺¹⁾ ≤ 10⁻ᵈⁱᵍⁱᵗˢ; shrinks to the coarsest."""
    return st.tuples(st.integers(min_digits, max_digits), st.integers(0, 9))


@lru_cache(maxsize=None)  # strategies are immutable; building them inside draws is costly
def tight_lengths(bound_sq=RELAXED_SEPARATION_SQ, radius=1, max_digits: int = MAX_MARGIN_DIGITS,
                  min_digits: int = 1) -> st.SearchStrategy:
    """Rational lengths L with √(bound_sq)·r ≤ L ≤ √(bound_sq)·r + 10⁻ᵈ for a drawn d ∈ [min_digits, max_digits].

    E.g. ``tight_lengths(12)`` gives lengths just above 2√3·r, ``tight_lengths(5)`` just above √5·r.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(tight_lengths(12, max_digits=18))
        ... def check(length):
        ...     assert 12 <= length ** 2 and length - sqrt_upper(12, 1) <= 1
        >>> check()
    """
    target = mpq(bound_sq) * mpq(radius) ** 2
    return _margins(max_digits, min_digits).map(lambda m: sqrt_upper(target, m[0] + 1, m[1]))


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


# ----- point sets -------------------------------------------------------------------------------------------------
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


# ----- obstacles and clearance ------------------------------------------------------------------------------------
def _rectangle(center, w, h, rot) -> list:
    """A rectangle of half-sizes w, h turned by the rational unit vector ``rot`` (counter-clockwise vertices)."""
    corners = [(-w, -h), (w, -h), (w, h), (-w, h)]
    return [(center[0] + q[0], center[1] + q[1]) for q in (_rotate(v, rot) for v in corners)]


def _edge_normal(a, b, length):
    """Outward unit normal of the edge a→b of a counter-clockwise polygon, given its exact length (rational,
    since the rectangle's edges are rational multiples of rational unit vectors)."""
    return ((b[1] - a[1]) / length, -(b[0] - a[0]) / length)


@st.composite
def _rotated_rectangles(draw, center, r) -> tuple:
    """(vertices, half_w, half_h, rotation): a rectangle of rational size in [r/2, 6r] turned by a rational
    unit vector (axis-aligned when shrunk)."""
    w = mpq(draw(st.integers(1, 12)), 2) * r
    h = mpq(draw(st.integers(1, 12)), 2) * r
    rot = draw(st.one_of(st.just((mpq(1), mpq(0))), directions()))
    return _rectangle(center, w, h, rot), w, h, rot


@st.composite
def _clearance_points(draw, poly, w, h, rot, r, max_digits: int, min_digits: int = 1) -> list:
    """Candidate centres at clearance in [√5·r, √5·r + 10⁻ᵈ] from the rectangle ``poly``: beside its edges (foot of
    the perpendicular inside the edge) and off its corners (direction inside the corner's normal cone, so the
    corner is the nearest point)."""
    pts = []
    edge_len = [2 * w, 2 * h, 2 * w, 2 * h]
    for k in range(4):
        a, b = poly[k], poly[(k + 1) % 4]
        kind = draw(st.sampled_from(["none", "edge", "corner", "both"]))
        if kind in ("edge", "both"):
            t = mpq(draw(st.integers(1, 7)), 8)
            n = _edge_normal(a, b, edge_len[k])
            foot = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
            pts.append((foot[0] + dist * n[0], foot[1] + dist * n[1]))
        if kind in ("corner", "both"):
            # corner b lies between edge k (normal n_k) and edge k+1: its normal cone spans n_k .. n_k turned 90°
            n = _edge_normal(a, b, edge_len[k])
            p, q = draw(st.integers(0, 16)), draw(st.integers(1, 16))
            d = _rotate(unit_vector(mpq(min(p, q), max(p, q))), n)  # angle in [0°, 90°] from n_k
            dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
            pts.append((b[0] + dist * d[0], b[1] + dist * d[1]))
    return pts


def _instance_from_candidates(draw, cands, obstacles, r, bound_sq, clear_sq, max_agents, pad_at, name,
                              near_sq=None) -> Instance:
    """Keep the candidate points that stay separated and clear (greedily, in order), pad with a row of points far
    from the obstacles to an even count of at least 4, and draw which are starts and which goals.  ``near_sq``:
    reject the draw (hypothesis ``reject``) unless some kept point has squared clearance below it — for families
    that are about points beside the obstacles."""
    from hypothesis import reject

    accepted = []
    for p in cands:
        if _separated(p, accepted, bound_sq) and all(_sq_clearance(p, o) >= clear_sq for o in obstacles):
            accepted.append(p)
    if near_sq is not None and not any(_sq_clearance(p, o) < near_sq for p in accepted for o in obstacles):
        reject()  # e.g. two rectangles so close that the points off the corners are too near the other one
    accepted = accepted[: 2 * max_agents]
    spacing = sqrt_upper(bound_sq, 0, 1)
    x, y = pad_at
    while len(accepted) < 4 or len(accepted) % 2:
        accepted.append((x, y))
        x -= spacing
    order = draw(st.permutations(range(len(accepted))))
    m = len(accepted) // 2
    return Instance(starts=[accepted[i] for i in order[:m]], goals=[accepted[i] for i in order[m:]],
                    obstacles=obstacles, radius=r, name=name)


@st.composite
def clearance_instances(draw, max_obstacles: int = 3, max_agents: int = 12, separation_sq=RELAXED_SEPARATION_SQ,
                        radius=None, max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1) -> Instance:
    """Rectangular obstacles (rational sizes, rational rotations) with starts and goals at clearance in
    [√5·r, √5·r + 10⁻ᵈ] from their edges and corners, pairwise separated (candidates too close to an accepted
    point are dropped, exactly).  Obstacles sit in cells 24·r apart, so a point's clearance is set by its own
    obstacle; at least 2 agents (extra points on a far row if the tight ones are too few).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(clearance_instances(2, 4))
        ... def check(instance):
        ...     assert instance.obstacles and instance.m >= 2
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    clear_sq = CLEARANCE_SQ * r * r
    k = draw(st.integers(1, max_obstacles))
    obstacles, cands = [], []
    for j in range(k):
        center = (24 * r * j, mpq(0))
        poly, w, h, rot = draw(_rotated_rectangles(center, r))
        obstacles.append(poly)
        cands += draw(_clearance_points(poly, w, h, rot, r, max_digits, min_digits))
    return _instance_from_candidates(draw, cands, obstacles, r, bound_sq, clear_sq, max_agents,
                                     pad_at=(-10 * r, -20 * r), name="tight clearance")


@st.composite
def corner_wrap_instances(draw, max_agents: int = 6, separation_sq=RELAXED_SEPARATION_SQ, radius=None,
                          max_digits: int = MAX_MARGIN_DIGITS, min_digits: int = 1) -> Instance:
    """Goals next to obstacle corners, where shortest paths wrap round the corner close to them — where the
    paper's Theorem 5 (a standalone goal exists) is most likely to fail.

    One or two rectangles; for each of their corners a point off the corner at clearance just above √5·r (a path
    wrapping that corner passes at about (√5 − 1)·r < 2r from it, so it blocks the standalone test), and points
    beside the two edges meeting there, a drawn distance along them, so that paths between them wrap the corner.
    Roles (start/goal) are drawn; pairwise separation and clearance hold exactly.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(corner_wrap_instances(4))
        ... def check(instance):
        ...     assert instance.obstacles
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    clear_sq = CLEARANCE_SQ * r * r
    nobs = draw(st.integers(1, 2))
    obstacles, cands = [], []
    for j in range(nobs):
        center = (mpq(draw(st.integers(0, 6))) * r + 14 * r * j, mpq(draw(st.integers(-3, 3))) * r)
        poly, w, h, rot = draw(_rotated_rectangles(center, r))
        obstacles.append(poly)
        edge_len = [2 * w, 2 * h, 2 * w, 2 * h]
        for k in range(4):
            if (j, k) != (0, 0) and not draw(st.booleans()):  # the first corner always gets its goal
                continue
            a, b, c = poly[k], poly[(k + 1) % 4], poly[(k + 2) % 4]
            n1 = _edge_normal(a, b, edge_len[k])
            n2 = _edge_normal(b, c, edge_len[(k + 1) % 4])
            # the goal off the corner: direction near the bisector of the normal cone (u = 5/12 → ~45°)
            u = draw(st.sampled_from([mpq(5, 12), mpq(1, 3), mpq(1, 2), mpq(2, 5)]))
            d = _rotate(unit_vector(u), n1)
            dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
            cands.append((b[0] + dist * d[0], b[1] + dist * d[1]))
            # a point beside each edge meeting at b, at a drawn distance back from the corner
            for e_from, n, length in ((a, n1, edge_len[k]), (c, n2, edge_len[(k + 1) % 4])):
                back = mpq(draw(st.integers(1, 8)), 2) * r
                dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
                ex, ey = (e_from[0] - b[0]) / length, (e_from[1] - b[1]) / length  # unit vector from b along edge
                back = min(back, length)
                cands.append((b[0] + back * ex + dist * n[0], b[1] + back * ey + dist * n[1]))
                # and one further out, beyond the corner along the edge's line (paths from there wrap round b)
                out = mpq(draw(st.integers(4, 16)), 2) * r
                cands.append((b[0] - out * ex + dist * n[0], b[1] - out * ey + dist * n[1]))
    return _instance_from_candidates(draw, cands, obstacles, r, bound_sq, clear_sq, max_agents,
                                     pad_at=(-20 * r, -30 * r), name="corner wrap", near_sq=9 * r * r)


# ----- any polygon: convex, non-convex, touching ------------------------------------------------------------------
def _place(local, rot, at) -> list:
    """Vertices in local coordinates turned by the rational unit vector ``rot`` and moved to ``at``."""
    return [(at[0] + q[0], at[1] + q[1]) for q in (_rotate(v, rot) for v in local)]


@st.composite
def convex_polygons(draw, center=(0, 0), radius=None, min_vertices: int = 3, max_vertices: int = 12) -> list:
    """A convex polygon (counter-clockwise vertex list, exact rationals) inscribed in the circle of rational
    radius R ∈ [r, 6r] round ``center``: its vertices are c + R·u for distinct rational unit vectors u in angular
    order, so it is convex for every draw, and the direction u is in the normal cone at c + R·u (the polygon
    lies in the disc) — which makes exact tight clearances off its corners easy (:func:`scene_instances`).
    Shrinks towards a triangle of radius r.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(convex_polygons(max_vertices=6))
        ... def check(poly):
        ...     assert 3 <= len(poly) <= 6
        >>> check()
    """
    r = mpq(radius) if radius is not None else mpq(1)
    R = mpq(draw(st.integers(2, 12)), 2) * r
    # rational unit vectors, one per quadrant-sector: angle 2·atan(u) with u = p/q in [0, 1), turned by quadrants
    keys = draw(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 15)), min_size=min_vertices,
                         max_size=max_vertices, unique=True))
    dirs = sorted(keys)  # (quadrant, u-index): increasing angle
    cx, cy = mpq(center[0]), mpq(center[1])
    poly = []
    for quadrant, k in dirs:
        u = unit_vector(mpq(k, 16), quadrant)
        poly.append((cx + R * u[0], cy + R * u[1]))
    # distinct points of a circle in angular order: a convex polygon even when they span less than a half turn
    return poly


def _l_shape(a, b, t):
    return [(0, 0), (a, 0), (a, t), (t, t), (t, b), (0, b)]


def _u_shape(a, b, t):
    return [(0, 0), (a, 0), (a, b), (a - t, b), (a - t, t), (t, t), (t, b), (0, b)]


def _comb(teeth, t, gap, h):
    """A comb with ``teeth`` teeth of width t, gaps ``gap``, height h and back t (counter-clockwise)."""
    width = teeth * t + (teeth - 1) * gap
    pts = [(0, 0), (width, 0), (width, h)]
    for i in range(teeth - 1, 0, -1):
        x = i * (t + gap)
        pts += [(x, h), (x, t), (x - gap, t), (x - gap, h)]
    return pts + [(0, h)]


@st.composite
def rectilinear_polygons(draw, kind=None, center=(0, 0), radius=None) -> list:
    """A non-convex polygon — an L, a U (with a notch an agent fits in) or a comb of 2–4 teeth — with rational
    sizes in units of r, turned by a rational unit vector (so edge lengths stay rational and edge normals exact)
    and moved to ``center``.  Counter-clockwise.  ``kind``: "L", "U", "comb" or None (drawn; shrinks to "L").

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(rectilinear_polygons(kind="U"))
        ... def check(poly):
        ...     assert len(poly) == 8
        >>> check()
    """
    r = mpq(radius) if radius is not None else mpq(1)
    kind = kind or draw(st.sampled_from(["L", "U", "comb"]))
    half = lambda lo, hi: mpq(draw(st.integers(2 * lo, 2 * hi)), 2) * r  # noqa: E731
    if kind == "L":
        t = half(1, 3)
        local = _l_shape(t + half(1, 8), t + half(1, 8), t)
    elif kind == "U":
        t = half(1, 2)
        local = _u_shape(2 * t + half(5, 9), t + half(2, 8), t)  # the notch is ≥ 5r wide: an agent fits
    elif kind == "comb":
        t = half(1, 2)
        local = _comb(draw(st.integers(2, 4)), t, half(5, 8), t + half(2, 7))
    else:
        raise ValueError(f"kind must be 'L', 'U' or 'comb', got {kind!r}")
    rot = draw(st.one_of(st.just((mpq(1), mpq(0))), directions()))
    local = [(mpq(x), mpq(y)) for x, y in local]
    return _place(local, rot, (mpq(center[0]), mpq(center[1])))


@st.composite
def touching_obstacles(draw, center=(0, 0), radius=None) -> list:
    """A group of obstacles that touch or overlap — the free space is the complement of their union:

    * ``"cells"``: 2–6 squares of side s on grid cells reached by a random walk (shared edges, shared corners,
      a grid map's blocked cells);
    * ``"stacked"``: a rectangle with a second one flush on its top edge, shifted (a partly shared edge);
    * ``"overlap"``: a rectangle and a convex polygon overlapping it.

    Turned by a rational unit vector, moved to ``center``; each polygon counter-clockwise.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(touching_obstacles())
        ... def check(polys):
        ...     assert len(polys) >= 2
        >>> check()
    """
    r = mpq(radius) if radius is not None else mpq(1)
    kind = draw(st.sampled_from(["cells", "stacked", "overlap"]))
    rot = draw(st.one_of(st.just((mpq(1), mpq(0))), directions()))
    at = (mpq(center[0]), mpq(center[1]))

    def rect(x0, y0, x1, y1):
        return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]

    if kind == "cells":
        s = mpq(draw(st.integers(2, 6)), 2) * r
        cells = [(0, 0)]
        steps = {"R": (1, 0), "L": (-1, 0), "U": (0, 1), "D": (0, -1), "UR": (1, 1), "DR": (1, -1)}
        for step in draw(st.lists(st.sampled_from(sorted(steps)), min_size=1, max_size=5)):
            dx, dy = steps[step]
            nxt = (cells[-1][0] + dx, cells[-1][1] + dy)
            if nxt not in cells:
                cells.append(nxt)
        if len(cells) < 2:
            cells.append((cells[0][0] + 1, cells[0][1]))
        local = [rect(i * s, j * s, (i + 1) * s, (j + 1) * s) for i, j in cells]
    elif kind == "stacked":
        w, h = mpq(draw(st.integers(2, 12)), 2) * r, mpq(draw(st.integers(1, 6)), 2) * r
        w2, h2 = mpq(draw(st.integers(2, 12)), 2) * r, mpq(draw(st.integers(1, 6)), 2) * r
        shift = mpq(draw(st.integers(-4, 8)), 2) * r
        local = [rect(0, 0, w, h), rect(shift, h, shift + w2, h + h2)]
    else:
        w, h = mpq(draw(st.integers(4, 12)), 2) * r, mpq(draw(st.integers(2, 6)), 2) * r
        poly = draw(convex_polygons((w, h), r, 3, 8))
        local = [rect(0, 0, w, h), poly]
    return [_place(p, rot, at) for p in local]


def _tight_candidates(draw, poly, r, max_digits, min_digits, convex_center=None) -> list:
    """Candidate centres at clearance in [√5·r, √5·r + 10⁻ᵈ] from the polygon (counter-clockwise) if nothing
    else is nearer: beside edges of rational length (along the outward normal, exact), off convex corners whose
    edges have rational lengths (inside the corner's normal cone), and — for a polygon inscribed in a circle
    round ``convex_center`` — radially off its vertices.  The exact clearance filter keeps the true ones."""
    cands = []
    n = len(poly)
    lengths = []
    for k in range(n):
        a, b = poly[k], poly[(k + 1) % n]
        sq = _sq(a, b)
        root = gmpy2.isqrt(sq.numerator), gmpy2.isqrt(sq.denominator)
        lengths.append(mpq(root[0], root[1]) if root[0] ** 2 == sq.numerator and root[1] ** 2 == sq.denominator
                       else None)
    for k in range(n):
        a, b, c = poly[k], poly[(k + 1) % n], poly[(k + 2) % n]
        if lengths[k] is not None and draw(st.booleans()):
            t = mpq(draw(st.integers(1, 7)), 8)
            nrm = _edge_normal(a, b, lengths[k])
            foot = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
            dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
            cands.append((foot[0] + dist * nrm[0], foot[1] + dist * nrm[1]))
        convex = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) > 0
        if not convex or not draw(st.booleans()):
            continue
        if convex_center is not None:
            # radially: b = centre + R·u with u a rational unit vector, so u = (b − centre)/R with R rational
            d = (b[0] - convex_center[0], b[1] - convex_center[1])
            rr = _sq(b, convex_center)
            root = gmpy2.isqrt(rr.numerator), gmpy2.isqrt(rr.denominator)
            if root[0] ** 2 != rr.numerator or root[1] ** 2 != rr.denominator:
                continue
            R = mpq(root[0], root[1])
            u = (d[0] / R, d[1] / R)
        elif lengths[k] is not None and (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) == 0:
            # a right-angled convex corner: the normal cone spans the normal of edge k turned by 0°..90°
            p, q = draw(st.integers(0, 16)), draw(st.integers(1, 16))
            u = _rotate(unit_vector(mpq(min(p, q), max(p, q))), _edge_normal(a, b, lengths[k]))
        else:
            continue
        dist = draw(tight_lengths(CLEARANCE_SQ, r, max_digits, min_digits))
        cands.append((b[0] + dist * u[0], b[1] + dist * u[1]))
    return cands


@st.composite
def obstacle_groups(draw, center=(0, 0), radius=None) -> tuple:
    """``(polygons, candidate_points)``: one obstacle group of a drawn family — a rotated rectangle, a convex
    polygon of 3–12 vertices, an L / U / comb, or touching / overlapping polygons — and centres at tight clearance
    round it (not yet filtered against each other).  Shrinks to a rectangle.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(obstacle_groups())
        ... def check(group):
        ...     polys, points = group
        ...     assert polys and all(len(p) >= 3 for p in polys)
        >>> check()
    """
    r = mpq(radius) if radius is not None else mpq(1)
    at = (mpq(center[0]), mpq(center[1]))
    kind = draw(st.sampled_from(["rectangle", "convex", "rectilinear", "touching"]))
    digits = (1, MAX_MARGIN_DIGITS)
    if kind == "rectangle":
        poly, w, h, rot = draw(_rotated_rectangles(at, r))
        return [poly], draw(_clearance_points(poly, w, h, rot, r, digits[1], digits[0]))
    if kind == "convex":
        poly = draw(convex_polygons(at, r))
        return [poly], _tight_candidates(draw, poly, r, digits[1], digits[0], convex_center=at)
    polys = [draw(rectilinear_polygons(None, at, r))] if kind == "rectilinear" else draw(touching_obstacles(at, r))
    cands = []
    for p in polys:
        cands += _tight_candidates(draw, p, r, digits[1], digits[0])
    return polys, cands


@st.composite
def scene_instances(draw, max_groups: int = 3, max_agents: int = 8, separation_sq=RELAXED_SEPARATION_SQ,
                    radius=None) -> Instance:
    """Scenes of any obstacle shape: 1–``max_groups`` obstacle groups (:func:`obstacle_groups` — rotated
    rectangles, convex polygons, L / U / comb shapes, touching and overlapping polygons) 30·r apart, with starts
    and goals at clearance in [√5·r, √5·r + 10⁻ᵈ] from edges and corners where nothing else is nearer, pairwise
    separated — every constraint checked exactly with plain rational arithmetic (clearance to the union: the
    least distance to any polygon, 0 inside one).  Roles are drawn; at least 2 agents.

    Example::

        >>> from hypothesis import given, settings
        >>> from amapf_verify.model import validate
        >>> @settings(max_examples=3, deadline=None)
        ... @given(scene_instances(max_groups=2, max_agents=4))
        ... def check(instance):
        ...     assert validate(instance).valid
        >>> check()
    """
    r = mpq(radius) if radius is not None else draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    clear_sq = CLEARANCE_SQ * r * r
    obstacles, cands = [], []
    for j in range(draw(st.integers(1, max_groups))):
        polys, pts = draw(obstacle_groups((30 * r * j, mpq(0)), r))
        obstacles += polys
        cands += pts
    return _instance_from_candidates(draw, cands, obstacles, r, bound_sq, clear_sq, max_agents,
                                     pad_at=(-30 * r, -40 * r), name="any polygons")


# ----- steps 6(a) and 6(b) ----------------------------------------------------------------------------------------
@st.composite
def fig5_instances(draw, branch: str = "6b", separation_sq=RELAXED_SEPARATION_SQ, radius=None,
                   max_digits: int = MAX_MARGIN_DIGITS, extra_agents: int = 2) -> Instance:
    """Configurations aimed at step 6(a) or 6(b) of the relaxed algorithm (paper, section 4.2).

    Agent 0 starts at s₀ = τ − D·e (e a drawn rational unit vector) and the goal τ = goals[0] is reached straight
    along e.  Start 1 is a *blocker* of that segment: it lies within 2r of it (lateral offset y ∈ [r, 1.7r]), at
    distance ≥ √(separation_sq)·r from τ, and its disc is the last one the segment leaves —

    * ``"6b"``: s₁ inside the region of the paper's Fig. 5 — within 2r of γ₀(t′) = τ − 2r·e (eq. 9) — so the
      segment leaves the 2r-disc of s₁ at less than 2r from τ;
    * ``"6a"``: s₁ further back, so the segment leaves its 2r-disc at distance ≥ 2r from τ.

    Agent 1's goal g₁ lies ahead of τ on the side of s₁, chosen (exactly) so that the segment [s₁, g₁] passes τ at
    ≥ 2.1r (τ is standalone for it, eq. 6) and exchanging the two goals does not shorten the sum of the two
    segments — so with straight geodesics 0 → τ, 1 → g₁ is an optimal assignment, and if a planner picks τ as
    its standalone goal it must take step 6(b) (resp. 6(a)) with blocker 1.  Up to ``extra_agents`` further agents
    stand far away, each beside its own goal.  Coordinates are rational and pairwise separated.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(fig5_instances("6b", extra_agents=0))
        ... def check(instance):
        ...     assert instance.m == 2
        >>> check()
    """
    from hypothesis import reject

    from .numbers import get_kernel

    if branch not in ("6a", "6b"):
        raise ValueError(f"branch must be '6a' or '6b', got {branch!r}")
    if branch == "6b" and mpq(separation_sq) >= 16:  # (x−2)² + y² < 4 and x² + y² ≥ 16 exclude each other
        raise ValueError("at separation ≥ 4r the Fig. 5 region is empty: step 6(b) cannot occur")
    EX = get_kernel("exact")
    r = mpq(radius) if radius is not None else draw(radii())
    bound_sq = mpq(separation_sq) * r * r
    e = draw(st.one_of(st.just((mpq(1), mpq(0))), directions()))
    nrm = (-e[1], e[0])
    tau = (mpq(draw(st.integers(-10, 10))) * r, mpq(draw(st.integers(-10, 10))) * r)

    def at(along, side):  # τ + along·e + side·n
        return (tau[0] + along * e[0] + side * nrm[0], tau[1] + along * e[1] + side * nrm[1])

    def length(p, q):
        return EX.sqrt(EX.num(_sq(p, q)))

    def x_least(yy):  # least x with |(x, yy)| ≥ √(sep)·r
        return sqrt_upper(bound_sq - yy * yy, 8, 0) if bound_sq > yy * yy else mpq(0)

    sep = sqrt_upper(bound_sq, 6, 0)  # ≥ √(sep)·r, as a short decimal
    y = mpq(draw(st.integers(10, 17)), 10) * r
    delta = mpq(draw(st.integers(0, 30)), 100) * r
    if branch == "6b":
        # s₁ = τ − x·e + y·n with x ≥ x_least(y) and |s₁ − (τ − 2r·e)| < 2r (inside Fig. 5's region)
        while y > r / 10 and (x_least(y) - 2 * r) ** 2 + y * y >= 4 * r * r:
            y -= r / 10
        x_min = x_least(y)
        x = x_min + delta
        while x > x_min and (x - 2 * r) ** 2 + y * y >= 4 * r * r:
            x = (x + x_min) / 2 if x - x_min > r / 1000 else x_min
    else:
        # the segment leaves the disc of s₁ at τ − (x − √(4r² − y²))·e: at ≥ 2r from τ iff x ≥ 2r + √(4r² − y²)
        x = max(2 * r + sqrt_upper(4 * r * r - y * y, 8, 0), x_least(y)) + delta
    s1 = at(-x, y)
    s0 = at(-(max(4 * sep, x + 2 * sep) + mpq(draw(st.integers(0, 4))) * r), 0)
    g1 = None
    for ahead in range(draw(st.integers(2, 6)), 41):
        lift = y + r / 2
        cand = at(ahead * r, lift)
        while sq_dist_point_segment(_EXACT, tau, s1, cand) < (21 * r / 10) ** 2:  # keep τ standalone for agent 1
            lift += r / 4
            cand = at(ahead * r, lift)
        if _sq(cand, tau) < bound_sq or _sq(cand, s1) < bound_sq:
            continue
        # exchanging the goals must not be shorter (exactly: |s₁τ| + |s₀g₁| ≥ |s₁g₁| + |s₀τ|)
        if EX.sign(length(s1, tau) + length(s0, cand) - length(s1, cand) - length(s0, tau)) >= 0:
            g1 = cand
            break
    if g1 is None:
        reject()  # no admissible goal for agent 1 at this separation (does not happen at 2√3 or 3.3)
    starts, goals = [s0, s1], [tau, g1]
    far = (max(p[0] for p in starts + goals) + 10 * sep, max(p[1] for p in starts + goals) + 10 * sep)
    for k in range(draw(st.integers(0, extra_agents))):
        starts.append((far[0] + 2 * k * sep, far[1]))
        goals.append((far[0] + (2 * k + 1) * sep, far[1]))
    return Instance(starts=starts, goals=goals, obstacles=[], radius=r, name=f"step {branch} (Fig. 5)")


@st.composite
def grazing_instances(draw, separation_sq=RELAXED_SEPARATION_SQ, radius=None, max_digits: int = MAX_MARGIN_DIGITS,
                      min_digits: int = 1, extra_agents: int = 2, base: int = 10) -> Instance:
    """The standalone test (eq. 6) on a knife's edge: goal 0 (τ) at distance h from the straight path of agent 1,
    with h ∈ [2r − 10⁻ᵈ, 2r + 10⁻ᵈ] — exactly 2r (touching, still standalone), a hair above, or a hair below (not
    standalone).  2r is rational, so h is exact.

    Agent 1 goes straight from s₁ = c − L·e to g₁ = c + L·e (goal 1); τ = c + h·n lies beside the middle c of its
    path; agent 0 starts at s₀ = τ + D·n, beyond τ.  L and D are chosen (exactly) so that exchanging the goals is
    not shorter, so 0 → τ, 1 → g₁ is an optimal assignment with straight geodesics.  A planner must take τ first
    only when h ≥ 2r; if it takes τ with h < 2r, agent 1 later passes within 2r of the filled goal.
    ``base=2``: h = 2r ± k·2⁻ᵈ and the path along (1, 0) (dyadic coordinates, doubles for d ≤ 48).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5)
        ... @given(grazing_instances(extra_agents=0))
        ... def check(instance):
        ...     assert instance.m == 2
        >>> check()
    """
    from hypothesis import reject

    from .numbers import get_kernel

    EX = get_kernel("exact")
    r = mpq(radius) if radius is not None else draw(radii() if base == 10 else st.sampled_from(
        [mpq(1), mpq(1, 2), mpq(2), mpq(3, 4)]))
    bound_sq = mpq(separation_sq) * r * r
    sep = sqrt_upper(bound_sq, 6, 0) if base == 10 else sqrt_upper(bound_sq, 20, 0, 2)
    e = draw(st.one_of(st.just((mpq(1), mpq(0))), directions())) if base == 10 else (mpq(1), mpq(0))
    nrm = (-e[1], e[0])
    c = (mpq(draw(st.integers(-10, 10))) * r, mpq(draw(st.integers(-10, 10))) * r)
    digits, extra = draw(_margins(max_digits, min_digits))
    side = draw(st.sampled_from([0, 1, -1]))  # exactly 2r, above, below
    h = 2 * r + side * mpq(extra + 1, mpz(base) ** digits) * r

    def at(along, lateral):
        return (c[0] + along * e[0] + lateral * nrm[0], c[1] + along * e[1] + lateral * nrm[1])

    def length(p, q):
        return EX.sqrt(EX.num(_sq(p, q)))

    tau = at(0, h)
    chosen = None
    # half-length of agent 1's path: from the least keeping |s₁ − τ| ≥ √(sep)·r upwards (short paths keep the
    # exchange of goals unprofitable, which at separation 4r needs the least one)
    if bound_sq > h * h:
        least = sqrt_upper(bound_sq - h * h, 6, 0) if base == 10 else sqrt_upper(bound_sq - h * h, 20, 0, 2)
        least = max(least, sep / 2)
    else:  # a coarse margin (h far above 2r): any half-length ≥ sep/2 keeps the points apart
        least = sep / 2
    for half in (least + mpq(k, 4) * r for k in range(draw(st.integers(0, 4)), 16)):
        s1, g1 = at(-half, 0), at(half, 0)
        for d_extra in range(0, 8):
            s0 = at(0, h + sep + d_extra * r)
            if EX.sign(length(s0, g1) + length(s1, tau) - length(s0, tau) - length(s1, g1)) >= 0:
                chosen = (s0, s1, g1)
                break
        if chosen:
            break
    if chosen is None:
        reject()
    s0, s1, g1 = chosen
    starts, goals = [s0, s1], [tau, g1]
    far = (max(p[0] for p in starts + goals) + 10 * sep, max(p[1] for p in starts + goals) + 10 * sep)
    for k in range(draw(st.integers(0, extra_agents))):
        starts.append((far[0] + 2 * k * sep, far[1]))
        goals.append((far[0] + (2 * k + 1) * sep, far[1]))
    label = {0: "exactly 2r", 1: "a hair above 2r", -1: "a hair below 2r"}[side]
    return Instance(starts=starts, goals=goals, obstacles=[], radius=r, name=f"grazing goal ({label})")


# ----- invalid by a hair ------------------------------------------------------------------------------------------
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


# ----- float-representable instances ------------------------------------------------------------------------------
def as_doubles(instance: Instance) -> Instance:
    """The instance with every coordinate (and the radius) rounded to the nearest double — exactly that double's
    rational value — so a float kernel reads it without rounding.

    Example::

        >>> from amapf_verify.model import Instance
        >>> inst = as_doubles(Instance(starts=[(mpq(1, 3), mpq(0))], goals=[(mpq(4), mpq(0))]))
        >>> inst.starts[0][0] == mpq(*(1 / 3).as_integer_ratio())
        True
    """

    def rd(q):
        return mpq(*float(q).as_integer_ratio())

    def pts(ps):
        return [(rd(x), rd(y)) for x, y in ps]

    return Instance(starts=pts(instance.starts), goals=pts(instance.goals),
                    obstacles=[pts(o) for o in instance.obstacles], radius=rd(instance.radius),
                    bounds=None if instance.bounds is None else tuple(pts(instance.bounds)), name=instance.name)


def float_representable(strategy: st.SearchStrategy, separation="2*sqrt(3)") -> st.SearchStrategy:
    """Instances of ``strategy`` rounded to doubles (:func:`as_doubles`) that are still valid at ``separation``
    (checked exactly by :func:`amapf_verify.model.validation.validate`) — inputs for float-kernel planners whose
    decisions an exact re-check can compare without a rounded input in between.  Margins below the doubles'
    spacing do not survive rounding; use the ``base=2`` (dyadic) variants of :func:`hexagonal_packings` and
    :func:`grazing_instances` for margins down to 2⁻⁴⁴.

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5, deadline=None)
        ... @given(float_representable(hexagonal_packings(2, 4, base=2, walls=False)))
        ... def check(instance):
        ...     assert all(float(x) == x for p in instance.starts for x in p)
        >>> check()
    """
    from .model.validation import validate

    return strategy.map(as_doubles).filter(lambda inst: validate(inst, separation=separation).valid)


# ----- everything -------------------------------------------------------------------------------------------------
def instances(max_agents: int = 12, separation_sq=RELAXED_SEPARATION_SQ, obstacles=None,
              max_digits: int = MAX_MARGIN_DIGITS) -> st.SearchStrategy:
    """Any valid near-bound instance of the families above, up to ``max_agents`` agents (hundreds are fine for
    the packings).  ``obstacles``: None (either), True (only families with obstacles) or False (none).

    Example::

        >>> from hypothesis import given, settings
        >>> @settings(max_examples=5, deadline=None)
        ... @given(instances(max_agents=4))
        ... def check(instance):
        ...     from amapf_verify.model import validate
        ...     assert validate(instance).valid
        >>> check()
    """

    @st.composite
    def free_sets(draw):
        r = draw(radii())
        pts = draw(tight_point_sets(4, 2 * max_agents, separation_sq, r, max_digits))
        if len(pts) % 2:
            pts = pts[:-1]
        order = draw(st.permutations(range(len(pts))))
        m = len(pts) // 2
        return Instance(starts=[pts[i] for i in order[:m]], goals=[pts[i] for i in order[m:]], radius=r,
                        name="tight point set")

    rows = max(1, min(6, max_agents))
    free = [free_sets(),
            hexagonal_packings(2, max(2, max_agents), separation_sq, max_digits=max_digits, walls=False),
            swapped_blocks(rows, max(1, max_agents // rows), separation_sq, max_digits=max_digits, walls=False),
            fig5_instances("6a", separation_sq, max_digits=max_digits, extra_agents=max(0, min(2, max_agents - 2))),
            *([fig5_instances("6b", separation_sq, max_digits=max_digits,
                              extra_agents=max(0, min(2, max_agents - 2)))] if mpq(separation_sq) < 16 else []),
            grazing_instances(separation_sq, max_digits=max_digits, extra_agents=max(0, min(2, max_agents - 2)))]
    walled = [hexagonal_packings(2, max(2, max_agents), separation_sq, max_digits=max_digits, walls=True),
              swapped_blocks(rows, max(1, max_agents // rows), separation_sq, max_digits=max_digits, walls=True),
              clearance_instances(3, max(2, max_agents), separation_sq, max_digits=max_digits),
              corner_wrap_instances(max(2, max_agents), separation_sq, max_digits=max_digits),
              scene_instances(3, max(2, max_agents), separation_sq)]
    if obstacles is True:
        return st.one_of(walled)
    if obstacles is False:
        return st.one_of(free)
    return st.one_of(free + walled)


# ----- st.from_type(Instance) -------------------------------------------------------------------------------------
_register_instance_strategy()
