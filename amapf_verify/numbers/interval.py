"""Outward-rounded floating-point intervals: the cheap first stage of every exact sign decision.

Python cannot switch the FPU rounding mode, so each operation is computed with round-to-nearest and the result is
widened by one ulp on each side (``math.nextafter``).  Round-to-nearest is off by at most half an ulp, so the widened
interval always contains the true result (CGAL's ``Interval_nt`` gets the same guarantee from directed rounding).
A NaN bound (0·∞, ∞−∞) is replaced by the whole line, which is always a correct, if useless, enclosure.
"""

from __future__ import annotations

import math

INF = math.inf
_down = math.nextafter


def _lo(x: float) -> float:
    return -INF if x != x else _down(x, -INF)


def _hi(x: float) -> float:
    return INF if x != x else _down(x, INF)


def from_rational(num: int, den: int) -> tuple[float, float]:
    """An enclosure of num/den (den > 0)."""
    try:
        f = num / den  # Python's int/int division is correctly rounded
    except OverflowError:
        return (-INF, INF)
    if f.as_integer_ratio() == (num, den):  # callers pass reduced fractions
        return (f, f)  # exactly representable: a zero-width interval keeps exact cases exact
    return (_lo(f), _hi(f))


def add(a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
    return (_lo(a[0] + b[0]), _hi(a[1] + b[1]))


def sub(a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
    return (_lo(a[0] - b[1]), _hi(a[1] - b[0]))


def neg(a: tuple[float, float]) -> tuple[float, float]:
    return (-a[1], -a[0])


def mul(a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    if any(v != v for v in p):
        return (-INF, INF)
    return (_lo(min(p)), _hi(max(p)))


def div(a: tuple[float, float], b: tuple[float, float]) -> tuple[float, float]:
    if b[0] <= 0.0 <= b[1]:
        return (-INF, INF)
    return mul(a, (_lo(1.0 / b[1]), _hi(1.0 / b[0])))


def sqrt(a: tuple[float, float]) -> tuple[float, float]:
    lo = 0.0 if a[0] <= 0.0 else max(0.0, _lo(math.sqrt(a[0])))
    hi = 0.0 if a[1] <= 0.0 else _hi(math.sqrt(a[1])) if a[1] != INF else INF
    return (lo, hi)


def sign(a: tuple[float, float]) -> int | None:
    """The sign if the interval decides it, else None."""
    if a[0] > 0.0:
        return 1
    if a[1] < 0.0:
        return -1
    if a[0] == 0.0 == a[1]:
        return 0
    return None
