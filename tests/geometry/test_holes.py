"""Polygons with holes: ring validity, and the exact decomposition into simple pieces whose union is the polygon.

Ground truth for point location is an independent rational crossing test per ring written here (inside the
shell, outside every hole, boundary when on any ring), not the geometry module under test."""

from fractions import Fraction as Fr

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gmpy2 import mpq as F

from amapf_verify.geometry.holes import decompose_polygon_with_holes, rings_defect
from amapf_verify.geometry.polygons import ObstacleRegion, polygon_defect, signed_area2
from amapf_verify.numbers import get_kernel

EXACT = get_kernel("exact")
COORD = st.fractions(-2, 42, max_denominator=8)
SHELL = [(F(0), F(0)), (F(40), F(0)), (F(40), F(40)), (F(0), F(40))]


def ring_location(p, ring):
    """−1 inside, 0 on the ring, 1 outside: plain rational arithmetic."""
    n = len(ring)
    inside = False
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        cr = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        if cr == 0 and min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]):
            return 0
        if (a[1] > p[1]) != (b[1] > p[1]):
            x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            if x > p[0]:
                inside = not inside
    return -1 if inside else 1


def truth(p, shell, holes):
    locs = [ring_location(p, shell)] + [ring_location(p, h) for h in holes]
    if 0 in locs:
        return 0
    return -1 if locs[0] < 0 and all(h > 0 for h in locs[1:]) else 1


@st.composite
def hole_in_cell(draw, cx, cy):
    """A hole inside the 10 × 10 cell with lower-left corner (cx, cy): a triangle, an L or a notched shape."""
    kind = draw(st.sampled_from(["triangle", "L", "U", "quad"]))
    q = lambda a: F(draw(st.integers(1, 17)), 2) if a is None else a  # noqa: E731
    x, y = F(cx), F(cy)
    if kind == "triangle":
        pts = [(x + 1, y + 1), (x + 9, y + q(None) / 2 + 1), (x + q(None) / 2 + 1, y + 9)]
    elif kind == "quad":
        pts = [(x + 1, y + 2), (x + 8, y + 1), (x + 9, y + 8), (x + q(None) / 2 + 1, y + 9)]
    elif kind == "L":
        t = F(draw(st.integers(2, 7)))
        pts = [(x + 1, y + 1), (x + 9, y + 1), (x + 9, y + t), (x + t, y + t), (x + t, y + 9), (x + 1, y + 9)]
    else:
        t = F(draw(st.integers(2, 3)))
        pts = [(x + 1, y + 1), (x + 9, y + 1), (x + 9, y + 9), (x + 9 - t, y + 9), (x + 9 - t, y + 1 + t),
               (x + 1 + t, y + 1 + t), (x + 1 + t, y + 9), (x + 1, y + 9)]
    return pts[::-1] if draw(st.booleans()) else pts


@st.composite
def polygons_with_holes(draw):
    cells = draw(st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3)), min_size=1, max_size=6, unique=True))
    return SHELL, [draw(hole_in_cell(10 * i, 10 * j)) for i, j in cells]


@settings(max_examples=30)
@given(polygons_with_holes(), st.data())
def test_pieces_cover_exactly_the_polygon_with_holes(shape, data):
    shell, holes = shape
    assert rings_defect(EXACT, shell, holes) is None
    pieces = decompose_polygon_with_holes(EXACT, shell, holes)
    assert len(pieces) <= len(holes) + 1
    for p in pieces:
        assert polygon_defect(EXACT, p) is None
    area = sum(signed_area2(EXACT, p) for p in pieces)
    assert area == 2 * 1600 - sum(abs(signed_area2(EXACT, h)) for h in holes)
    # points: random ones, hole vertices, and points on the vertical lines through the hole vertices (the cuts)
    region = ObstacleRegion(EXACT, pieces)
    xs = [v[0] for h in holes for v in h]
    pts = [v for h in holes for v in h]
    for k, x, y in data.draw(st.lists(st.tuples(st.integers(0, len(xs)), COORD, COORD), min_size=20, max_size=20)):
        pts.append((xs[k] if k < len(xs) else F(x.numerator, x.denominator), F(y.numerator, y.denominator)))
    for p in pts:
        assert region.locate(p) == truth(p, shell, holes), p


@pytest.mark.parametrize("holes,where", [
    ([[(3, 3), (50, 3), (7, 7)]], "holes[0]"),                              # crosses the shell
    ([[(0, 5), (5, 3), (5, 7)]], "holes[0]"),                               # touches the shell at a point
    ([[(1, 1), (9, 1), (9, 9), (1, 9)], [(3, 3), (4, 3), (4, 4)]], "holes[1]"),  # a hole in a hole
    ([[(1, 1), (9, 1), (9, 9), (1, 9)], [(9, 9), (12, 9), (12, 12)]], "holes[1]"),  # holes touching at a vertex
    ([[(50, 50), (52, 50), (52, 52)]], "holes[0]"),                         # outside the shell
    ([[(1, 1), (5, 5), (5, 1), (1, 5)]], "holes[0]"),                       # not simple
])
def test_bad_rings_are_named(holes, where):
    holes = [[(F(x), F(y)) for x, y in h] for h in holes]
    bad = rings_defect(EXACT, SHELL, holes)
    assert bad is not None and bad[0] == where


def test_no_holes_is_the_shell():
    assert decompose_polygon_with_holes(EXACT, SHELL, []) == [SHELL]


def test_two_holes_sharing_one_cut():
    """The lower hole's upward cut ends at the upper hole's bottom vertex, where its downward cut starts: one
    cut, counted once — the pieces are still simple and cover the polygon exactly."""
    holes = [[(F(2), F(2)), (F(4), F(2)), (F(4), F(4)), (F(2), F(4))], [(F(0) + 1, F(6)), (F(2), F(6)),
                                                                      (F(2), F(8)), (F(1), F(8))]]
    pieces = decompose_polygon_with_holes(EXACT, SHELL, holes)
    assert len(pieces) == 2
    region = ObstacleRegion(EXACT, pieces)
    for p in [(F(2), F(5)), (F(3), F(3)), (F(3, 2), F(7)), (F(2), F(4)), (F(2), F(1)), (F(2), F(9)), (F(39), F(39))]:
        assert region.locate(p) == truth(p, SHELL, holes), p
