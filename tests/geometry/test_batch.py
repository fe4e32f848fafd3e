"""The numpy interval filters: every decided sign must equal the exact predicate's, on random and on near-tight
inputs (exact ties, 10⁻¹⁷…10⁻¹⁹ perturbations, coordinates with radicals); and random inputs must be decided
almost always (otherwise the filter is useless)."""


import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from amapf_verify import geometry as G
from amapf_verify.geometry import Arc, batch
from amapf_verify.numbers import get_kernel
from amapf_verify.numbers.filtered import resolve

E = get_kernel("exact")


def examples(n):
    return settings(max_examples=n, suppress_health_check=[HealthCheck.function_scoped_fixture])


# ----- near-tight configurations -------------------------------------------------------------------------------
TINY = ["0", "1e-17", "-1e-17", "1e-19", "-4e-19", "3e-16", "-2e-18"]


@st.composite
def near_tight_pairs(draw):
    """Two points at squared distance near 25 (offset (3, 4) or (0, 5)) or near 12 (offset (√3, 3))."""
    base = (E.num(draw(st.integers(-50, 50))) / draw(st.sampled_from([1, 3, 10])),
            E.num(draw(st.integers(-50, 50))) / draw(st.sampled_from([1, 7])))
    kind = draw(st.sampled_from(["34", "05", "sqrt3"]))
    off = {"34": (E.num(3), E.num(4)), "05": (E.num(0), E.num(5)), "sqrt3": (E.sqrt(E.num(3)), E.num(3))}[kind]
    eps = E.num(draw(st.sampled_from(TINY)))
    q = (base[0] + off[0] + eps, base[1] + off[1])
    return base, q, E.num(12 if kind == "sqrt3" else 25)


@settings(max_examples=150)
@given(st.lists(near_tight_pairs(), min_size=1, max_size=12))
def test_point_point_filter_never_wrong(pairs):
    for bound in (E.num(25), E.num(12)):
        P = [p for p, _, _ in pairs]
        for _, q, _ in pairs[:3]:
            signs, und = batch.compare_sq_dist_points_point(E, P, q, bound)
            for i, p in enumerate(P):
                if not und[i]:
                    assert signs[i] == G.compare_sq(E, G.squared_distance(E, p, q), bound)


@settings(max_examples=60)
@given(st.lists(near_tight_pairs(), min_size=2, max_size=10))
def test_pairwise_filter_never_wrong(pairs):
    pts = [p for p, _, _ in pairs] + [q for _, q, _ in pairs]
    for bound in (E.num(25), E.num(12)):
        signs, und = batch.pairwise_compare_sq_dist(E, pts, bound)
        n = len(pts)
        for i in range(n):
            for j in range(i + 1, n):
                if not und[i, j]:
                    assert signs[i, j] == G.compare_sq(E, G.squared_distance(E, pts[i], pts[j]), bound)
        assert not und[np.tril_indices(n)].any()


@settings(max_examples=80)
@given(st.lists(near_tight_pairs(), min_size=1, max_size=8), st.sampled_from(TINY))
def test_point_segment_filter_never_wrong(pairs, tiny):
    """Segments at distance ≈ 2 (exactly, or off by a tiny amount) from the points, endpoints with radicals."""
    s3 = E.sqrt(E.num(3))
    a, b = (E.num(-4), E.num(2) + E.num(tiny)), (s3 * 3, E.num(2))
    pts = [p for p, _, _ in pairs] + [(E.num(0), E.num(0)), (E.num(-5), E.num(2)), (s3 * 3 + 2, E.num(2))]
    for bound in (E.num(4), E.num(25), E.num(12)):
        signs, und = batch.compare_sq_dist_points_segment(E, pts, a, b, bound)
        for i, p in enumerate(pts):
            if not und[i]:
                assert signs[i] == G.compare_sq(E, G.sq_dist_point_segment(E, p, a, b), bound)


@settings(max_examples=60)
@given(st.lists(near_tight_pairs(), min_size=1, max_size=8), st.sampled_from(TINY), st.booleans())
def test_point_arc_filter_never_wrong(pairs, tiny, ccw):
    c = (E.num(1), E.num(1) + E.num(tiny))
    arc = Arc(c, (E.num(6), c[1]), (E.num(4), c[1] + 4), ccw)  # radius 5
    pts = [p for p, _, _ in pairs] + [c, (E.num(1), E.num(8)), (E.num(11), E.num(1)), (E.num(1), E.num(-6))]
    for bound in (E.num(4), E.num(25), E.num(0)):
        signs, und = batch.compare_sq_dist_points_arc(E, pts, arc, bound)
        for i, p in enumerate(pts):
            if not und[i]:
                assert signs[i] == G.compare_sq(E, G.sq_dist_point_arc(E, p, arc), bound)


@settings(max_examples=60)
@given(st.lists(st.tuples(st.integers(-8, 8), st.integers(-8, 8)), min_size=1, max_size=20),
       st.sampled_from(TINY))
def test_points_in_polygon_filter_never_wrong(cells, tiny):
    s2 = E.sqrt(E.num(2))
    poly = [(E.num(-5), E.num(-5)), (E.num(5), E.num(-5) + E.num(tiny)), (s2 * 3, s2 * 3), (E.num(-5), E.num(5))]
    pts = [(E.num(x) / 2, E.num(y) / 2) for x, y in cells] + [(s2 * 3, s2 * 3), (s2 * 3 / 2, s2 * 3 / 2)]
    loc, und = batch.points_in_polygon(E, pts, poly)
    for i, p in enumerate(pts):
        if not und[i]:
            assert loc[i] == G.point_in_polygon(E, p, poly)


# ----- the filter decides almost everything on random input ------------------------------------------------------
def test_random_inputs_are_decided():
    rng = np.random.default_rng(7)
    pts = [(E.num(int(x)) / 1000, E.num(int(y)) / 1000) for x, y in rng.integers(-50000, 50000, size=(400, 2))]
    signs, und = batch.pairwise_compare_sq_dist(E, pts, E.num(12))
    n = len(pts)
    assert und.sum() <= 0.001 * n * (n - 1) / 2
    s, u = batch.compare_sq_dist_points_segment(E, pts, (E.num(-3), E.num(1)), (E.sqrt(E.num(7)), E.num(9)), 5)
    assert u.mean() < 0.01
    arc = Arc((E.num(0), E.num(0)), (E.num(3), E.num(4)), (E.num(-5), E.num(0)), True)
    s, u = batch.compare_sq_dist_points_arc(E, pts, arc, E.num(4))
    assert u.mean() < 0.01


@pytest.mark.parametrize("name", ["exact", "symbolic", "float"])
def test_filter_with_each_kernels_numbers(name):
    """Kernel numbers of every kind give rigorous enclosures (symbolic: sympy; float: the doubles themselves)."""
    K = get_kernel(name)
    pts = [(K.num(0), K.num(0)), (K.num(3), K.num(4)), (K.sqrt(K.num(3)), K.num(3)), (K.num("0.1"), K.num(5))]
    signs, und = batch.compare_sq_dist_points_point(K, pts, (K.num(0), K.num(0)), K.num(25))
    for i, p in enumerate(pts):
        if not und[i]:
            assert signs[i] == G.compare_sq(K, G.squared_distance(K, p, (K.num(0), K.num(0))), K.num(25))
    assert und.sum() <= 2


def test_resolve_fills_undecided():
    pts = [(E.num(3), E.num(4)), (E.sqrt(E.num(3)) * 2, E.num(0)), (E.num(10), E.num(0))]
    signs, und = batch.compare_sq_dist_points_point(E, pts, (E.num(0), E.num(0)), E.num(12))
    out = resolve(signs, und, lambda i: G.compare_sq(E, G.squared_distance(E, pts[i], (0, 0)), 12))
    assert out.tolist() == [1, 0, 1]
