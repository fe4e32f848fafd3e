"""Polygons and the obstacle region: point location, distances, simplicity, wrap vertices — every kernel.

Ground truth: sympy.geometry (exact) for point location and distances; shapely's union for the wrap vertices of
grid maps (integer coordinates, where GEOS's robust predicates are exact) — both independent of the code under test.
"""

import math
from fractions import Fraction as Fr

import pytest
import shapely
import sympy
import sympy.geometry as sg
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from shapely.geometry import Polygon, box
from shapely.geometry.polygon import orient

from amapf_verify import geometry as G
from amapf_verify.geometry import Arc


def examples(n):
    return settings(max_examples=n, suppress_health_check=[HealthCheck.function_scoped_fixture])


def kp(K, p):
    return (K.num(p[0]), K.num(p[1]))


def kpoly(K, poly):
    return [kp(K, v) for v in poly]


def rat(x):
    x = Fr(x)
    return sympy.Rational(x.numerator, x.denominator)


@st.composite
def star_polygons(draw):
    """Simple polygons: vertices at distinct angles round (0, 0) (star-shaped, so simple), either orientation."""
    n = draw(st.integers(3, 8))
    dirs = [(3, 0), (3, 1), (2, 2), (1, 3), (0, 3), (-1, 3), (-2, 2), (-3, 1), (-3, 0), (-3, -1), (-2, -2),
            (-1, -3), (0, -3), (1, -3), (2, -2), (3, -1)]
    idx = sorted(draw(st.lists(st.integers(0, 15), min_size=n, max_size=n, unique=True)))
    pts = []
    for i in idx:
        s = draw(st.sampled_from([Fr(1), Fr(2), Fr(3, 2), Fr(5, 2)]))
        pts.append((dirs[i][0] * s, dirs[i][1] * s))
    if draw(st.booleans()):
        pts.reverse()
    poly = Polygon([(float(x), float(y)) for x, y in pts])
    if not poly.is_valid or poly.area == 0:  # all the chosen directions within a half-plane can fold
        return [(Fr(0), Fr(0)), (Fr(4), Fr(0)), (Fr(0), Fr(4))]
    return pts


query = st.tuples(st.builds(Fr, st.integers(-16, 16), st.sampled_from([1, 2])),
                  st.builds(Fr, st.integers(-16, 16), st.sampled_from([1, 2])))


def sympy_location(poly, p):
    P = sg.Polygon(*[sg.Point(rat(x), rat(y)) for x, y in poly])
    q = sg.Point(rat(p[0]), rat(p[1]))
    if any(s.contains(q) for s in P.sides):
        return 0
    return -1 if P.encloses_point(q) else 1


@examples(20)
@given(star_polygons(), query)
def test_point_in_polygon_matches_sympy(kernel, poly, p):
    assert G.point_in_polygon(kernel, kp(kernel, p), kpoly(kernel, poly)) == sympy_location(poly, p)


@examples(30)
@given(star_polygons(), st.integers(0, 7), st.sampled_from([Fr(0), Fr(1, 2), Fr(1, 3)]))
def test_points_on_the_boundary(kernel, poly, i, t):
    """Vertices and points on edges are on the boundary (0), exactly (float: only where t is dyadic, so that the
    constructed point is representable)."""
    if not kernel.exact and t == Fr(1, 3):
        return
    a, b = poly[i % len(poly)], poly[(i + 1) % len(poly)]
    p = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
    assert G.point_in_polygon(kernel, kp(kernel, p), kpoly(kernel, poly)) == 0


@examples(12)
@given(star_polygons(), query)
def test_sq_dist_point_polygon(kernel, reference, poly, p):
    K, R = kernel, reference
    P = sg.Polygon(*[sg.Point(rat(x), rat(y)) for x, y in poly])
    q = sg.Point(rat(p[0]), rat(p[1]))
    truth = 0 if sympy_location(poly, p) <= 0 else min(s.distance(q) ** 2 for s in P.sides)
    got = G.sq_dist_point_polygon(K, kp(K, p), kpoly(K, poly))
    if K.exact:
        assert R.sign(R.num(K.to_str(got)) - truth) == 0
    else:
        assert math.isclose(got, float(truth), abs_tol=1e-9)


def test_segment_and_arc_polygon_distances(kernel):
    K = kernel
    sq = kpoly(K, [(0, 0), (2, 0), (2, 2), (0, 2)])
    assert K.cmp(G.sq_dist_segment_polygon(K, kp(K, (4, -5)), kp(K, (4, 5)), sq), K.num(4)) == 0
    assert K.sign(G.sq_dist_segment_polygon(K, kp(K, (1, 1)), kp(K, (1, 1)), sq)) == 0          # inside
    assert K.sign(G.sq_dist_segment_polygon(K, kp(K, (2, 5)), kp(K, (2, 2)), sq)) == 0          # touching
    arc = Arc(kp(K, (5, 1)), kp(K, (5, -2)), kp(K, (5, 4)), False)  # left half round (5, 1), radius 3
    assert K.sign(G.sq_dist_arc_polygon(K, arc, sq)) == 0                # tangent to the right side at (2, 1)
    arc2 = Arc(kp(K, (6, 1)), kp(K, (6, -2)), kp(K, (6, 4)), False)
    assert K.cmp(G.sq_dist_arc_polygon(K, arc2, sq), K.num(1)) == 0
    region = [sq, kpoly(K, [(10, 0), (12, 0), (12, 2), (10, 2)])]
    assert K.cmp(G.sq_dist_point_region(K, kp(K, (7, 1)), region), K.num(9)) == 0
    assert K.cmp(G.sq_dist_segment_region(K, kp(K, (5, 5)), kp(K, (7, 5)), region), K.num(9 + 9)) == 0
    assert K.cmp(G.sq_dist_arc_region(K, arc2, region), K.num(1)) == 0


# ----- simplicity --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("poly,fragment", [
    ([(0, 0), (2, 2), (2, 0), (0, 2)], "intersect"),                 # bow-tie
    ([(0, 0), (4, 0), (4, 4), (2, 0), (0, 4)], "intersect"),         # vertex touching an edge
    ([(0, 0), (2, 0), (2, 2), (2, 0), (0, 2)], "repeats"),           # repeated vertex
    ([(0, 0), (2, 0), (1, 0)], "overlap"),                           # a spike folding back
    ([(0, 0), (1, 1), (2, 2)], "overlap"),                           # collinear: folds back at (0, 0)
    ([(0, 0), (1, 0)], "at least 3"),
])
def test_polygon_defects(kernel, poly, fragment):
    defect = G.polygon_defect(kernel, kpoly(kernel, poly))
    assert defect is not None and fragment in defect


@examples(40)
@given(star_polygons())
def test_star_polygons_are_simple(kernel, poly):
    assert G.polygon_defect(kernel, kpoly(kernel, poly)) is None


@examples(40)
@given(st.lists(st.tuples(st.integers(0, 6), st.integers(0, 6)), min_size=4, max_size=7, unique=True))
def test_polygon_defect_matches_shapely(kernel, pts):
    """Random integer rings: simple and non-degenerate exactly when shapely (exact on small integers) says the
    ring is simple and encloses area."""
    ring = shapely.geometry.LinearRing(pts)
    truth = ring.is_simple and Polygon(pts).area > 0
    assert (G.polygon_defect(kernel, kpoly(kernel, pts)) is None) == truth


def test_polygon_defect_with_radicals_exact(exact_kernel):
    """A notch whose tip (2√2, y) touches the bottom edge exactly (y = 0): not simple; y = 10⁻²⁰: simple;
    y = −10⁻²⁰: the notch crosses the bottom edge."""
    K = exact_kernel
    s8 = K.sqrt(K.num(8))

    def notch(y):
        return [(K.num(0), K.num(0)), (K.num(4), K.num(0)), (K.num(4), K.num(4)), (s8, K.num(y)),
                (K.num(0), K.num(4))]

    assert "intersect" in G.polygon_defect(K, notch(0))
    assert G.polygon_defect(K, notch("1e-20")) is None
    assert "intersect" in G.polygon_defect(K, notch("-1e-20"))


# ----- the union: location and wrap vertices -----------------------------------------------------------------
def test_region_location_touching_squares(kernel):
    K = kernel
    a = kpoly(K, [(0, 0), (1, 0), (1, 1), (0, 1)])
    b = kpoly(K, [(1, 0), (2, 0), (2, 1), (1, 1)])
    c = kpoly(K, [(2, 1), (3, 1), (3, 2), (2, 2)])  # touches b at the corner (2, 1) only
    region = [a, b, c]
    assert G.point_in_region(K, kp(K, (1, Fr(1, 2))), region) == -1   # the shared edge is interior
    assert G.point_in_region(K, kp(K, (1, 0)), region) == 0           # on the outer boundary
    assert G.point_in_region(K, kp(K, (2, 1)), region) == 0           # the pinch point
    assert G.point_in_region(K, kp(K, (Fr(5, 2), Fr(1, 2))), region) == 1
    four = [kpoly(K, [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]) for x in (0, 1) for y in (0, 1)]
    assert G.point_in_region(K, kp(K, (1, 1)), four) == -1            # the common corner of four squares


def _shapely_wrap_vertices(cells):
    """Convex corners of the union of unit squares, from shapely (exact on integers), pinch points excluded."""
    union = shapely.union_all([box(x, y, x + 1, y + 1) for x, y in cells])
    polys = list(getattr(union, "geoms", [union]))
    count = {}
    convex = set()
    for poly in polys:
        poly = orient(poly, 1.0)  # exterior ccw, holes cw: the obstacle lies left of every ring
        for ring in [poly.exterior, *poly.interiors]:
            pts = [tuple(map(int, p)) for p in list(ring.coords)[:-1]]
            n = len(pts)
            for i in range(n):
                p0, p1, p2 = pts[i - 1], pts[i], pts[(i + 1) % n]
                count[p1] = count.get(p1, 0) + 1
                if (p1[0] - p0[0]) * (p2[1] - p1[1]) - (p1[1] - p0[1]) * (p2[0] - p1[0]) > 0:
                    convex.add(p1)
    return {p for p in convex if count[p] == 1}


@examples(25)
@given(st.lists(st.tuples(st.integers(0, 5), st.integers(0, 5)), min_size=1, max_size=14, unique=True))
def test_wrap_vertices_of_grid_maps(kernel, cells):
    K = kernel
    polys = [kpoly(K, [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]) for x, y in cells]
    got = {(int(K.to_float(v[0])), int(K.to_float(v[1]))) for v in G.wrap_vertices(K, polys)}
    assert got == _shapely_wrap_vertices(cells)


def test_wrap_vertices_examples(kernel):
    K = kernel

    def squares(cells):
        return [kpoly(K, [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]) for x, y in cells]

    block = squares([(x, y) for x in range(3) for y in range(3)])
    assert len(G.wrap_vertices(K, block)) == 4
    ell = squares([(0, 0), (1, 0), (0, 1)])
    assert len(G.wrap_vertices(K, ell)) == 5
    pinch = squares([(0, 0), (1, 1)])
    assert len(G.wrap_vertices(K, pinch)) == 6   # the shared corner (1, 1) is no bending point
    overlapping = [kpoly(K, [(0, 0), (2, 0), (2, 2), (0, 2)]), kpoly(K, [(1, 1), (3, 1), (3, 3), (1, 3)])]
    assert len(G.wrap_vertices(K, overlapping)) == 6   # (1, 1) and (2, 2) are inside the other square
    tri = [kpoly(K, [(0, 0), (4, 0), (0, 4)])]
    detailed = G.wrap_vertices(K, tri, detailed=True)
    assert len(detailed) == 3 and all(K.sign(G.cross(s, e)) > 0 for _, s, e in detailed)


def test_wrap_vertices_large_grid_is_fast(kernel):
    import time

    K = kernel
    cells = [(x, y) for x in range(30) for y in range(30)]
    polys = [kpoly(K, [(x, y), (x + 1, y), (x + 1, y + 1), (x, y + 1)]) for x, y in cells]
    t = time.perf_counter()
    assert len(G.wrap_vertices(K, polys)) == 4
    assert time.perf_counter() - t < 20  # 900 touching squares: the box index keeps it near-linear


@examples(20)
@given(st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6)), min_size=1, max_size=10, unique=True),
       st.tuples(st.integers(-20, 20), st.integers(-20, 20)), st.tuples(st.integers(-20, 20), st.integers(-20, 20)))
def test_region_distances_are_minima_over_polygons(kernel, cells, p, q):
    """The box-pruned region distances equal the plain minimum over the polygons."""
    K = kernel
    polys = [kpoly(K, [(x, y), (x + 1, y), (x + 1, y + 2), (x, y + 1)]) for x, y in cells]
    region = G.ObstacleRegion(K, polys)
    P, Q = kp(K, (Fr(p[0], 2), Fr(p[1], 3))), kp(K, (Fr(q[0], 2), Fr(q[1], 2)))
    assert K.cmp(region.sq_dist_point(P), G.kmin(K, [G.sq_dist_point_polygon(K, P, g) for g in polys])) == 0
    assert K.cmp(region.sq_dist_segment(P, Q),
                 G.kmin(K, [G.sq_dist_segment_polygon(K, P, Q, g) for g in polys])) == 0
    arc = Arc(P, (P[0] + 3, P[1] + 4), (P[0] - 5, P[1]), True)
    assert K.cmp(region.sq_dist_arc(arc), G.kmin(K, [G.sq_dist_arc_polygon(K, arc, g) for g in polys])) == 0
