"""Obstacles of any shape (convex, rectilinear L/U/comb, touching groups) and the scenes built from them."""

from __future__ import annotations

import gmpy2
from gmpy2 import mpq
from hypothesis import strategies as st

from ..model import Instance
from .exact import (CLEARANCE_SQ, directions, MAX_MARGIN_DIGITS, radii, RELAXED_SEPARATION_SQ, _rotate, _sq,
                    tight_lengths, unit_vector)
from .clearance import _clearance_points, _edge_normal, _instance_from_candidates, _rotated_rectangles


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
