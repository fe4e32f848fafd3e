"""Instances whose clearance is tight: agents around rotated rectangles, and corner wraps."""

from __future__ import annotations

from gmpy2 import mpq
from hypothesis import strategies as st

from ..model import Instance
from .exact import (CLEARANCE_SQ, directions, MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ, _rotate, _separated,
                    _sq_clearance, sqrt_upper, tight_lengths, unit_vector)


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
