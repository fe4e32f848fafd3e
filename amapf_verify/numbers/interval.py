"""Outward-rounded floating-point intervals: the cheap first stage of every exact sign decision (CGAL's
``Interval_nt``), as scalars (pairs of floats, the exact kernel's per-number filter) and as numpy arrays
(:class:`IntervalArray`, the batch filters of validation and of the certifier).

**The one widening rule.**  Python cannot switch the FPU rounding mode, so every operation is evaluated with
round-to-nearest and each end is then moved one ulp outward with ``nextafter``.  Round-to-nearest is off by at most
half an ulp, so the widened interval provably contains the true result.  ``nextafter`` was chosen over a computed
widening (``x ∓ (|x|·2⁻⁵² + 2⁻¹⁰⁷⁴)``, the certifier's former rule): it is itself exact, so soundness needs no second
rounding argument, it saturates correctly at ±∞ and steps through the subnormals — and it is one ufunc call.
The widening may be *skipped* only where the rounded end is proven exact: a conversion whose double equals the
rational, and — in arrays made with ``prove_exact`` — a sum whose Knuth TwoSum error is zero, a product of two
point intervals whose Dekker TwoProduct error is zero, a square root whose square is exactly the radicand (a
non-zero error's sign says which single end to widen).  That keeps exact input (integers, dyadic decimals: grid
maps, Pythagorean points) at zero width, so exact ties stay decidable ([0, 0] is a proven zero).  Skipping is only
ever tighter, never needed for soundness, so it is used where it pays: validation's filters (ties between touching
discs must be proven there); not the scalar functions (in pure Python a TwoProduct costs more than the ``nextafter``
it saves) and not the certifier's batches (their undecided pairs are decided exactly anyway, and the
transformations would double the filter's cost).  A NaN end (0·∞, ∞ − ∞) becomes the whole line, a correct if
useless enclosure.

An :class:`IntervalArray` built with ``rigorous=False`` (the float kernel's) is not widened at all: ``lo == hi`` is
the plain double and decisions are the float kernel's own (fast, possibly wrong — that is what it is for).

Hand-written because numpy has no interval type and libraries such as ``mpmath.iv`` are scalar and far too slow for
millions of pairs.
"""

from __future__ import annotations

import math

import numpy as np

INF = math.inf
_down = math.nextafter


# ----- scalars: (lo, hi) pairs of floats ------------------------------------------------------------------------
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
    p0, p1, p2, p3 = a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]
    if p0 != p0 or p1 != p1 or p2 != p2 or p3 != p3:  # a NaN (0·∞): no generator, this runs per exact product
        return (-INF, INF)
    return (_lo(min(p0, p1, p2, p3)), _hi(max(p0, p1, p2, p3)))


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


# ----- numpy arrays ----------------------------------------------------------------------------------------------
# Every helper below runs inside the caller's ``np.errstate(all="ignore")``: ±∞ and NaN are handled explicitly.
_SPLIT = 134217729.0  # 2^27 + 1, Veltkamp's splitter (Dekker's product without FMA)
_SAFE_BIG = 2.0 ** 995
SAFE_SMALL = 2.0 ** -900  # below this Dekker's error terms may underflow and lose bits
_ALL_IGNORED = {"all": "ignore"}


def _sum_bound(a, b, toward_lo: bool):
    """A bound of the exact a + b: fl(a + b), moved one ulp outward unless Knuth's TwoSum error (valid unless the
    sum overflows) shows it is already on the right side."""
    s = a + b
    bv = s - a
    err = (a - (s - bv)) + (b - bv)
    ok = np.isfinite(err)  # a non-finite s makes err NaN
    if toward_lo:
        return np.where(ok & (err >= 0), s, np.nextafter(s, -INF))
    return np.where(ok & (err <= 0), s, np.nextafter(s, INF))


def _two_prod_err(a, b, p):
    """Dekker's TwoProduct: the exact error a·b − p of p = fl(a·b), valid away from overflow and underflow."""
    c = _SPLIT * a
    ah = c - (c - a)
    al = a - ah
    c = _SPLIT * b
    bh = c - (c - b)
    bl = b - bh
    return ((ah * bh - p) + ah * bl + al * bh) + al * bl


def _exact_side(a, b, p):
    """Where the product p = fl(a·b) is provably a lower / an upper bound of the exact a·b (Dekker's TwoProduct in
    its valid range; a zero factor makes p = 0 exact)."""
    err = _two_prod_err(a, b, p)
    zero = (a == 0) | (b == 0)
    trusted = (np.isfinite(p) & np.isfinite(err) & (np.abs(a) < _SAFE_BIG) & (np.abs(b) < _SAFE_BIG)
               & (np.abs(p) > SAFE_SMALL))
    return zero | (trusted & (err >= 0)), zero | (trusted & (err <= 0))


def _sqrt_bound(x, toward_lo: bool):
    r = np.sqrt(np.maximum(x, 0.0))
    p = r * r
    err = _two_prod_err(r, r, p)
    exact = (p == x) & (err == 0) & np.isfinite(r) & ((x > SAFE_SMALL) | (x == 0))
    if toward_lo:
        return np.where(x > 0, np.where(exact, r, np.maximum(np.nextafter(r, -INF), 0.0)), 0.0)
    return np.where(x > 0, np.where(exact, r, np.nextafter(r, INF)), 0.0)


def _whole_where_nan(lo, hi):
    bad = np.isnan(lo) | np.isnan(hi)
    return np.where(bad, -INF, lo), np.where(bad, INF, hi)


class IntervalArray:
    """Arrays (or numpy scalars) of intervals: ``lo ≤ true value ≤ hi`` elementwise when ``rigorous``; otherwise the
    plain float evaluation (``rigorous=False``: the float kernel's own answers, never widened).

    ``prove_exact`` turns on the error-free transformations that keep exact results at zero width (see the module
    docstring).  Validation's filters need them (exact ties — touching discs on grid maps — must be proven there);
    the certifier's batches do not (:func:`amapf_verify.numbers.filtered.judge` settles every undecided pair
    exactly, and the transformations would double the filter's cost), so its arrays are made without."""

    __slots__ = ("lo", "hi", "rigorous", "prove_exact")

    def __init__(self, lo, hi, rigorous: bool = True, prove_exact: bool = True):
        self.lo, self.hi, self.rigorous, self.prove_exact = lo, hi, rigorous, prove_exact

    @classmethod
    def point(cls, x, rigorous: bool = True, prove_exact: bool = True) -> "IntervalArray":
        """Exact doubles as zero-width intervals."""
        x = np.asarray(x, dtype=float)
        return cls(x, x.copy(), rigorous, prove_exact)

    def _new(self, lo, hi, other=None):
        if other is None:
            return IntervalArray(lo, hi, self.rigorous, self.prove_exact)
        return IntervalArray(lo, hi, self.rigorous and other.rigorous, self.prove_exact and other.prove_exact)

    def like(self, lo, hi) -> "IntervalArray":
        """New bounds with this array's arithmetic (rigour, exactness proofs)."""
        return IntervalArray(lo, hi, self.rigorous, self.prove_exact)

    def broadcast(self, like) -> "IntervalArray":
        """This interval (e.g. a scalar) repeated to the shape of the array ``like``."""
        return self._new(np.full_like(like, self.lo, dtype=float), np.full_like(like, self.hi, dtype=float))

    # arithmetic (the one rule: round to nearest, one ulp outward unless an error-free transformation proves the
    # rounded end exact; products are tested where both factors are points — exact input, where it matters —
    # with one TwoProduct instead of four)
    def _sum(self, a_lo, a_hi, b_lo, b_hi, o):
        if not (self.rigorous and o.rigorous):
            return self._new(a_lo + b_lo, a_hi + b_hi, o)
        if self.prove_exact and o.prove_exact:
            lo, hi = _sum_bound(a_lo, b_lo, True), _sum_bound(a_hi, b_hi, False)
        else:
            lo, hi = np.nextafter(a_lo + b_lo, -INF), np.nextafter(a_hi + b_hi, INF)
        if np.isnan(lo).any() or np.isnan(hi).any():  # ∞ − ∞
            lo, hi = _whole_where_nan(lo, hi)
        return self._new(lo, hi, o)

    def __add__(self, o):
        with np.errstate(**_ALL_IGNORED):
            return self._sum(self.lo, self.hi, o.lo, o.hi, o)

    def __sub__(self, o):
        with np.errstate(**_ALL_IGNORED):
            return self._sum(self.lo, self.hi, -o.hi, -o.lo, o)

    def __neg__(self):
        return self._new(-self.hi, -self.lo)

    def __mul__(self, o):
        with np.errstate(**_ALL_IGNORED):
            p0, p1, p2, p3 = self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi
            lo = np.minimum(np.minimum(p0, p1), np.minimum(p2, p3))  # NaN (0·∞) propagates
            hi = np.maximum(np.maximum(p0, p1), np.maximum(p2, p3))
            if self.rigorous and o.rigorous:
                lo_w, hi_w = np.nextafter(lo, -INF), np.nextafter(hi, INF)
                if self.prove_exact and o.prove_exact:
                    point = (self.lo == self.hi) & (o.lo == o.hi)
                    if np.any(point):
                        low_ok, high_ok = _exact_side(self.lo, o.lo, p0)
                        lo_w = np.where(point & low_ok, p0, lo_w)
                        hi_w = np.where(point & high_ok, p0, hi_w)
                lo, hi = lo_w, hi_w
            return self._new(*_whole_where_nan(lo, hi), o)

    def square(self):
        """x² (tighter than x·x: never negative)."""
        with np.errstate(**_ALL_IGNORED):
            a, b = self.lo * self.lo, self.hi * self.hi
            lo = np.where(self.lo >= 0, a, np.where(self.hi <= 0, b, 0.0))
            hi = np.maximum(a, b)
            if self.rigorous:
                lo_w, hi_w = np.nextafter(lo, -INF), np.nextafter(hi, INF)
                if self.prove_exact:
                    point = self.lo == self.hi
                    if np.any(point):
                        low_ok, high_ok = _exact_side(self.lo, self.lo, a)
                        lo_w = np.where(point & low_ok, a, lo_w)
                        hi_w = np.where(point & high_ok, a, hi_w)
                lo, hi = lo_w, hi_w
            return self._new(np.maximum(lo, 0.0), hi)  # a NaN end only comes from a NaN input

    def reciprocal(self):
        """1/x; the whole line where the interval holds 0."""
        zero_in = (self.lo <= 0) & (self.hi >= 0)
        with np.errstate(**_ALL_IGNORED):
            r_lo = 1.0 / np.where(zero_in, 1.0, self.hi)
            r_hi = 1.0 / np.where(zero_in, 1.0, self.lo)
            if self.rigorous:
                r_lo, r_hi = np.nextafter(r_lo, -INF), np.nextafter(r_hi, INF)
        return self._new(np.where(zero_in, -INF, r_lo), np.where(zero_in, INF, r_hi))

    def __truediv__(self, o):
        inv = o.reciprocal()
        out = self * inv
        zero_in = (o.lo <= 0) & (o.hi >= 0)
        return self._new(np.where(zero_in, -INF, out.lo), np.where(zero_in, INF, out.hi), o)

    def sqrt(self):
        """√x of a quantity known to be ≥ 0 (negative lower ends are clamped to 0)."""
        with np.errstate(**_ALL_IGNORED):
            if not self.rigorous:
                return self._new(np.sqrt(np.maximum(self.lo, 0.0)), np.sqrt(np.maximum(self.hi, 0.0)))
            if self.prove_exact:
                return self._new(_sqrt_bound(self.lo, True), _sqrt_bound(self.hi, False))
            lo = np.where(self.lo > 0, np.maximum(np.nextafter(np.sqrt(np.maximum(self.lo, 0.0)), -INF), 0.0), 0.0)
            hi = np.where(self.hi > 0, np.nextafter(np.sqrt(np.maximum(self.hi, 0.0)), INF), 0.0)
            return self._new(lo, hi)

    # lattice and shape
    def minimum(self, o):
        return self._new(np.minimum(self.lo, o.lo), np.minimum(self.hi, o.hi), o)

    def maximum(self, o):
        return self._new(np.maximum(self.lo, o.lo), np.maximum(self.hi, o.hi), o)

    def nonneg(self):
        """The part ≥ 0 (for quantities known to be non-negative)."""
        return self._new(np.maximum(self.lo, 0.0), np.maximum(self.hi, 0.0))

    def take(self, idx):
        return self._new(self.lo[idx], self.hi[idx])

    @staticmethod
    def where(mask, a: "IntervalArray", b: "IntervalArray") -> "IntervalArray":
        return a._new(np.where(mask, a.lo, b.lo), np.where(mask, a.hi, b.hi), b)


# ----- kernel numbers → interval arrays --------------------------------------------------------------------------
def enclose(K, values, prove_exact: bool = False) -> IntervalArray:
    """Kernel numbers as a 1-D interval array for the certifier's batches: the kernel's rigorous double enclosures
    (``K.interval``) with rigorous arithmetic in exact kernels, the float kernel's own plain doubles otherwise."""
    if K.exact:
        pairs = np.array([K.interval(v) for v in values], dtype=float).reshape(-1, 2)
        return IntervalArray(pairs[:, 0].copy(), pairs[:, 1].copy(), True, prove_exact)
    arr = np.array([float(v) for v in values], dtype=float)
    return IntervalArray(arr, arr.copy(), False, prove_exact)


def enclose_scalar(K, x) -> IntervalArray:
    """One kernel number (or a number string) as a 0-d rigorous interval."""
    lo, hi = K.interval(K.num(x) if isinstance(x, str) else x)
    return IntervalArray(np.float64(lo), np.float64(hi), True)
