"""Exact real algebraic numbers built from rationals with + − × ÷ and √, with filtered exact sign decisions.

Representation (the model is CORE's ``Expr`` / LEDA's ``real`` and CGAL's ``Lazy_exact_nt``):

* a rational is a ``gmpy2.mpq`` — arithmetic between rationals stays rational and costs one GMP call;
* anything involving a square root is a :class:`Real`, a node of an expression DAG whose leaves are rationals.

Deciding the sign of a :class:`Real` is *filtered* in three stages, cheapest first:

1. every node carries an outward-rounded double interval (:mod:`.interval`), computed when it is built; if it
   excludes 0 the sign is known (this decides all but near-degenerate cases);
2. otherwise the DAG is re-evaluated with rigorous arb ball arithmetic (python-flint) at doubling precision;
3. if the ball still contains 0 once its radius is below the BFMSS separation bound — a proven lower bound on
   |E| for every non-zero expression E of this shape (Burnikel, Fleischer, Mehlhorn, Schirra 2001) — then E = 0.

So every sign is exact, never "small enough to be zero".  Nested radicals (√ of an expression that already holds
√) are supported; they arise when a segment with irrational endpoints leaves a disc.

Hand-written because no maintained Python library gives filtered, exactly-decided signs of nested-radical
expressions at this cost: sympy decides them slowly (it is our reference kernel); python-flint's arb gives rigorous
balls but no zero test; the separation-bound step is what turns balls into exact decisions.
"""

from __future__ import annotations

import math
from fractions import Fraction

import flint
import gmpy2
from gmpy2 import mpq, mpz

from ..errors import ExactnessError  # noqa: F401  (raised here, re-exported: the errors module owns it)
from . import interval as iv
from .arb import register_dag_type, to_arb

MPQ = type(mpq(0))
MPZ = type(mpz(0))

#: statistics of how signs were decided (for the filter hit-rate benchmark)
SIGN_STATS = {"rational": 0, "interval": 0, "arb": 0, "separation_bound": 0}

#: Largest precision (bits) the arb stage may use before giving up.  Reaching it means the separation bound is
#: astronomically large (hundreds of distinct radicals in one expression); we refuse rather than guess.
MAX_PRECISION = 1 << 22




def rational(x) -> MPQ:
    """Convert an exactly-known rational value (int, mpz, mpq, Fraction, float — its exact binary value) to mpq."""
    if isinstance(x, MPQ):
        return x
    if isinstance(x, (int, MPZ)):
        return mpq(x)
    if isinstance(x, Fraction):
        return mpq(x.numerator, x.denominator)
    if isinstance(x, float):
        if not math.isfinite(x):
            raise ValueError(f"not a finite number: {x!r}")
        n, d = x.as_integer_ratio()
        return mpq(n, d)
    raise TypeError(f"not a rational: {x!r}")


def rational_interval(q: MPQ) -> tuple[float, float]:
    return iv.from_rational(int(q.numerator), int(q.denominator))


def _log2_upper(z: MPZ) -> int:
    """An integer upper bound of log2|z| (0 for |z| ≤ 1)."""
    return int(gmpy2.bit_length(abs(z)))


class Real:
    """A real algebraic number as an expression DAG over rationals (see module docstring).

    Build them through arithmetic with rationals and :func:`sqrt`; never construct directly.
    ``==``, ``<`` and friends are exact; ``float(x)`` is a correctly-rounded-ish approximation for display only.
    """

    __slots__ = ("op", "a", "b", "iv", "radicals", "log_u", "log_l", "_sign")

    def __init__(self, op: str, a, b, ivl, radicals, log_u: float, log_l: float):
        self.op = op
        self.a = a
        self.b = b
        self.iv = ivl
        self.radicals = radicals
        self.log_u = log_u
        self.log_l = log_l
        self._sign = None

    # ----- arithmetic -------------------------------------------------------------------------------------
    def __add__(self, other):
        return add(self, other)

    def __radd__(self, other):
        return add(other, self)

    def __sub__(self, other):
        return sub(self, other)

    def __rsub__(self, other):
        return sub(other, self)

    def __mul__(self, other):
        return mul(self, other)

    def __rmul__(self, other):
        return mul(other, self)

    def __truediv__(self, other):
        return div(self, other)

    def __rtruediv__(self, other):
        return div(other, self)

    def __neg__(self):
        return neg(self)

    def __pos__(self):
        return self

    def __abs__(self):
        return neg(self) if sign(self) < 0 else self

    def __pow__(self, n: int):
        if not isinstance(n, int) or n < 0:
            return NotImplemented
        result, base = mpq(1), self
        while n:
            if n & 1:
                result = mul(result, base)
            n >>= 1
            if n:
                base = mul(base, base)
        return result

    # ----- exact comparisons ------------------------------------------------------------------------------
    def __eq__(self, other):
        try:
            return sign(sub(self, other)) == 0
        except TypeError:
            return NotImplemented

    def __ne__(self, other):
        r = self.__eq__(other)
        return r if r is NotImplemented else not r

    def __lt__(self, other):
        return sign(sub(self, other)) < 0

    def __le__(self, other):
        return sign(sub(self, other)) <= 0

    def __gt__(self, other):
        return sign(sub(self, other)) > 0

    def __ge__(self, other):
        return sign(sub(self, other)) >= 0

    def __bool__(self):
        return sign(self) != 0

    __hash__ = None  # exact equality of algebraic numbers has no cheap hash consistent with it

    def __float__(self):
        return to_float(self)

    def __repr__(self):
        return f"Real({to_str(self)!r})"

    __str__ = lambda self: to_str(self)  # noqa: E731


register_dag_type(Real)  # to_arb evaluates a Real's DAG (numbers.arb cannot import this module: it is used here)


def _coerce(x):
    if isinstance(x, (MPQ, Real)):
        return x
    return rational(x)


def _interval_of(x) -> tuple[float, float]:
    return x.iv if isinstance(x, Real) else rational_interval(x)


def _bounds_of(x) -> tuple[float, float, frozenset]:
    if isinstance(x, Real):
        return x.log_u, x.log_l, x.radicals
    return float(_log2_upper(x.numerator)), float(_log2_upper(x.denominator)), frozenset()


def _node(op, a, b, ivl):
    ua, la, ra = _bounds_of(a)
    if op == "neg":
        return Real(op, a, None, ivl, ra, ua, la)
    ub, lb, rb = _bounds_of(b)
    # BFMSS rules for upper bounds u(E) ≥ |numerator| and l(E) ≥ |denominator| (as log2, rounded up)
    if op in "+-":
        log_u, log_l = max(ua + lb, la + ub) + 1.0, la + lb
    elif op == "*":
        log_u, log_l = ua + ub, la + lb
    else:  # "/"
        log_u, log_l = ua + lb, la + ub
    return Real(op, a, b, ivl, ra | rb, log_u, log_l)


# Rational factors and summands are folded into one rational at the top of a node, so that chains like
# (x/(13/2))/2 or 1 + (2 + x) stay one level deep: canonical scaled nodes are ("*", q, X) and shifted nodes
# ("+", q, X) with q rational.  Smaller DAGs print shorter, evaluate faster and have smaller separation bounds.
def _split_scale(x):
    """(q, X) with x = q·X, q rational."""
    if isinstance(x, Real):
        if x.op == "*" and isinstance(x.a, MPQ):
            return x.a, x.b
        if x.op == "neg":
            q, inner = _split_scale(x.a)
            return -q, inner
    return mpq(1), x


def _split_shift(x):
    """(q, X) with x = q + X, q rational."""
    if isinstance(x, Real) and x.op == "+" and isinstance(x.a, MPQ):
        return x.a, x.b
    return mpq(0), x


def add(a, b):
    a, b = _coerce(a), _coerce(b)
    if isinstance(a, MPQ) and isinstance(b, MPQ):
        return a + b
    qa, xa = _split_shift(a) if isinstance(a, Real) else (a, None)
    qb, xb = _split_shift(b) if isinstance(b, Real) else (b, None)
    q = qa + qb
    if xa is None or xb is None:
        x = xa if xb is None else xb
    else:
        x = _node("+", xa, xb, iv.add(xa.iv, xb.iv))
    if q == 0:
        return x
    return _node("+", q, x, iv.add(rational_interval(q), x.iv))


def sub(a, b):
    a, b = _coerce(a), _coerce(b)
    if isinstance(a, MPQ) and isinstance(b, MPQ):
        return a - b
    if a is b:
        return mpq(0)
    if isinstance(b, MPQ):
        return add(a, -b)
    if isinstance(a, MPQ) or (isinstance(a, Real) and a.op == "+" and isinstance(a.a, MPQ)):
        return add(a, neg(b))
    return _node("-", a, b, iv.sub(a.iv, b.iv))


def neg(a):
    a = _coerce(a)
    if isinstance(a, MPQ):
        return -a
    if a.op == "neg":
        return a.a
    if a.op == "*" and isinstance(a.a, MPQ):
        return _scaled(-a.a, a.b)
    if a.op == "+" and isinstance(a.a, MPQ):
        return add(-a.a, neg(a.b))
    return _node("neg", a, None, iv.neg(a.iv))


def _scaled(q, x):
    """q·X for a rational q and a Real X, canonically."""
    if q == 0:
        return mpq(0)
    if q == 1:
        return x
    if q == -1 and x.op != "neg":
        return _node("neg", x, None, iv.neg(x.iv))
    return _node("*", q, x, iv.mul(rational_interval(q), x.iv))


def mul(a, b):
    a, b = _coerce(a), _coerce(b)
    if isinstance(a, MPQ) and isinstance(b, MPQ):
        return a * b
    qa, xa = _split_scale(a) if isinstance(a, Real) else (a, None)
    qb, xb = _split_scale(b) if isinstance(b, Real) else (b, None)
    q = qa * qb
    if q == 0:
        return mpq(0)
    if xa is None or xb is None:
        return _scaled(q, xa if xb is None else xb)
    if xa is xb and xa.op == "sqrt":
        return q * xa.a  # √x·√x = x exactly
    return _scaled(q, _node("*", xa, xb, iv.mul(xa.iv, xb.iv)))


def div(a, b):
    a, b = _coerce(a), _coerce(b)
    if isinstance(b, MPQ):
        if b == 0:
            raise ZeroDivisionError("exact division by zero")
        return a / b if isinstance(a, MPQ) else mul(a, 1 / b)
    if sign(b) == 0:
        raise ZeroDivisionError("exact division by an expression equal to zero")
    if isinstance(a, MPQ) and a == 0:
        return a
    qb, xb = _split_scale(b)
    if isinstance(a, MPQ):
        return _scaled(a / qb, _node("/", mpq(1), xb, iv.div((1.0, 1.0), xb.iv)))
    qa, xa = _split_scale(a)
    if xa is xb:
        return qa / qb
    return _scaled(qa / qb, _node("/", xa, xb, iv.div(xa.iv, xb.iv)))


_SQRT_OF_RATIONAL: dict = {}  # intern √q so that equal radicands count once in the separation bound


def sqrt(a):
    """The exact non-negative square root.  Rationals that are squares give rationals; √q is interned."""
    a = _coerce(a)
    if isinstance(a, MPQ):
        if a < 0:
            raise ValueError(f"square root of a negative number {a}")
        num, den = a.numerator, a.denominator
        if gmpy2.is_square(num) and gmpy2.is_square(den):
            return mpq(gmpy2.isqrt(num), gmpy2.isqrt(den))
        key = (int(num), int(den))
        node = _SQRT_OF_RATIONAL.get(key)
        if node is None:
            ua, la, _ = _bounds_of(a)
            node = Real("sqrt", a, None, iv.sqrt(rational_interval(a)), None, ua / 2.0, la / 2.0)
            node.radicals = frozenset((id(node),))
            _SQRT_OF_RATIONAL[key] = node
        return node
    s = sign(a)
    if s < 0:
        raise ValueError(f"square root of a negative number {to_str(a)}")
    if s == 0:
        return mpq(0)
    node = Real("sqrt", a, None, iv.sqrt(a.iv), None, a.log_u / 2.0, a.log_l / 2.0)
    node.radicals = a.radicals | {id(node)}
    return node


# ----- sign decision ---------------------------------------------------------------------------------------
def sign(x) -> int:
    """The exact sign (−1, 0, 1) of a rational or :class:`Real`."""
    if isinstance(x, MPQ):
        SIGN_STATS["rational"] += 1
        return (x > 0) - (x < 0)
    if not isinstance(x, Real):
        x = rational(x)
        return (x > 0) - (x < 0)
    if x._sign is not None:
        return x._sign
    s = iv.sign(x.iv)
    if s is not None:
        SIGN_STATS["interval"] += 1
    else:
        s = _sign_by_arb(x)
    x._sign = s
    return s


def separation_bits(x: Real) -> float:
    """B such that x ≠ 0 implies |x| ≥ 2^−B (the BFMSS bound (u^(D−1)·l)^−1, D = 2^#radicals)."""
    degree = 2 ** len(x.radicals)
    return (degree - 1) * x.log_u + x.log_l


def _sign_by_arb(x: Real) -> int:
    bits = separation_bits(x)
    prec = 128
    while True:
        ball = to_arb(x, prec)
        if ball > 0:
            SIGN_STATS["arb"] += 1
            return 1
        if ball < 0:
            SIGN_STATS["arb"] += 1
            return -1
        if ball.is_finite() and prec > bits + 32:
            # |x| ≤ |mid| + rad; below the separation bound only 0 is possible
            old = flint.ctx.prec
            flint.ctx.prec = prec
            try:
                tiny = ball.abs_upper() < flint.arb(2) ** (-int(math.ceil(bits)) - 1)
            finally:
                flint.ctx.prec = old
            if tiny:
                SIGN_STATS["separation_bound"] += 1
                return 0
        if prec > MAX_PRECISION:
            raise ExactnessError(f"sign undecided at {prec} bits (separation bound {bits:.0f} bits)")
        prec = max(2 * prec, min(int(bits) + 64, 4 * prec))


# ----- conversion -----------------------------------------------------------------------------------------
def to_float(x) -> float:
    """The correctly rounded double of x (display and float-kernel conversion; never used for decisions).

    Rounding is monotone, so once both ends of a rigorous ball round to the same double that double is the
    correctly rounded value; an exact tie between two doubles never settles and gets the ball's midpoint."""
    if isinstance(x, MPQ):
        return float(x)  # gmpy2 rounds mpq → double correctly
    lo, hi = x.iv
    if lo == hi:
        return lo
    if lo <= 0.0 <= hi and sign(x) == 0:
        return 0.0  # a ball round an exact zero never rounds to one double
    prec = 64
    while True:
        ball = to_arb(x, prec)
        if ball.is_finite():
            ends = [_arb_to_float(ball.lower()), _arb_to_float(ball.upper())]
            if ends[0] == ends[1] or prec >= 4096:
                return ends[0] if ends[0] == ends[1] else _arb_to_float(ball.mid())
        elif prec >= 4096:
            return (lo + hi) / 2
        prec *= 2


def _arb_to_float(ball) -> float:
    man, exp = ball.mid().man_exp()  # an exact dyadic: man · 2^exp
    man, exp = int(man), int(exp)
    return float(mpq(man * 2**exp) if exp >= 0 else mpq(man, 2**-exp))


# precedence used by the printer: 1 sums, 2 products/quotients, 3 unary minus, 4 atoms
def _rational_text(q: MPQ) -> tuple[str, int]:
    num, den = int(q.numerator), int(q.denominator)
    if den == 1:
        return str(num), (4 if num >= 0 else 3)
    return (f"{num}/{den}", 2) if num >= 0 else (f"-{-num}/{den}", 3)


def _text(x) -> tuple[str, int]:
    if isinstance(x, MPQ):
        return _rational_text(x)
    op = x.op
    if op == "sqrt":
        return f"sqrt({_text(x.a)[0]})", 4
    if op == "neg":
        s, p = _text(x.a)
        return (f"-{s}" if p >= 3 else f"-({s})"), 3
    if op == "*" and isinstance(x.a, MPQ):  # q·X printed as X/den, num*X/den
        s, p = _text(x.b)
        num, den = int(x.a.numerator), int(x.a.denominator)
        if p < 2:
            s = f"({s})"
        if den != 1 and _top_slashes(s):  # at most one "/" per term (the grammar refuses a/b/c)
            s = f"({s})"
        body = s if abs(num) == 1 else f"{abs(num)}*{s}"
        if den != 1:
            body += f"/{den}"
        return (f"-{body}", 3) if num < 0 else (body, 2)
    left, lp = _text(x.a)
    right, rp = _text(x.b)
    if op == "+" and rp == 3 and right.startswith("-"):  # a + (−b) reads better as a − b
        op, right, rp = "-", right[1:], (2 if right[1:2] != "(" else 4)
    prec = 1 if op in "+-" else 2
    if lp < prec:
        left = f"({left})"
    if rp < prec or (rp == prec and op in "-/") or (rp == 3 and prec == 1):
        right = f"({right})"
    if prec == 2 and _top_slashes(right) + (op == "/") + _top_slashes(left) > 1:  # one "/" per term
        if _top_slashes(right):
            right = f"({right})"
        if _top_slashes(left) + (op == "/") + _top_slashes(right) > 1:
            left = f"({left})"
    joiner = f" {op} " if prec == 1 else op
    return left + joiner + right, prec


def _top_slashes(s: str) -> int:
    """How many "/" of ``s`` are outside parentheses (a printed term may hold at most one)."""
    depth = count = 0
    for ch in s:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif ch == "/" and depth == 0:
            count += 1
    return count


def to_str(x) -> str:
    """Exact text of x in the grammar of :mod:`.parse` (integers, p/q, + − * / ( ) and sqrt(…))."""
    return _text(_coerce(x))[0]
