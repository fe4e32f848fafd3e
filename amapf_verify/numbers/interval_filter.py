"""The *interval filter kernel*: the geometry's exact code run on outward-rounded intervals, refusing to guess.

CGAL's ``Filtered_predicate`` in its exception form: a predicate is evaluated once with interval numbers, and every
sign it takes (``K.sign`` / ``K.cmp`` and the comparison operators) must be *decided* by its enclosure — one that
straddles 0 raises :class:`Undecided` instead of answering.  So an evaluation that finishes took exactly the branches
the exact kernel would take and its result encloses the exact result: the filter's answer is the exact answer.
One that raises is settled by the caller in the exact kernel (the planner's path F checks, :mod:`planner.freespace`).

Numbers: rationals stay ``gmpy2.mpq`` (exact, as in the exact kernel — equal input coordinates compare equal, a
zero-length vector is exactly zero); anything irrational (after a square root of a non-square) is an
:class:`IntervalNumber`, a pair of doubles widened by the house rule of :mod:`.interval` (its scalar ``add`` …
``sqrt``: round to nearest, one ulp outward).  No expression DAG is kept, so nothing can be refined: a near-tie is
simply undecided.  ``exact`` is True because every sign this kernel *returns* is right.
"""

from __future__ import annotations

import math

import gmpy2

from . import exact
from . import interval as iv
from .kernel import Kernel

MPQ = exact.MPQ


class Undecided(ArithmeticError):
    """An interval straddles 0 where a sign was asked: only the exact kernel can answer."""


#: enclosures of the rationals met so far (the same instance coordinates recur in every test: a look-up is 13× cheaper
#: than a conversion); emptied when it grows past RATIONAL_CACHE entries
_RATIONAL_IV: dict = {}
RATIONAL_CACHE = 1 << 16


def _pair(x) -> tuple:
    if type(x) is IntervalNumber:
        return x.lo, x.hi
    if isinstance(x, (MPQ, int)):
        p = _RATIONAL_IV.get(x)
        if p is None:
            if len(_RATIONAL_IV) >= RATIONAL_CACHE:
                _RATIONAL_IV.clear()
            p = _RATIONAL_IV[x] = exact.rational_interval(exact.rational(x))
        return p
    return NotImplemented


class IntervalNumber:
    """An enclosure [lo, hi] of an irrational real (see the module docstring); arithmetic with itself, ``mpq`` and
    ``int``; comparisons and ``bool`` decide by the enclosure or raise :class:`Undecided`."""

    __slots__ = ("lo", "hi")

    def __init__(self, lo: float, hi: float):
        self.lo, self.hi = lo, hi

    def __add__(self, o):
        b = _pair(o)
        return NotImplemented if b is NotImplemented else IntervalNumber(*iv.add((self.lo, self.hi), b))

    __radd__ = __add__

    def __sub__(self, o):
        b = _pair(o)
        return NotImplemented if b is NotImplemented else IntervalNumber(*iv.sub((self.lo, self.hi), b))

    def __rsub__(self, o):
        a = _pair(o)
        return NotImplemented if a is NotImplemented else IntervalNumber(*iv.sub(a, (self.lo, self.hi)))

    def __mul__(self, o):
        b = _pair(o)
        return NotImplemented if b is NotImplemented else IntervalNumber(*iv.mul((self.lo, self.hi), b))

    __rmul__ = __mul__

    def __truediv__(self, o):
        b = _pair(o)
        return NotImplemented if b is NotImplemented else IntervalNumber(*iv.div((self.lo, self.hi), b))

    def __rtruediv__(self, o):
        a = _pair(o)
        return NotImplemented if a is NotImplemented else IntervalNumber(*iv.div(a, (self.lo, self.hi)))

    def __neg__(self):
        return IntervalNumber(-self.hi, -self.lo)

    def __pos__(self):
        return self

    def __pow__(self, n):
        if not isinstance(n, int) or n < 0:
            return NotImplemented
        out = exact.rational(1)
        for _ in range(n):
            out = out * self
        return out

    def __abs__(self):
        return -self if sign(self) < 0 else self

    # decisions: by the enclosure, or Undecided
    def __eq__(self, o):
        return sign(self - o) == 0

    def __ne__(self, o):
        return sign(self - o) != 0

    def __lt__(self, o):
        return sign(self - o) < 0

    def __le__(self, o):
        return sign(self - o) <= 0

    def __gt__(self, o):
        return sign(self - o) > 0

    def __ge__(self, o):
        return sign(self - o) >= 0

    def __bool__(self):
        return sign(self) != 0

    __hash__ = None

    def __float__(self):
        return (self.lo + self.hi) / 2 if math.isfinite(self.lo) and math.isfinite(self.hi) else math.nan

    def __repr__(self):
        return f"IntervalNumber({self.lo!r}, {self.hi!r})"


def sign(x) -> int:
    """The sign of x, decided by its enclosure (rationals exactly); :class:`Undecided` when it straddles 0."""
    if type(x) is IntervalNumber:
        s = iv.sign((x.lo, x.hi))
        if s is None:
            raise Undecided("interval straddles 0")
        return s
    x = exact.rational(x)
    return (x > 0) - (x < 0)


def sqrt(x):
    """√x: a rational for a rational square, else an enclosure.  A surely negative x raises ValueError, as the exact
    kernel does; one whose enclosure reaches below 0 is Undecided (the exact kernel may find it 0 or negative)."""
    if type(x) is IntervalNumber:
        if x.hi < 0:
            raise ValueError("square root of a negative number")
        if x.lo < 0:
            raise Undecided("square root of an interval reaching below 0")
        return IntervalNumber(*iv.sqrt((x.lo, x.hi)))
    q = exact.rational(x)
    if q < 0:
        raise ValueError("square root of a negative number")
    num, den = q.numerator, q.denominator
    if gmpy2.is_square(num) and gmpy2.is_square(den):
        return exact.mpq(gmpy2.isqrt(num), gmpy2.isqrt(den))  # as the exact kernel: √ of a square is rational
    return IntervalNumber(*iv.sqrt(exact.rational_interval(q)))


def of_kernel_number(K, x):
    """A planning-kernel number in this kernel: rationals as they are, anything else by its enclosure."""
    if isinstance(x, (MPQ, int)):
        return exact.rational(x)
    return IntervalNumber(*K.interval(x))


class IntervalFilterKernel(Kernel):
    """The kernel interface over :class:`IntervalNumber` and ``mpq`` (module docstring).  Not a planning kernel
    (not in the registry): numbers cannot be written out exactly."""

    name = "interval-filter"
    exact = True  # every sign it returns is right; the ones it cannot decide raise Undecided

    def from_rational(self, q):
        return exact.rational(q)

    def num(self, x):
        if isinstance(x, (MPQ, IntervalNumber)):
            return x
        return super().num(x)

    def _num_other(self, x):
        return exact.rational(x)

    def sqrt(self, x):
        return sqrt(x)

    def sign(self, x) -> int:
        return sign(x)

    def to_float(self, x) -> float:
        return float(x)

    def to_str(self, x) -> str:
        if isinstance(x, MPQ):
            return exact.to_str(x)
        raise Undecided("an enclosure has no exact text")

    def interval(self, x) -> tuple[float, float]:
        return _pair(x) if not isinstance(x, IntervalNumber) else (x.lo, x.hi)


#: the one instance
IK = IntervalFilterKernel()
