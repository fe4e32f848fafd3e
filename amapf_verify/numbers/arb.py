"""The one adaptor from kernel numbers to arb balls (python-flint): :func:`to_arb`.

Wherever a quantity is not a kernel number (a path length ρ·θ, an angle, a position at a time ball, a lemma's
irrational constant) it is enclosed in arb ball arithmetic, which keeps containment; the exact inputs enter here:

* rationals (``int``, gmpy2 ``mpq``, ``Fraction``, ``fmpq``): their exact value, rounded outward at ``prec``;
* doubles (the float kernel): the double itself, exactly;
* exact-kernel algebraic numbers (:class:`~amapf_verify.numbers.exact.Real`): their expression DAG evaluated in
  arb at ``prec`` (memoised over shared nodes);
* sympy expressions (the symbolic kernel, the proofs' constants): their tree (sums, products, rational powers)
  evaluated in arb at ``prec``.

``prec=None`` is the current ``flint.ctx.prec``.  The result is a ball at that working precision; callers that
compute with it set the same precision (``flint.ctx``).

:func:`interval_to_arb` turns a rigorous *double* enclosure (``K.interval``, the float filters' currency) into a
ball.  Two consumers still enter their numbers that way rather than by exact value — the plan-cost enclosure
(:func:`amapf_verify.geometry.lengths.path_length`) and the schedule's length bounds
(:func:`amapf_verify.geometry.lengths.piece_length_ball`) — because their balls' last digits are printed in the
reference report, which stays byte-identical; both constructions are kept here, named.
"""

from __future__ import annotations

from fractions import Fraction

import flint
from gmpy2 import mpq

_MPQ = type(mpq(0))

#: the exact kernel's number type(s) whose expression DAG :func:`to_arb` evaluates; :mod:`.exact` registers
#: :class:`~amapf_verify.numbers.exact.Real` (it uses this adaptor to decide signs, so this module must not import it)
DAG_TYPES: tuple = ()


def register_dag_type(cls) -> None:
    global DAG_TYPES
    if cls not in DAG_TYPES:
        DAG_TYPES = DAG_TYPES + (cls,)


def to_arb(x, prec: int | None = None, memo: dict | None = None) -> flint.arb:
    """An arb ball containing the kernel number x at working precision ``prec`` (see the module docstring).
    ``memo`` (id → ball) shares the evaluation of common subexpressions across calls at the same precision."""
    if prec is None:
        prec = flint.ctx.prec
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        if isinstance(x, (_MPQ, int, Fraction)):
            return flint.arb(flint.fmpq(int(x.numerator), int(x.denominator)))
        if isinstance(x, flint.fmpq):
            return flint.arb(x)
        if isinstance(x, float):
            return flint.arb(x)
        if isinstance(x, DAG_TYPES):
            return _eval_dag(x, {} if memo is None else memo)
        import sympy

        if isinstance(x, sympy.Basic):
            return _eval_sympy(x)
    finally:
        flint.ctx.prec = old
    raise TypeError(f"not a kernel number: {x!r}")


def interval_to_arb(lo: float, hi: float, rounded_midpoint: bool = False) -> flint.arb:
    """A ball containing the double interval [lo, hi]: exactly [lo, hi] (the union of the two doubles), or with
    ``rounded_midpoint`` the double midpoint with a radius covering the half-width and the midpoint's own rounding
    (slightly wider; the plan-cost enclosure's construction)."""
    if not rounded_midpoint:
        return flint.arb(lo).union(flint.arb(hi))
    mid = (lo + hi) / 2
    rad = (hi - lo) / 2 + abs(mid) * 2.0 ** -52 + 2.0 ** -1074  # the midpoint's own rounding, outward
    return flint.arb(mid, rad)


def _eval_dag(x, memo: dict) -> flint.arb:
    """The exact number's expression DAG in arb at the current precision (rationals at the leaves)."""
    if isinstance(x, _MPQ):
        return flint.arb(flint.fmpq(int(x.numerator), int(x.denominator)))
    key = id(x)
    hit = memo.get(key)
    if hit is not None:
        return hit
    a = _eval_dag(x.a, memo)
    b = _eval_dag(x.b, memo) if x.b is not None else None
    op = x.op
    if op == "+":
        r = a + b
    elif op == "-":
        r = a - b
    elif op == "*":
        r = a * b
    elif op == "/":
        r = a / b
    elif op == "neg":
        r = -a
    else:  # sqrt: the radicand is known to be ≥ 0, so only its non-negative part matters
        r = a.sqrt() if a > 0 else a.nonnegative_part().sqrt()
    memo[key] = r
    return r


def _eval_sympy(e) -> flint.arb:
    """A sympy number (sums, products, rational powers of rationals) in arb at the current precision."""
    import sympy as sp

    if e.is_Integer:
        return flint.arb(int(e))
    if e.is_Rational:
        return flint.arb(int(e.p)) / int(e.q)
    if isinstance(e, sp.Add):
        out = flint.arb(0)
        for a in e.args:
            out += _eval_sympy(a)
        return out
    if isinstance(e, sp.Mul):
        out = flint.arb(1)
        for a in e.args:
            out *= _eval_sympy(a)
        return out
    if isinstance(e, sp.Pow) and e.exp.is_Rational:
        b = _eval_sympy(e.base)
        if e.exp == sp.Rational(1, 2):
            return b.sqrt()
        if e.exp == sp.Rational(-1, 2):
            return 1 / b.sqrt()
        if e.exp.is_Integer:
            return b ** int(e.exp)
    raise ValueError(f"cannot enclose constant {e}")
