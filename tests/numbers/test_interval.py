"""The one float interval arithmetic (numbers/interval.py): scalar and numpy operations enclose the exact results
(ground truth: Fractions of the doubles), exact results stay point intervals, and the float kernel's plain mode is
the plain double evaluation."""

from fractions import Fraction as Fr

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from amapf_verify.numbers import interval as iv
from amapf_verify.numbers.interval import IntervalArray

doubles = st.one_of(st.floats(-1e6, 1e6, allow_nan=False), st.integers(-1000, 1000).map(float),
                    st.floats(-1e-300, 1e-300, allow_nan=False), st.sampled_from([0.1, 1 / 3, 2.0 ** 52 + 1]))


def _iv(lo, hi, prove_exact=True):
    return IntervalArray(np.array([lo]), np.array([hi]), prove_exact=prove_exact)


def _contains(x, exact):
    lo, hi = float(x.lo[0]), float(x.hi[0])
    return (lo == -np.inf or Fr(lo) <= exact) and (hi == np.inf or exact <= Fr(hi))


def _pair_contains(p, exact):
    return (p[0] == -np.inf or Fr(p[0]) <= exact) and (p[1] == np.inf or exact <= Fr(p[1]))


@settings(max_examples=300)
@given(doubles, doubles, st.booleans())
def test_interval_ops_enclose(a, b, prove_exact):
    """With or without the exactness proofs (validation's arrays / the certifier's), every result encloses."""
    A, B = _iv(a, a, prove_exact), _iv(b, b, prove_exact)
    fa, fb = Fr(a), Fr(b)
    assert _contains(A + B, fa + fb)
    assert _contains(A - B, fa - fb)
    assert _contains(A * B, fa * fb)
    assert _contains(A.square(), fa * fa)
    if b != 0:
        assert _contains(A / B, fa / fb)
    else:
        assert (A / B).lo[0] == -np.inf and (A / B).hi[0] == np.inf
    if a >= 0:
        r = A.sqrt()
        assert Fr(float(r.lo[0])) ** 2 <= fa and (r.hi[0] == np.inf or fa <= Fr(float(r.hi[0])) ** 2)


@settings(max_examples=300)
@given(doubles, doubles)
def test_scalar_ops_enclose(a, b):
    A, B = (a, a), (b, b)
    fa, fb = Fr(a), Fr(b)
    assert _pair_contains(iv.add(A, B), fa + fb)
    assert _pair_contains(iv.sub(A, B), fa - fb)
    assert _pair_contains(iv.mul(A, B), fa * fb)
    if b != 0:
        assert _pair_contains(iv.div(A, B), fa / fb)
    if a >= 0:
        r = iv.sqrt(A)
        assert Fr(r[0]) ** 2 <= fa and (r[1] == np.inf or fa <= Fr(r[1]) ** 2)


def test_exact_results_stay_exact():
    """Error-free transformations keep exact results point intervals, so exact ties are proven."""
    s = _iv(3.0, 3.0) - _iv(3.0, 3.0)
    assert s.lo[0] == s.hi[0] == 0.0
    p = _iv(3.0, 3.0) * _iv(7.0, 7.0)
    assert p.lo[0] == p.hi[0] == 21.0
    q = _iv(0.1, 0.1) * _iv(3.0, 3.0)  # inexact: widened on the side the error points to
    assert q.lo[0] < q.hi[0] and _contains(q, Fr(0.1) * 3)
    r = _iv(16.0, 16.0).sqrt()
    assert r.lo[0] == r.hi[0] == 4.0
    w = _iv(3.0, 3.0, prove_exact=False) * _iv(7.0, 7.0, prove_exact=False)  # without the proofs: one ulp out
    assert w.lo[0] < 21.0 < w.hi[0]


def test_plain_mode_is_the_float_evaluation():
    """rigorous=False (the float kernel): no widening, the doubles' own results."""
    a = IntervalArray.point([0.1, 2.0], rigorous=False)
    b = IntervalArray.point([0.2, 3.0], rigorous=False)
    assert ((a + b).lo == np.array([0.1 + 0.2, 5.0])).all() and ((a + b).hi == (a + b).lo).all()
    assert ((a * b).lo == np.array([0.1 * 0.2, 6.0])).all()
    assert not (a + b).rigorous and (a + IntervalArray.point([1.0, 1.0])).rigorous is False
