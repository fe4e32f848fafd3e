"""The bulk float edge tests (planner.bulk) only prune: whatever they call blocked is closer than the bound in exact
arithmetic, and they miss nothing that is clearly closer.  Ground truth: the exact kernel's squared distances on the
floats' exact values."""

from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G
from amapf_verify.numbers import get_kernel
from planner.bulk import BlockerGrid

EXACT = get_kernel("exact")
coord = st.integers(-400, 400).map(lambda k: k / 16)  # a lattice: touching and collinear cases are frequent
point = st.tuples(coord, coord)


def exact_sq_distance(p0, p1, q0, q1):
    q = lambda p: (EXACT.num(Fraction(p[0])), EXACT.num(Fraction(p[1])))  # noqa: E731
    return G.sq_dist_segment_segment(EXACT, q(p0), q(p1), q(q0), q(q1))


@settings(max_examples=60)
@given(st.lists(st.tuples(point, point), min_size=1, max_size=12), st.lists(st.tuples(point, point), min_size=1,
       max_size=12), st.sampled_from([0.5, 1.0, 3.0]), st.sampled_from([None, 1.0, 40.0]))
def test_blocked_means_exactly_closer_and_clear_misses_nothing(blockers, queries, bound, cell):
    A = np.array([b[0] for b in blockers])
    B = np.array([b[1] for b in blockers])
    grid = BlockerGrid(A, B, bound, scale=30.0, cell=cell)
    P0 = np.array([q[0] for q in queries])
    P1 = np.array([q[1] for q in queries])
    slack = 1e-9 * 30.0
    got = grid.blocked(P0, P1, slack)
    for i, (p0, p1) in enumerate(queries):
        d2 = [exact_sq_distance(p0, p1, a, b) for a, b in blockers]
        closest = min(d2, key=lambda x: EXACT.to_float(x))
        if got[i]:  # blocked: exactly closer than the bound to some blocker
            assert any(EXACT.cmp(x, EXACT.num(Fraction(bound)) ** 2) < 0 for x in d2)
        elif EXACT.to_float(closest) < (bound - 1e-6) ** 2:  # clearly closer: the grid must not miss it
            raise AssertionError(f"query {i} is {EXACT.to_float(closest) ** 0.5} from a blocker but was admitted")


def test_owner_exempts_its_own_blocker_only():
    pts = np.array([[0.0, 0.0], [10.0, 0.0]])
    grid = BlockerGrid(pts, pts, 2.0, owner=[7, 8], scale=10.0)
    P = np.array([[1.0, 0.0], [1.0, 0.0], [9.0, 0.0]])
    assert grid.blocked(P, P, 1e-8, own=[7, 8, 7]).tolist() == [False, True, True]


def test_a_long_segment_is_blocked_far_from_its_start():
    """The march reaches the last piece of a segment much longer than a cell."""
    grid = BlockerGrid([[999.0, 0.5]], [[999.0, 0.5]], 1.0, scale=1000.0, cell=1.0)
    A, B = np.array([[0.0, 0.0], [0.0, 3.0]]), np.array([[1000.0, 0.0], [1000.0, 3.0]])
    assert grid.blocked(A, B, 1e-6).tolist() == [True, False]


def _region_sq_distance(p, polys):
    q = (EXACT.num(Fraction(p[0])), EXACT.num(Fraction(p[1])))
    rings = [[(EXACT.num(Fraction(x)), EXACT.num(Fraction(y))) for x, y in poly] for poly in polys]
    if any(G.point_in_polygon(EXACT, q, ring) <= 0 for ring in rings):
        return EXACT.num(0)
    return min((G.sq_dist_point_segment(EXACT, q, ring[i], ring[(i + 1) % len(ring)])
                for ring in rings for i in range(len(ring))), key=EXACT.to_float)


rect = st.tuples(st.integers(0, 12), st.integers(0, 12), st.integers(1, 6), st.integers(1, 6)).map(
    lambda t: [(t[0], t[1]), (t[0] + t[2], t[1]), (t[0] + t[2], t[1] + t[3]), (t[0], t[1] + t[3])])


@settings(max_examples=25)
@given(st.lists(rect, min_size=1, max_size=5), st.lists(st.tuples(point, point), min_size=1, max_size=8),
       st.sampled_from([0.25, 1.0]))
def test_deep_raster_hit_means_a_point_exactly_within_the_bound(polys, queries, bound):
    """A segment the raster drops has a point exactly closer than the bound to the obstacles (the sample found)."""
    import shapely

    from planner.bulk import DeepRaster

    shapes = [shapely.polygons(np.array(p, dtype=float)) for p in polys]
    raster = DeepRaster.of_region(shapes, (-1.0, -1.0), (20.0, 20.0), bound)
    A = np.array([q[0] for q in queries])
    B = np.array([q[1] for q in queries])
    hits, where = raster.hits(A, B, where=True)
    for i in np.nonzero(hits)[0]:
        # the sample the raster found is exactly within the bound
        L = np.hypot(*(B[i] - A[i]))
        x = A[i] + (where[i] / L if L > 0 else 0.0) * (B[i] - A[i])
        close = EXACT.cmp(_region_sq_distance(x, polys), EXACT.num(Fraction(bound)) ** 2) < 0
        assert close, f"segment {i} dropped but no sample is within {bound} of the obstacles"


@settings(max_examples=40)
@given(st.lists(st.tuples(point, point), min_size=1, max_size=8), st.sampled_from([0.5, 1.0]),
       st.sampled_from([0.75, 2.0, 3.0]))
def test_a_long_slanted_wall_is_registered_along_its_walk_and_still_blocks(queries, bound, cell_per_bound):
    """A wall across the grid at a slope: registered in a band of cells, not its whole bounding box, and every
    query clearly closer than the bound to it is still found (ground truth: exact squared distances)."""
    wall = ((-25.0, -24.0), (24.5, 25.0))
    cell = bound * cell_per_bound
    grid = BlockerGrid([wall[0]], [wall[1]], bound, scale=30.0, cell=cell)
    box_cells = np.prod(np.floor((np.array(wall[1]) - wall[0] + 2 * bound) / cell) + 1)
    assert grid.walked == 1 and len(grid.cell_items) < box_cells / 2
    P0 = np.array([q[0] for q in queries])
    P1 = np.array([q[1] for q in queries])
    got = grid.blocked(P0, P1, 1e-9 * 30.0)
    for i, (p0, p1) in enumerate(queries):
        d2 = exact_sq_distance(p0, p1, *wall)
        if got[i]:
            assert EXACT.cmp(d2, EXACT.num(Fraction(bound)) ** 2) < 0
        else:
            assert EXACT.to_float(d2) >= (bound - 1e-6) ** 2, f"query {i} missed"
