"""Exact building blocks of every strategy: the bounds squared, rational square-root bounds, rational unit
vectors, exact squared distances, and the small strategies (radii, directions, margins, tight lengths)."""

from __future__ import annotations

from functools import lru_cache

import gmpy2
from gmpy2 import mpq, mpz
from hypothesis import strategies as st

from ..model.constants import CLEARANCE_SQ, ORIGINAL_SEPARATION_SQ, RELAXED_SEPARATION_SQ  # noqa: F401  (re-exported)

#: the tightest margin the strategies draw: 10⁻¹⁸ (in units of r)
MAX_MARGIN_DIGITS = 18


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
    from ..geometry.polygons import sq_dist_point_polygon
    from ..numbers import get_kernel

    return sq_dist_point_polygon(get_kernel("exact"), p, poly)


def _separated(p, points, bound_sq) -> bool:
    return all(_sq(p, q) >= bound_sq for q in points)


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
